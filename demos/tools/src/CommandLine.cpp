#include "ompl_cdr/CommandLine.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include <boost/program_options.hpp>

namespace ompl_cdr
{
CommandLine::CommandLine(std::string program, std::string summary)
    : program_(std::move(program)), summary_(std::move(summary))
{
}

void CommandLine::addOption(const std::string& name, const std::string& valueName, const std::string& help,
                            std::optional<std::string> defaultValue, bool required)
{
    order_.push_back(name);
    specs_[name] = Spec{valueName, help, std::move(defaultValue), false, required};
}

void CommandLine::addRepeatable(const std::string& name, const std::string& valueName,
                                const std::string& help, bool required)
{
    order_.push_back(name);
    specs_[name] = Spec{valueName, help, std::nullopt, false, required, true};
}

void CommandLine::addFlag(const std::string& name, const std::string& help)
{
    order_.push_back(name);
    specs_[name] = Spec{"", help, std::nullopt, true, false};
}

const CommandLine::Spec& CommandLine::spec(const std::string& name) const
{
    auto it = specs_.find(name);
    if (it == specs_.end())
        throw std::logic_error("CommandLine: option --" + name + " was never declared");
    return it->second;
}

void CommandLine::parse(int argc, const char* const* argv)
{
    namespace po = boost::program_options;
    po::options_description described;
    described.add_options()("help,h", "");
    for (const auto& name : order_)
    {
        const Spec& s = specs_.at(name);
        if (s.isFlag)
            described.add_options()(name.c_str(), "");
        else if (s.repeatable)
            described.add_options()(name.c_str(), po::value<std::vector<std::string>>(), "");
        else
            described.add_options()(name.c_str(), po::value<std::string>(), "");
    }
    // Stray arguments are collected under a hidden name so the error can name them.
    const char* const stray = "\x01stray";
    described.add_options()(stray, po::value<std::vector<std::string>>(), "");
    po::positional_options_description positional;
    positional.add(stray, -1);
    const int style = po::command_line_style::allow_long | po::command_line_style::long_allow_adjacent |
                      po::command_line_style::long_allow_next | po::command_line_style::allow_short |
                      po::command_line_style::allow_dash_for_short | po::command_line_style::short_allow_next;
    po::parsed_options parsed(&described);
    try
    {
        parsed =
            po::command_line_parser(argc, argv).options(described).positional(positional).style(style).run();
    }
    catch (const po::invalid_command_line_syntax& e)
    {
        if (e.kind() == po::invalid_syntax::extra_parameter)
            throw UsageError("option " + e.get_option_name() + " takes no value");
        throw UsageError(e.what());
    }
    catch (const po::error& e)
    {
        throw UsageError(e.what());
    }
    for (const po::option& option : parsed.options)
    {
        if (option.string_key == stray)
            throw UsageError("unexpected argument '" + option.value.front() + "'");
        if (option.string_key == "help")
        {
            help_ = true;
            continue;
        }
        const std::string& name = option.string_key;
        const Spec& s = specs_.at(name);
        if (values_.count(name) && !s.repeatable)
            throw UsageError("option --" + name + " given twice");
        const std::string value = s.isFlag ? "1" : option.value.front();
        if (value.empty())
            throw UsageError("option --" + name + " needs a non-empty value");
        values_[name].push_back(value);
    }
    if (help_)
        return;
    for (const auto& name : order_)
        if (specs_.at(name).required && !values_.count(name))
            throw UsageError("missing required option --" + name);
}

std::optional<int> CommandLine::parseOrExit(int argc, const char* const* argv,
                                            const std::function<void()>& read)
{
    try
    {
        parse(argc, argv);
        if (help_)
        {
            std::cout << usage();
            return 0;
        }
        if (read)
            read();
    }
    catch (const UsageError& e)
    {
        std::cerr << program_ << ": " << e.what() << "\n(see " << program_ << " --help)\n";
        return 2;
    }
    return std::nullopt;
}

std::string CommandLine::usage() const
{
    std::ostringstream out;
    out << "Usage: " << program_;
    for (const auto& name : order_)
    {
        const Spec& s = specs_.at(name);
        const std::string item = "--" + name + (s.isFlag ? "" : " " + s.valueName);
        out << " " << (s.required ? item : "[" + item + "]") << (s.repeatable ? "..." : "");
    }
    out << "\n\n" << summary_ << "\n\nOptions:\n";
    for (const auto& name : order_)
    {
        const Spec& s = specs_.at(name);
        std::string left = "  --" + name + (s.isFlag ? "" : " " + s.valueName);
        if (left.size() < 28)
            left.resize(28, ' ');
        else
            left += "\n" + std::string(28, ' ');
        out << left << s.help;
        if (s.defaultValue)
            out << " (default: " << *s.defaultValue << ")";
        if (s.repeatable)
            out << " (repeatable)";
        out << "\n";
    }
    out << "  --help                    Show this help and exit.\n";
    return out.str();
}

bool CommandLine::has(const std::string& name) const
{
    return values_.count(name) > 0 || spec(name).defaultValue.has_value();
}

bool CommandLine::flag(const std::string& name) const
{
    if (!spec(name).isFlag)
        throw std::logic_error("CommandLine: --" + name + " is not a flag");
    return values_.count(name) > 0;
}

std::string CommandLine::get(const std::string& name) const
{
    auto it = values_.find(name);
    if (it != values_.end())
        return it->second.back();
    const Spec& s = spec(name);
    if (!s.defaultValue)
        throw UsageError("missing option --" + name);
    return *s.defaultValue;
}

double CommandLine::getDouble(const std::string& name, double lo, double hi) const
{
    const std::string text = get(name);
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(value))
        throw UsageError("option --" + name + ": '" + text + "' is not a number");
    if (value < lo || value > hi)
    {
        std::ostringstream s;
        s << "option --" << name << ": " << text << " is outside [" << lo << ", " << hi << "]";
        throw UsageError(s.str());
    }
    return value;
}

long long CommandLine::toInt(const std::string& name, const std::string& text, long long lo, long long hi)
{
    char* end = nullptr;
    errno = 0;
    const long long value = std::strtoll(text.c_str(), &end, 10);
    if (end == text.c_str() || *end != '\0' || errno == ERANGE)
        throw UsageError("option --" + name + ": '" + text + "' is not an integer");
    if (value < lo || value > hi)
        throw UsageError("option --" + name + ": " + text + " is outside [" + std::to_string(lo) + ", " +
                         std::to_string(hi) + "]");
    return value;
}

long long CommandLine::getInt(const std::string& name, long long lo, long long hi) const
{
    return toInt(name, get(name), lo, hi);
}

std::vector<std::string> CommandLine::getAll(const std::string& name) const
{
    if (!spec(name).repeatable)
        throw std::logic_error("CommandLine: --" + name + " is not repeatable");
    auto it = values_.find(name);
    return it == values_.end() ? std::vector<std::string>{} : it->second;
}

std::vector<long long> CommandLine::getIntList(const std::string& name, long long lo, long long hi) const
{
    std::vector<long long> out;
    for (const auto& item : getList(name))
        out.push_back(toInt(name, item, lo, hi));
    return out;
}

std::vector<std::string> CommandLine::getList(const std::string& name) const
{
    const std::string text = get(name);
    std::vector<std::string> items;
    std::size_t begin = 0;
    while (true)
    {
        const std::size_t comma = text.find(',', begin);
        const std::string item =
            text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
        if (item.empty())
            throw UsageError("option --" + name + ": empty item in '" + text + "'");
        items.push_back(item);
        if (comma == std::string::npos)
            return items;
        begin = comma + 1;
    }
}
}  // namespace ompl_cdr
