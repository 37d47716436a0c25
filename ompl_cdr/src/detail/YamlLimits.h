#pragma once

// Size, depth and node-count limits of YAML input, checked before yaml-cpp builds a node tree (whose memory
// is about 20 bytes per input byte and whose parser recurses once per nesting level).

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace ompl_cdr::detail
{
/// A limit the input breaks: what, and where (0-based line and column, -1 if unknown).
class YamlLimitError : public std::runtime_error
{
public:
    YamlLimitError(const std::string& what, int line, int column, std::string key = "")
        : std::runtime_error(what), line_(line), column_(column), key_(std::move(key))
    {
    }
    int line() const { return line_; }
    int column() const { return column_; }
    /// The YAML path of the offending node, e.g. robots[2].name ("" at the top).
    const std::string& key() const { return key_; }

private:
    int line_, column_;
    std::string key_;
};

/// \brief The whole of \a path as text; throws YamlLimitError if it is larger than \a maxBytes, and
/// std::runtime_error if it cannot be read.
std::string readLimitedFile(const std::string& path, std::uintmax_t maxBytes);

/// \brief Streams \a text through yaml-cpp's event parser (no node tree) and throws YamlLimitError at the
/// first collection nested deeper than \a maxDepth, when more than \a maxNodes nodes (aliases counted as
/// the nodes they repeat) would be built, when the parser reports more nodes than \a text can hold (yaml-cpp
/// repeats nodes endlessly on some malformed input), or at the first duplicate key of a mapping. Syntax
/// errors are left to the real parse (YAML::ParserException passes through).
void checkYamlLimits(const std::string& text, int maxDepth, std::size_t maxNodes);
}  // namespace ompl_cdr::detail
