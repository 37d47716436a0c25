#include "ompl_cdr/JsonObject.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace ompl_cdr
{
std::string JsonObject::quote(const std::string& text)
{
    std::string out = "\"";
    for (unsigned char c : text)
    {
        switch (c)
        {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\t':
                out += "\\t";
                break;
            case '\r':
                out += "\\r";
                break;
            default:
                if (c < 0x20)
                {
                    char buf[8];
                    std::snprintf(buf, sizeof buf, "\\u%04x", c);
                    out += buf;
                }
                else
                    out += static_cast<char>(c);
        }
    }
    return out + "\"";
}

std::string JsonObject::number(double value)
{
    if (!std::isfinite(value))
        return "null";
    // The shortest precision that reads back as the same double.
    char buf[32];
    for (int precision = 6; precision <= 17; ++precision)
    {
        std::snprintf(buf, sizeof buf, "%.*g", precision, value);
        if (std::strtod(buf, nullptr) == value)
            break;
    }
    return buf;
}

JsonObject& JsonObject::raw(const std::string& key, std::string json)
{
    fields_.emplace_back(key, std::move(json));
    return *this;
}

JsonObject& JsonObject::add(const std::string& key, const std::string& value)
{
    return raw(key, quote(value));
}
JsonObject& JsonObject::add(const std::string& key, const char* value)
{
    return raw(key, quote(value));
}
JsonObject& JsonObject::add(const std::string& key, double value)
{
    return raw(key, number(value));
}
JsonObject& JsonObject::add(const std::string& key, int value)
{
    return raw(key, std::to_string(value));
}
JsonObject& JsonObject::add(const std::string& key, long long value)
{
    return raw(key, std::to_string(value));
}
JsonObject& JsonObject::add(const std::string& key, unsigned long value)
{
    return raw(key, std::to_string(value));
}
JsonObject& JsonObject::add(const std::string& key, unsigned int value)
{
    return raw(key, std::to_string(value));
}
JsonObject& JsonObject::add(const std::string& key, bool value)
{
    return raw(key, value ? "true" : "false");
}
JsonObject& JsonObject::add(const std::string& key, const JsonObject& value)
{
    return raw(key, value.str());
}
JsonObject& JsonObject::add(const std::string& key, const std::vector<std::string>& value)
{
    std::string list = "[";
    for (std::size_t i = 0; i < value.size(); ++i)
        list += (i ? "," : "") + quote(value[i]);
    return raw(key, list + "]");
}
JsonObject& JsonObject::add(const std::string& key, const std::vector<JsonObject>& value)
{
    std::string list = "[";
    for (std::size_t i = 0; i < value.size(); ++i)
        list += (i ? "," : "") + value[i].str();
    return raw(key, list + "]");
}
JsonObject& JsonObject::addOptional(const std::string& key, const std::optional<std::string>& value)
{
    return value ? add(key, *value) : addNull(key);
}
JsonObject& JsonObject::addOptional(const std::string& key, const std::optional<double>& value)
{
    return value ? add(key, *value) : addNull(key);
}
JsonObject& JsonObject::addNull(const std::string& key)
{
    return raw(key, "null");
}

std::string JsonObject::str() const
{
    std::string out = "{";
    for (std::size_t i = 0; i < fields_.size(); ++i)
        out += (i ? "," : "") + quote(fields_[i].first) + ":" + fields_[i].second;
    return out + "}";
}
}  // namespace ompl_cdr
