#pragma once

#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ompl_cdr
{
/// \brief Thrown for bad command-line input; what() says which option and why.
class UsageError : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

/// \brief The executables' strict `--name value` / `--name=value` / `--flag` options, parsed by
/// Boost.Program_options (no abbreviations, no short options but -h). Unknown options, missing or empty
/// values, repeated options and stray arguments are errors; the getters check numbers and ranges and
/// name the option in every message.
class CommandLine
{
public:
    CommandLine(std::string program, std::string summary);

    /// \brief An option taking a value, e.g. `--time 30`. \a defaultValue is shown in --help.
    void addOption(const std::string& name, const std::string& valueName, const std::string& help,
                   std::optional<std::string> defaultValue = std::nullopt, bool required = false);
    /// \brief An option that may be given several times, e.g. `--config A --config B`; read with getAll().
    void addRepeatable(const std::string& name, const std::string& valueName, const std::string& help,
                       bool required = false);
    /// \brief A boolean flag, e.g. `--json`.
    void addFlag(const std::string& name, const std::string& help);

    /// \brief Parses the arguments; throws UsageError on bad input. `--help` is always accepted.
    void parse(int argc, const char* const* argv);

    /// \brief The executables' start: parse(), then \a read (the tool's own reading and checking of the
    /// values, which throws UsageError). Prints the --help text to stdout, or a usage error to stderr as
    /// "program: message" and "(see program --help)".
    /// \return The exit code to stop with (0 after --help, 2 on bad input); nothing when the tool goes on.
    std::optional<int> parseOrExit(int argc, const char* const* argv, const std::function<void()>& read = {});

    bool helpRequested() const { return help_; }
    /// \brief The --help text.
    std::string usage() const;

    /// \brief True if the option was given (or has a default).
    bool has(const std::string& name) const;
    /// \brief True if the option was given on the command line.
    bool given(const std::string& name) const { return values_.count(name) > 0; }
    bool flag(const std::string& name) const;
    std::string get(const std::string& name) const;
    /// \brief The value as a finite number in [\a lo, \a hi]; throws UsageError naming the option otherwise.
    double getDouble(const std::string& name, double lo, double hi) const;
    /// \brief The value as an integer in [\a lo, \a hi]; throws UsageError naming the option otherwise.
    long long getInt(const std::string& name, long long lo, long long hi) const;
    /// \brief Every value of a repeatable option, in the order given.
    std::vector<std::string> getAll(const std::string& name) const;
    /// \brief The value split at commas (empty items are an error).
    std::vector<std::string> getList(const std::string& name) const;
    /// \brief The value split at commas, each an integer in [\a lo, \a hi].
    std::vector<long long> getIntList(const std::string& name, long long lo, long long hi) const;

private:
    struct Spec
    {
        std::string valueName;
        std::string help;
        std::optional<std::string> defaultValue;
        bool isFlag{false};
        bool required{false};
        bool repeatable{false};
    };
    const Spec& spec(const std::string& name) const;
    static long long toInt(const std::string& name, const std::string& text, long long lo, long long hi);

    std::string program_;
    std::string summary_;
    std::vector<std::string> order_;
    std::map<std::string, Spec> specs_;
    std::map<std::string, std::vector<std::string>> values_;  // every value given, in order
    bool help_{false};
};
}  // namespace ompl_cdr
