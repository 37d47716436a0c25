#include "ompl_cdr/mapf/AnnotatedCbsSolver.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <stdexcept>

#include "AnnotatedLowLevel.h"
#include "ompl_cdr/mapf/DistanceCache.h"
#include "ompl_cdr/mapf/SearchBudget.h"

namespace ompl_cdr::mapf
{
namespace
{
/// A constraint tree node: all constraints so far, one path and one cost lower bound per agent.
struct TreeNode
{
    std::vector<AnnotatedConstraint> constraints;
    std::vector<Path> paths;
    std::vector<Time> lowerBounds;
    std::uint64_t cost{0};
    std::uint64_t lowerBound{0};
    std::size_t conflictCount{0};
    AnnotatedConflict conflict;  ///< the first one, valid when conflictCount > 0
};

/// The two constraints that split \a c: agent c.a's part, then agent c.b's.
std::pair<AnnotatedConstraint, AnnotatedConstraint> splitConstraints(const AnnotatedConflict& c)
{
    using Kind = AnnotatedConstraint::Kind;
    switch (c.type)
    {
        case AnnotatedConflict::Type::VertexVertex:
            return {{c.a, Kind::Vertex, c.first, c.time}, {c.b, Kind::Vertex, c.second, c.time}};
        case AnnotatedConflict::Type::VertexEdge:
            return {{c.a, Kind::Wait, c.first, c.time}, {c.b, Kind::Edge, c.second, c.time}};
        case AnnotatedConflict::Type::EdgeEdge:
            break;
    }
    return {{c.a, Kind::Edge, c.first, c.time}, {c.b, Kind::Edge, c.second, c.time}};
}

/// One solve: the tree, its open and focal lists and the low level.
class Search
{
public:
    Search(const AnnotatedProblem& problem, double suboptimality, const Limits& limits)
        : problem_(problem),
          w_(suboptimality),
          budget_(limits),
          lowLevel_(problem, suboptimality),
          finder_(problem),
          open_(NodeLess<ByLowerBound>{this}),
          focal_(NodeLess<ByConflictsThenCost>{this}),
          waiting_(NodeLess<ByCost>{this})
    {
        DistanceCache cache(problem.graph);
        for (const Agent& agent : problem.agents)
            distances_.push_back(cache.distancesTo(agent.goal, 0.0));
    }

    Result run();

private:
    /// Orders node indices by a key of the node, then by index.
    template <typename Key>
    struct NodeLess
    {
        const Search* s;
        bool operator()(std::size_t x, std::size_t y) const
        {
            return std::pair(Key()(*s->nodes_[x]), x) < std::pair(Key()(*s->nodes_[y]), y);
        }
    };
    struct ByLowerBound
    {
        std::uint64_t operator()(const TreeNode& n) const { return n.lowerBound; }
    };
    struct ByConflictsThenCost
    {
        std::pair<std::size_t, std::uint64_t> operator()(const TreeNode& n) const
        {
            return {n.conflictCount, n.cost};
        }
    };
    struct ByCost
    {
        std::uint64_t operator()(const TreeNode& n) const { return n.cost; }
    };

    /// Plans agent \a agent of \a node under the node's constraints; false if it has no path.
    bool replan(TreeNode& node, std::size_t agent);
    void evaluate(TreeNode& node) const;
    void push(std::unique_ptr<TreeNode> node);
    /// Moves the nodes within w times the best lower bound into focal.
    void refreshFocal();
    std::size_t pop();
    Result finish(Result result) const;

    const AnnotatedProblem& problem_;
    double w_;
    SearchBudget budget_;
    AnnotatedLowLevel lowLevel_;
    AnnotatedConflictFinder finder_;
    std::vector<std::vector<std::uint32_t>> distances_;
    std::vector<std::unique_ptr<TreeNode>> nodes_;
    std::set<std::size_t, NodeLess<ByLowerBound>> open_;          ///< every unexpanded node
    std::set<std::size_t, NodeLess<ByConflictsThenCost>> focal_;  ///< those within the bound
    std::set<std::size_t, NodeLess<ByCost>> waiting_;             ///< the others
    double bound_{-1.0};
    std::uint64_t lowLevelCalls_{0};
};

bool Search::replan(TreeNode& node, std::size_t agent)
{
    ++lowLevelCalls_;
    const AgentConstraintTable table(node.constraints, agent, problem_.agents[agent].goal);
    auto planned = lowLevel_.plan(agent, distances_[agent], table, node.paths, budget_);
    if (!planned)
        return false;
    node.paths[agent] = std::move(planned->path);
    // More constraints never make an agent's optimum cheaper: keep the parent's bound if it is higher.
    node.lowerBounds[agent] = std::max(node.lowerBounds[agent], planned->lowerBound);
    return true;
}

void Search::evaluate(TreeNode& node) const
{
    node.cost = 0;
    node.lowerBound = 0;
    for (std::size_t i = 0; i < node.paths.size(); ++i)
    {
        node.cost += static_cast<std::uint64_t>(node.paths[i].cost());
        node.lowerBound += static_cast<std::uint64_t>(node.lowerBounds[i]);
    }
    const auto conflicts = finder_.find(node.paths);
    node.conflictCount = conflicts.size();
    if (!conflicts.empty())
        node.conflict = conflicts.front();
}

void Search::push(std::unique_ptr<TreeNode> node)
{
    const std::size_t index = nodes_.size();
    const bool inFocal = static_cast<double>(node->cost) <= bound_ + 1e-9;
    nodes_.push_back(std::move(node));
    open_.insert(index);
    if (inFocal)
        focal_.insert(index);
    else
        waiting_.insert(index);
}

void Search::refreshFocal()
{
    const double bound = w_ * static_cast<double>(nodes_[*open_.begin()]->lowerBound);
    if (bound <= bound_ && !focal_.empty())
        return;
    bound_ = std::max(bound_, bound);
    while (!waiting_.empty() && static_cast<double>(nodes_[*waiting_.begin()]->cost) <= bound_ + 1e-9)
    {
        focal_.insert(*waiting_.begin());
        waiting_.erase(waiting_.begin());
    }
    // Every node costs at most w times its own bound, so the best-bound node qualifies; guard rounding.
    if (focal_.empty())
    {
        focal_.insert(*open_.begin());
        waiting_.erase(*open_.begin());
    }
}

std::size_t Search::pop()
{
    refreshFocal();
    const std::size_t index = *focal_.begin();
    focal_.erase(focal_.begin());
    open_.erase(index);
    return index;
}

Result Search::finish(Result result) const
{
    result.highLevelExpanded = budget_.highLevelExpanded();
    result.highLevelGenerated = nodes_.size();
    result.lowLevelExpanded = budget_.lowLevelExpanded();
    result.lowLevelCalls = lowLevelCalls_;
    result.runtimeSeconds = budget_.elapsedSeconds();
    return result;
}

Result Search::run()
{
    Result result;
    const std::size_t n = problem_.numAgents();
    auto root = std::make_unique<TreeNode>();
    root->paths.resize(n);
    root->lowerBounds.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i)
        if (!replan(*root, i))
        {
            result.status = budget_.exhausted() ? Status::GaveUp : Status::NoSolution;
            result.reason = budget_.reason();
            result.message = budget_.exhausted() ? "limit hit planning agent " + std::to_string(i)
                                                 : "agent " + std::to_string(i) + " cannot reach its goal";
            return finish(result);
        }
    evaluate(*root);
    push(std::move(root));

    while (!open_.empty())
    {
        if (!budget_.chargeHighLevel())
        {
            result.reason = budget_.reason();
            result.lowerBound = static_cast<double>(nodes_[*open_.begin()]->lowerBound);
            result.message = "limit hit after " + std::to_string(nodes_.size()) + " nodes, " +
                             std::to_string(budget_.lowLevelExpanded()) + " low-level expansions";
            return finish(result);
        }
        const double bestBound = static_cast<double>(nodes_[*open_.begin()]->lowerBound);
        const TreeNode& node = *nodes_[pop()];
        if (node.conflictCount == 0)
        {
            result.status = Status::Solved;
            result.paths = node.paths;
            result.sumOfCosts = node.cost;
            for (const Path& p : node.paths)
                result.makespan = std::max<std::uint64_t>(result.makespan, p.cost());
            result.lowerBound = bestBound;
            result.optimal = w_ <= 1.0;
            result.message = std::to_string(nodes_.size()) + " constraint tree nodes, " +
                             std::to_string(budget_.lowLevelExpanded()) + " low-level expansions";
            return finish(result);
        }
        const auto [first, second] = splitConstraints(node.conflict);
        for (const AnnotatedConstraint& constraint : {first, second})
        {
            auto child = std::make_unique<TreeNode>(node);
            child->constraints.push_back(constraint);
            if (!replan(*child, constraint.agent))
            {
                if (budget_.exhausted())
                    break;
                continue;
            }
            evaluate(*child);
            push(std::move(child));
        }
    }
    if (budget_.exhausted())
    {
        result.reason = budget_.reason();
        result.message = "limit hit after " + std::to_string(nodes_.size()) + " nodes";
        return finish(result);
    }
    result.status = Status::NoSolution;
    result.message = "constraint tree exhausted after " + std::to_string(nodes_.size()) + " nodes";
    return finish(result);
}
}  // namespace

AnnotatedCbsSolver::AnnotatedCbsSolver(AnnotatedCbsOptions options) : options_(options)
{
    if (!(options_.suboptimality >= 1.0) || !std::isfinite(options_.suboptimality))
        throw std::invalid_argument("AnnotatedCbsSolver: suboptimality must be finite and >= 1");
}

std::string AnnotatedCbsSolver::name() const
{
    return options_.suboptimality > 1.0 ? "ecbs" : "cbs";
}

Result AnnotatedCbsSolver::solve(const AnnotatedProblem& problem, const Limits& limits) const
{
    if (const std::string error = problem.validationError(); !error.empty())
        throw std::invalid_argument("AnnotatedProblem: " + error);
    Search search(problem, options_.suboptimality, limits);
    return search.run();
}
}  // namespace ompl_cdr::mapf
