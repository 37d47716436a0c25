#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ompl_cdr
{
/// \brief An ordered JSON object built field by field, printed on one line (the executables' `--json`
/// output). A thin layer over nlohmann::ordered_json: fields keep their insertion order, non-finite
/// numbers print as null, invalid UTF-8 in strings is replaced (U+FFFD) rather than thrown on.
class JsonObject
{
public:
    JsonObject& add(const std::string& key, const std::string& value) { return set(key, value); }
    JsonObject& add(const std::string& key, const char* value) { return set(key, std::string(value)); }
    JsonObject& add(const std::string& key, double value) { return set(key, value); }
    JsonObject& add(const std::string& key, int value) { return set(key, value); }
    JsonObject& add(const std::string& key, long long value) { return set(key, value); }
    JsonObject& add(const std::string& key, unsigned long value) { return set(key, value); }
    JsonObject& add(const std::string& key, unsigned int value) { return set(key, value); }
    JsonObject& add(const std::string& key, bool value) { return set(key, value); }
    /// \brief A nested object.
    JsonObject& add(const std::string& key, const JsonObject& value) { return set(key, value.json_); }
    /// \brief A list of strings.
    JsonObject& add(const std::string& key, const std::vector<std::string>& value) { return set(key, value); }
    /// \brief A list of objects.
    JsonObject& add(const std::string& key, const std::vector<JsonObject>& value);
    /// \brief The value, or null when empty.
    JsonObject& addOptional(const std::string& key, const std::optional<std::string>& value);
    JsonObject& addOptional(const std::string& key, const std::optional<double>& value);
    JsonObject& addNull(const std::string& key) { return set(key, nullptr); }

    /// \brief The object as one line of JSON.
    std::string str() const;

    /// \brief \a text as a JSON string literal (quoted, escaped).
    static std::string quote(const std::string& text);
    /// \brief \a value as a JSON number (shortest round-trip form), null if not finite.
    static std::string number(double value);

private:
    template <typename T>
    JsonObject& set(const std::string& key, T&& value)
    {
        json_[key] = std::forward<T>(value);
        return *this;
    }
    nlohmann::ordered_json json_ = nlohmann::ordered_json::object();
};
}  // namespace ompl_cdr
