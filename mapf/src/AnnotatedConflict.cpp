#include "ompl_cdr/mapf/AnnotatedConflict.h"

#include <algorithm>

namespace ompl_cdr::mapf
{
bool AnnotatedConflictFinder::verticesConflict(std::size_t a, VertexId u, std::size_t b, VertexId v, Time t,
                                               AnnotatedConflict* conflict) const
{
    if (!problem_.annotations->vertexVertex(u, problem_.agentClass(a), v, problem_.agentClass(b)))
        return false;
    if (conflict)
        *conflict = {AnnotatedConflict::Type::VertexVertex, t, a, b, u, v};
    return true;
}

bool AnnotatedConflictFinder::stepsConflict(std::size_t a, const AgentStep& sa, std::size_t b,
                                            const AgentStep& sb, Time t, AnnotatedConflict* conflict) const
{
    const ConflictAnnotations& notes = *problem_.annotations;
    const ClassId ca = problem_.agentClass(a);
    const ClassId cb = problem_.agentClass(b);
    const bool aMoves = sa.edge != kNoEdge;
    const bool bMoves = sb.edge != kNoEdge;
    const auto report = [&](AnnotatedConflict::Type type, std::size_t x, std::size_t y, std::uint32_t first,
                            std::uint32_t second)
    {
        if (conflict)
            *conflict = {type, t, x, y, first, second};
        return true;
    };
    if (aMoves && bMoves && notes.edgeEdge(sa.edge, ca, sb.edge, cb))
        return report(AnnotatedConflict::Type::EdgeEdge, a, b, sa.edge, sb.edge);
    if (!aMoves && bMoves && notes.vertexEdge(sa.from, ca, sb.edge, cb))
        return report(AnnotatedConflict::Type::VertexEdge, a, b, sa.from, sb.edge);
    if (aMoves && !bMoves && notes.vertexEdge(sb.from, cb, sa.edge, ca))
        return report(AnnotatedConflict::Type::VertexEdge, b, a, sb.from, sa.edge);
    return verticesConflict(a, sa.to, b, sb.to, t + 1, conflict);
}

std::vector<AnnotatedConflict> AnnotatedConflictFinder::find(const std::vector<Path>& paths,
                                                             std::size_t limit) const
{
    std::vector<AnnotatedConflict> conflicts;
    Time horizon = 0;
    for (const Path& p : paths)
        horizon = std::max(horizon, p.cost());
    AnnotatedConflict c;
    for (std::size_t i = 0; i < paths.size(); ++i)
        for (std::size_t j = i + 1; j < paths.size(); ++j)
            if (verticesConflict(i, paths[i].at(0), j, paths[j].at(0), 0, &c))
                conflicts.push_back(c);
    for (Time t = 0; t < horizon && conflicts.size() < limit; ++t)
        for (std::size_t i = 0; i < paths.size(); ++i)
            for (std::size_t j = i + 1; j < paths.size(); ++j)
                if (stepsConflict(i, stepOf(paths[i], t), j, stepOf(paths[j], t), t, &c))
                    conflicts.push_back(c);
    if (conflicts.size() > limit)
        conflicts.resize(limit);
    return conflicts;
}

std::size_t AnnotatedConflictFinder::count(const std::vector<Path>& paths) const
{
    return find(paths).size();
}
}  // namespace ompl_cdr::mapf
