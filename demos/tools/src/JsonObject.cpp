#include "ompl_cdr/JsonObject.h"

namespace ompl_cdr
{
namespace
{
std::string dump(const nlohmann::ordered_json& json)
{
    return json.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}
}  // namespace

JsonObject& JsonObject::add(const std::string& key, const std::vector<JsonObject>& value)
{
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const JsonObject& o : value)
        list.push_back(o.json_);
    return set(key, std::move(list));
}

JsonObject& JsonObject::addOptional(const std::string& key, const std::optional<std::string>& value)
{
    return value ? set(key, *value) : addNull(key);
}

JsonObject& JsonObject::addOptional(const std::string& key, const std::optional<double>& value)
{
    return value ? set(key, *value) : addNull(key);
}

std::string JsonObject::str() const
{
    return dump(json_);
}

std::string JsonObject::quote(const std::string& text)
{
    return dump(nlohmann::ordered_json(text));
}

std::string JsonObject::number(double value)
{
    return dump(nlohmann::ordered_json(value));  // NaN and infinities dump as null
}
}  // namespace ompl_cdr
