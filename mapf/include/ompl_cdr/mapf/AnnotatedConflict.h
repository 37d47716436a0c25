#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "ompl_cdr/mapf/AnnotatedProblem.h"
#include "ompl_cdr/mapf/Path.h"

namespace ompl_cdr::mapf
{
/// \brief Two agents using annotated-conflicting elements at the same time (see AnnotatedProblem).
struct AnnotatedConflict
{
    enum class Type : std::uint8_t
    {
        VertexVertex,  ///< \a first = agent a's vertex, \a second = agent b's vertex, both at \a time
        VertexEdge,    ///< \a first = the vertex where a waits, \a second = b's edge, \a time to \a time + 1
        EdgeEdge       ///< \a first = a's edge, \a second = b's edge, \a time to \a time + 1
    };
    Type type{Type::VertexVertex};
    Time time{0};
    std::size_t a{0};
    std::size_t b{0};
    std::uint32_t first{0};
    std::uint32_t second{0};
};

/// \brief One agent's step from time t to t + 1: from \a from along \a edge (kNoEdge: a wait) to \a to.
struct AgentStep
{
    VertexId from;
    EdgeId edge;
    VertexId to;
};

/// \brief Finds the annotated conflicts of paths (padded: agents stay at their last vertex).
class AnnotatedConflictFinder
{
public:
    explicit AnnotatedConflictFinder(const AnnotatedProblem& problem) : problem_(problem) {}

    /// \brief The conflicts of \a paths (one per agent) in the order of the step they occur in (the
    /// vertices at time 0, then step 0 -> 1 with the vertices at 1, ...), then agent pair; at most \a limit.
    std::vector<AnnotatedConflict> find(const std::vector<Path>& paths,
                                        std::size_t limit = std::numeric_limits<std::size_t>::max()) const;
    /// \brief The number of conflicting (agent pair, time) occurrences in \a paths.
    std::size_t count(const std::vector<Path>& paths) const;

    /// \brief Whether agent \a a's step \a sa and agent \a b's step \a sb, both from \a t to \a t + 1,
    /// conflict, counting the vertices at t + 1 but not those at t. Fills \a conflict if not null.
    bool stepsConflict(std::size_t a, const AgentStep& sa, std::size_t b, const AgentStep& sb, Time t,
                       AnnotatedConflict* conflict = nullptr) const;
    /// \brief Whether agents \a a and \a b conflict at vertices \a u and \a v at time \a t.
    bool verticesConflict(std::size_t a, VertexId u, std::size_t b, VertexId v, Time t,
                          AnnotatedConflict* conflict = nullptr) const;

    /// \brief Agent \a path's step from \a t to \a t + 1 (a wait after its end).
    static AgentStep stepOf(const Path& path, Time t) { return {path.at(t), path.edgeAt(t), path.at(t + 1)}; }

private:
    const AnnotatedProblem& problem_;
};
}  // namespace ompl_cdr::mapf
