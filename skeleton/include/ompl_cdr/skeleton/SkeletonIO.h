#pragma once

#include <iosfwd>
#include <stdexcept>
#include <string>

#include "ompl_cdr/skeleton/Skeleton.h"

namespace ompl_cdr::skeleton
{
/// \brief A skeleton file that cannot be read or written. what() names the file and, for a parse
/// error, the line.
class SkeletonIOError : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

/// \brief Writes \a skeleton in the text format of docs/skeleton.md (lossless: load gives an equal
/// skeleton).
void saveSkeleton(const Skeleton& skeleton, std::ostream& out);
/// \brief Writes \a skeleton to the file \a path. Throws SkeletonIOError if it cannot be written.
void saveSkeleton(const Skeleton& skeleton, const std::string& path);

/// \brief Reads a skeleton in the text format of docs/skeleton.md. \a name is used in error messages.
/// Throws SkeletonIOError naming \a name, the line and what is wrong.
Skeleton loadSkeleton(std::istream& in, const std::string& name = "<stream>");
/// \brief Reads the skeleton file \a path.
Skeleton loadSkeleton(const std::string& path);
}  // namespace ompl_cdr::skeleton
