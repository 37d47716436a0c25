#include "ompl_cdr/CommandLine.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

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
    for (int i = 1; i < argc; ++i)
    {
        std::string arg = argv[i];
        if (arg == "--help" || arg == "-h")
        {
            help_ = true;
            continue;
        }
        if (arg.rfind("--", 0) != 0 || arg.size() == 2)
            throw UsageError("unexpected argument '" + arg + "'");
        std::string name = arg.substr(2);
        std::optional<std::string> inlineValue;
        if (const auto eq = name.find('='); eq != std::string::npos)
        {
            inlineValue = name.substr(eq + 1);
            name = name.substr(0, eq);
        }
        auto it = specs_.find(name);
        if (it == specs_.end())
            throw UsageError("unknown option --" + name);
        if (values_.count(name) && !it->second.repeatable)
            throw UsageError("option --" + name + " given twice");
        if (it->second.isFlag)
        {
            if (inlineValue)
                throw UsageError("option --" + name + " takes no value");
            values_[name] = "1";
            continue;
        }
        if (inlineValue)
            values_[name] = *inlineValue;
        else
        {
            if (i + 1 >= argc)
                throw UsageError("option --" + name + " needs a value (" + it->second.valueName + ")");
            values_[name] = argv[++i];
        }
        if (values_[name].empty())
            throw UsageError("option --" + name + " needs a non-empty value");
        if (it->second.repeatable)
            repeatedValues_[name].push_back(values_[name]);
    }
    if (help_)
        return;
    for (const auto& name : order_)
        if (specs_.at(name).required && !values_.count(name))
            throw UsageError("missing required option --" + name);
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
        return it->second;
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
    auto it = repeatedValues_.find(name);
    return it == repeatedValues_.end() ? std::vector<std::string>{} : it->second;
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
