#pragma once

#include <iosfwd>
#include <string>

#include "ompl_cdr/mapf/Problem.h"

namespace ompl_cdr::mapf
{
/// \brief The text format of mapf_solve --graph: a capacity graph, agents with sizes, options and caller
/// constraints, one directive per line (see docs/mapf.md for the full grammar):
/// \code
/// # comment
/// vertices 3 1.0            # add 3 vertices of capacity 1.0
/// vertex 0.6                # add one vertex of capacity 0.6
/// edge 0 1 1.0 2.5          # edge between vertices 0 and 1, capacity 1.0, length 2.5 (default 1)
/// agent 0 3 0.5             # start 0, goal 3, size 0.5 (default 1)
/// objective makespan        # soc (default) or makespan
/// exempt_start_goal true    # Problem::exemptStartAndGoalOccupancy
/// forbid_vertex 0 2 4       # agent 0 not at vertex 2 at t = 4 ('*' = any time)
/// forbid_edge 1 0 *         # agent 1 never on edge 0
/// forbid_joint_move * 0:1>2 1:2>2      # agent 0 moving 1->2 while agent 1 waits at 2
/// forbid_joint_position 3 0:1 1:2      # agents 0 at 1 and 1 at 2 at t = 3
/// \endcode
/// Vertex, edge and agent ids count from 0 in the order they appear. A move may name its edge: 0:1>2@5.
class GraphFile
{
public:
    /// \brief Throws ParseError naming the file, line and field on bad input (and a missing file).
    static Problem read(const std::string& path);
    static Problem parse(std::istream& in, const std::string& name);
    /// \brief Writes a Problem so that parse() reads it back identically.
    static void write(const Problem& problem, std::ostream& out);
};
}  // namespace ompl_cdr::mapf
