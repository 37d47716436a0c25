#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ompl_cdr
{
/// \brief An ordered JSON object built field by field, printed on one line (the executables' `--json`
/// output). Non-finite numbers print as null.
class JsonObject
{
public:
    JsonObject& add(const std::string& key, const std::string& value);
    JsonObject& add(const std::string& key, const char* value);
    JsonObject& add(const std::string& key, double value);
    JsonObject& add(const std::string& key, int value);
    JsonObject& add(const std::string& key, long long value);
    JsonObject& add(const std::string& key, unsigned long value);
    JsonObject& add(const std::string& key, unsigned int value);
    JsonObject& add(const std::string& key, bool value);
    /// \brief A nested object.
    JsonObject& add(const std::string& key, const JsonObject& value);
    /// \brief A list of strings.
    JsonObject& add(const std::string& key, const std::vector<std::string>& value);
    /// \brief A list of objects.
    JsonObject& add(const std::string& key, const std::vector<JsonObject>& value);
    /// \brief The value, or null when empty.
    JsonObject& addOptional(const std::string& key, const std::optional<std::string>& value);
    JsonObject& addOptional(const std::string& key, const std::optional<double>& value);
    JsonObject& addNull(const std::string& key);

    /// \brief The object as one line of JSON.
    std::string str() const;

    /// \brief \a text as a JSON string literal (quoted, escaped).
    static std::string quote(const std::string& text);
    /// \brief \a value as a JSON number (shortest round-trip form), null if not finite.
    static std::string number(double value);

private:
    JsonObject& raw(const std::string& key, std::string json);
    std::vector<std::pair<std::string, std::string>> fields_;
};
}  // namespace ompl_cdr
