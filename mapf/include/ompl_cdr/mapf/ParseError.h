#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace ompl_cdr::mapf
{
/// \brief Bad input in a MovingAI or graph file; what() reads "file:line: field: message".
class ParseError : public std::runtime_error
{
public:
    ParseError(const std::string& file, std::size_t line, const std::string& field,
               const std::string& message);

    const std::string& file() const { return file_; }
    /// \brief 1-based line number (0 when the problem is not tied to a line).
    std::size_t line() const { return line_; }
    const std::string& field() const { return field_; }

private:
    std::string file_;
    std::size_t line_;
    std::string field_;
};
}  // namespace ompl_cdr::mapf
