#include "ompl_cdr/mapf/ParseError.h"

namespace ompl_cdr::mapf
{
namespace
{
std::string describe(const std::string& file, std::size_t line, const std::string& field,
                     const std::string& message)
{
    std::string text = file;
    if (line > 0)
        text += ":" + std::to_string(line);
    text += ": ";
    if (!field.empty())
        text += field + ": ";
    return text + message;
}
}  // namespace

ParseError::ParseError(const std::string& file, std::size_t line, const std::string& field,
                       const std::string& message)
    : std::runtime_error(describe(file, line, field, message)), file_(file), line_(line), field_(field)
{
}
}  // namespace ompl_cdr::mapf
