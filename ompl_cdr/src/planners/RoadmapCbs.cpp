#include "ompl_cdr/planners/RoadmapCbs.h"

#include <algorithm>
#include <queue>
#include <tuple>

namespace ob = ompl::base;

namespace ompl_cdr
{
RoadmapCbs::RoadmapCbs(const std::vector<std::unique_ptr<RobotRoadmap>>& roadmaps,
                       std::shared_ptr<const CollisionChecker> checker,
                       std::shared_ptr<const CollisionChecker> inflated, double resolution,
                       const Options& options)
    : roadmaps_(roadmaps),
      search_(roadmaps, checker, inflated, resolution),
      finder_(roadmaps, checker, inflated, resolution),
      options_(options)
{
    search_.setWaitTime(options_.waitTime);
    search_.setMaxExpansions(options_.maxExpansions);
    search_.setConflictPenalty(options_.conflictPenalty);
}

void RoadmapCbs::evaluate(Node& node) const
{
    double makespan = 0.0, sum = 0.0;
    for (const TimedPath& path : node.paths)
    {
        makespan = std::max(makespan, path.endTime());
        sum += path.endTime();
    }
    const bool byMakespan = options_.objective == mapf::Objective::Makespan;
    node.primary = byMakespan ? makespan : sum;
    node.secondary = byMakespan ? sum : makespan;
    node.collisions = 0;
    node.first.reset();
    for (std::size_t a = 0; a < node.paths.size(); ++a)
        for (std::size_t b = a + 1; b < node.paths.size(); ++b)
            if (auto conflict = finder_.first(node.paths[a], node.paths[b]))
            {
                ++node.collisions;
                if (!node.first || conflict->time < node.first->time)
                    node.first = std::move(conflict);
            }
}

MotionConstraints RoadmapCbs::constraintsOf(long node, unsigned int robot) const
{
    MotionConstraints constraints;
    for (long k = node; k >= 0 && tree_[k].parent >= 0; k = tree_[k].parent)
        if (tree_[k].robot == robot)
            constraints.add(tree_[k].constraint);
    return constraints;
}

std::optional<TimedPath> RoadmapCbs::plan(unsigned int robot, const MotionConstraints& constraints,
                                          const std::vector<TimedPath>& others,
                                          const ob::PlannerTerminationCondition& ptc)
{
    ++lowLevelSearches_;
    std::vector<TimedPath> soft;
    for (const TimedPath& other : others)
        if (other.robot != robot)
            soft.push_back(other);
    const bool avoid = options_.conflictPenalty > 0.0 && !soft.empty();
    auto path =
        search_.plan(robot, roadmaps_[robot]->start(), {}, ptc, 0.0, &constraints, avoid ? &soft : nullptr);
    if (!path)
        troubled_[robot] = true;
    return path;
}

RoadmapCbs::Outcome RoadmapCbs::solve(const ob::PlannerTerminationCondition& ptc,
                                      const std::function<bool(const std::vector<TimedPath>&)>& accept)
{
    const auto robots = static_cast<unsigned int>(roadmaps_.size());
    tree_.clear();
    paths_.clear();
    split_.clear();
    troubled_.assign(robots, false);

    Node root;
    for (unsigned int r = 0; r < robots; ++r)
    {
        auto path = plan(r, MotionConstraints{}, root.paths, ptc);
        if (!path)
            return ptc() ? Outcome::Stopped : Outcome::Exhausted;
        root.paths.push_back(std::move(*path));
    }
    evaluate(root);
    tree_.push_back(std::move(root));

    // Best first by (objective, tie-break cost, colliding pairs, age).
    using Entry = std::tuple<double, double, std::size_t, std::size_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    open.push({tree_[0].primary, tree_[0].secondary, tree_[0].collisions, 0});
    std::size_t expanded = 0;
    while (!open.empty())
    {
        if (ptc())
            return Outcome::Stopped;
        if (expanded >= options_.maxNodes)
            return Outcome::Stalled;
        const auto index = static_cast<long>(std::get<3>(open.top()));
        open.pop();
        ++expanded;
        ++expandedNodes_;
        if (!tree_[index].first)
        {
            if (!accept || accept(tree_[index].paths))
            {
                paths_ = tree_[index].paths;
                return Outcome::Solved;
            }
            continue;
        }
        const TimedConflict conflict = *tree_[index].first;
        split_.push_back(conflict);
        for (int side = 0; side < 2; ++side)
        {
            const unsigned int robot = conflict.robots[side];
            troubled_[robot] = true;
            MotionConstraints constraints = constraintsOf(index, robot);
            constraints.add(conflict.constraints[side]);
            auto path = plan(robot, constraints, tree_[index].paths, ptc);
            if (!path)
                continue;
            Node child;
            child.parent = index;
            child.robot = robot;
            child.constraint = conflict.constraints[side];
            child.paths = tree_[index].paths;
            child.paths[robot] = std::move(*path);
            evaluate(child);
            tree_.push_back(std::move(child));
            const Node& added = tree_.back();
            open.push({added.primary, added.secondary, added.collisions, tree_.size() - 1});
        }
    }
    return ptc() ? Outcome::Stopped : Outcome::Exhausted;
}
}  // namespace ompl_cdr
