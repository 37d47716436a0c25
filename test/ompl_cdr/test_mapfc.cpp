// MAPFC (issue 15 part 2): the roadmap's conflict annotations against geometry (symmetric, every
// annotated pair in contact, non-annotated pairs apart) and validated plans on the shipped inlet and
// hallway_cross.

#include <gtest/gtest.h>

#include <ompl/util/Console.h>
#include <filesystem>
#include <random>

#include "FoundationTestUtil.h"
#include "ompl_cdr/PlannerFactory.h"
#include "ompl_cdr/ProblemFactory.h"
#include "ompl_cdr/mapf/AnnotatedConflict.h"
#include "ompl_cdr/planners/MAPFC.h"
#include "ompl_cdr/planners/RoadmapAnnotator.h"
#include "ompl_cdr/planners/SpaceTimeSearch.h"

using namespace ompl_cdr;
namespace ob = ompl::base;

namespace
{

/// MAPFC's plan for \a p, checked by the motion validator and the independent validator.
std::shared_ptr<MAPFC> planAndValidate(const MultiRobotProblemPtr& p, double seconds)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto planner = std::dynamic_pointer_cast<MAPFC>(PlannerFactory::instance().create("MAPFC", *p));
    p->setup()->setPlanner(planner);
    EXPECT_EQ(p->setup()->solve(seconds), ob::PlannerStatus::EXACT_SOLUTION);
    if (!p->setup()->haveExactSolutionPath())
        return planner;
    const auto& path = p->setup()->getSolutionPath();
    EXPECT_TRUE(compositePathValid(p->spaceInformation(), path));
    EXPECT_TRUE(p->goal()->isSatisfied(path.getState(path.getStateCount() - 1)));
    const auto violation = p->validator().firstViolation(p->makePlan(path));
    EXPECT_FALSE(violation) << violation->describe();
    return planner;
}

Eigen::Isometry3d at(const Eigen::Vector3d& position)
{
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = position;
    return pose;
}

/// The points of segments \a p0-\a p1 and \a q0-\a q1 closest to each other (by dense sampling: the
/// test does not reuse the annotator's closed form).
std::pair<Eigen::Vector3d, Eigen::Vector3d> closestPoints(const Eigen::Vector3d& p0,
                                                          const Eigen::Vector3d& p1,
                                                          const Eigen::Vector3d& q0,
                                                          const Eigen::Vector3d& q1)
{
    std::pair<Eigen::Vector3d, Eigen::Vector3d> best{p0, q0};
    double bestDistance = (p0 - q0).norm();
    const int steps = 150;
    for (int i = 0; i <= steps; ++i)
        for (int j = 0; j <= steps; ++j)
        {
            const Eigen::Vector3d p = p0 + (p1 - p0) * (double(i) / steps);
            const Eigen::Vector3d q = q0 + (q1 - q0) * (double(j) / steps);
            if ((p - q).norm() < bestDistance)
                bestDistance = (p - q).norm(), best = {p, q};
        }
    return best;
}
}  // namespace

// Every annotated pair (both orders present) puts the two robots, at the closest points of their
// elements, in contact according to FCL; pairs that are not annotated keep them apart even there.
TEST(MAPFC, AnnotationsAreSymmetricAndMatchTheRobotsGeometry)
{
    if (!std::filesystem::exists(test::shippedScenario("inlet")))
        GTEST_SKIP() << test::shippedScenario("inlet") << " not found";
    auto p = ProblemFactory::fromFile(test::shippedScenario("inlet"), 2);
    auto planner = planAndValidate(p, 20.0);
    const mapf::AnnotatedProblem& problem = planner->mapfProblem();
    ASSERT_TRUE(problem.annotations);
    const mapf::ConflictAnnotations& notes = *problem.annotations;
    EXPECT_EQ(notes.symmetryError(), "");
    const mapf::Graph& g = *problem.graph;
    const auto& positions = planner->roadmap()->positions();
    const CollisionChecker& checker = *p->checker();
    const unsigned a = 0, b = 1;
    const mapf::ClassId ca = problem.agentClass(a), cb = problem.agentClass(b);
    const auto contact = [&](const Eigen::Vector3d& pa, const Eigen::Vector3d& pb)
    { return !checker.pairFree(a, at(pa), b, at(pb)); };
    const auto ends = [&](mapf::EdgeId e) {
        return std::pair{positions[g.edgeSource(e)], positions[g.edgeTarget(e)]};
    };

    std::size_t annotated = 0, apart = 0;
    for (mapf::VertexId u = 0; u < g.numVertices(); ++u)
        for (mapf::VertexId v = 0; v < g.numVertices(); ++v)
        {
            const bool note = notes.vertexVertex(u, ca, v, cb);
            EXPECT_EQ(note, notes.vertexVertex(v, cb, u, ca));
            EXPECT_EQ(note, contact(positions[u], positions[v])) << "vertices " << u << ", " << v;
            note ? ++annotated : ++apart;
        }
    std::mt19937 rng(3);
    std::uniform_int_distribution<mapf::VertexId> vertex(0, static_cast<mapf::VertexId>(g.numVertices() - 1));
    std::uniform_int_distribution<mapf::EdgeId> edge(0, static_cast<mapf::EdgeId>(g.numEdges() - 1));
    for (int k = 0; k < 300; ++k)
    {
        const mapf::VertexId u = vertex(rng);
        const mapf::EdgeId e = edge(rng), f = edge(rng);
        const auto [e0, e1] = ends(e);
        const auto [f0, f1] = ends(f);
        const bool ve = notes.vertexEdge(u, ca, e, cb);
        EXPECT_EQ(
            ve, notes.edgeVertices(e, cb, ca).end() !=
                    std::find(notes.edgeVertices(e, cb, ca).begin(), notes.edgeVertices(e, cb, ca).end(), u));
        const auto [onVertex, onEdge] = closestPoints(positions[u], positions[u], e0, e1);
        EXPECT_EQ(ve, contact(onVertex, onEdge)) << "vertex " << u << ", edge " << e;
        const bool ee = notes.edgeEdge(e, ca, f, cb);
        EXPECT_EQ(ee, notes.edgeEdge(f, cb, e, ca));
        const auto [onE, onF] = closestPoints(e0, e1, f0, f1);
        EXPECT_EQ(ee, contact(onE, onF)) << "edges " << e << ", " << f;
        (ve ? annotated : apart) += 1;
        (ee ? annotated : apart) += 1;
    }
    EXPECT_GT(annotated, 50u);
    EXPECT_GT(apart, 50u);
}

TEST(MAPFC, SolvesInletAndHallwayCrossWithValidatedPlans)
{
    for (const std::string name : {"inlet", "hallway_cross"})
    {
        if (!std::filesystem::exists(test::shippedScenario(name)))
            GTEST_SKIP() << test::shippedScenario(name) << " not found";
        SCOPED_TRACE(name);
        auto p = ProblemFactory::fromFile(test::shippedScenario(name), 2);
        auto planner = planAndValidate(p, 30.0);
        // The discrete plan has no annotated conflict, and each robot ends at its own goal vertex.
        const auto& plan = planner->discretePlan();
        ASSERT_EQ(plan.size(), 2u);
        EXPECT_EQ(mapf::AnnotatedConflictFinder(planner->mapfProblem()).count(plan), 0u);
        for (unsigned r = 0; r < 2; ++r)
            EXPECT_EQ(plan[r].vertices.back(), planner->roadmap()->goalVertex(r));
        ob::PlannerData data(p->spaceInformation());
        planner->getPlannerData(data);
        EXPECT_GT(data.numVertices(), 1u);
        EXPECT_NE(data.properties["annotations INTEGER"], "0");
        // A second solve() returns the same path; clear() forgets everything.
        const std::size_t states = p->setup()->getSolutionPath().getStateCount();
        EXPECT_EQ(planner->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_EQ(p->setup()
                      ->getProblemDefinition()
                      ->getSolutionPath()
                      ->as<ompl::geometric::PathGeometric>()
                      ->getStateCount(),
                  states);
        planner->clear();
        EXPECT_EQ(planner->roadmap(), nullptr);
        EXPECT_TRUE(planner->discretePlan().empty());
    }
}

TEST(MAPFC, ParametersAreDeclared)
{
    auto p = ProblemFactory::fromFile(test::shippedScenario("inlet"), 2);
    auto planner = PlannerFactory::instance().create("MAPFC", *p);
    for (const char* name : {"sparse_delta", "dense_delta", "stretch_factor", "roadmap_failures",
                             "suboptimality", "mapf_budget"})
        EXPECT_TRUE(planner->params().hasParam(name)) << name;
    EXPECT_TRUE(planner->params().setParam("suboptimality", "1.5"));
    EXPECT_DOUBLE_EQ(std::dynamic_pointer_cast<MAPFC>(planner)->getSuboptimality(), 1.5);
}
