// MultiRobotSpace's one-block composite states: every robot's SE2/SE3 component is laid out as OMPL's own
// CompoundStateSpace states are (copy, serialisation, interpolation, real-vector views agree with a plain
// OMPL compound space over the same subspaces), and no two robots' components overlap.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "FoundationTestUtil.h"
#include "ompl_cdr/MultiRobotSpace.h"

using namespace ompl_cdr;
using namespace ompl_cdr::test;
namespace ob = ompl::base;

namespace
{
Scenario team(int dimension, int robots)
{
    Scenario s = dimension == 2 ? room2(50, 50) : room3(50);
    for (int i = 0; i < robots; ++i)
    {
        const double x = 1.0 + (i % 40), y = 1.0 + (i / 40);
        if (dimension == 2)
            s.robots.push_back(robot("r" + std::to_string(i), disc(0.3), pose2(x, y), pose2(y, x)));
        else
            s.robots.push_back(robot("r" + std::to_string(i), sphere(0.3), pose3(x, y, 2), pose3(y, x, 3)));
    }
    return s;
}

/// The bytes OMPL's serialisation writes for \a state: every robot's position and rotation values.
std::vector<char> bytes(const ob::StateSpace& space, const ob::State* state)
{
    std::vector<char> out(space.getSerializationLength());
    space.serialize(out.data(), state);
    return out;
}

class MultiRobotSpaceLayout : public ::testing::TestWithParam<std::pair<int, int>>
{
};
}  // namespace

TEST_P(MultiRobotSpaceLayout, StatesBehaveAsOmplCompoundStatesOverTheSameSubspaces)
{
    const auto [dimension, robots] = GetParam();
    auto space = std::make_shared<MultiRobotSpace>(team(dimension, robots));
    auto plain = std::make_shared<ob::CompoundStateSpace>();  // OMPL's own allocation, one block per object
    for (int i = 0; i < robots; ++i)
        plain->addSubspace(space->getSubspace(i), 1.0);
    space->setup();
    plain->setup();
    ASSERT_EQ(space->getSerializationLength(), plain->getSerializationLength());
    ASSERT_EQ(space->getDimension(), plain->getDimension());

    ob::StateSamplerPtr sampler = space->allocStateSampler();
    ob::State* a = space->allocState();
    ob::State* b = space->allocState();
    ob::State* mid = space->allocState();
    ob::State* pa = plain->allocState();
    ob::State* pb = plain->allocState();
    ob::State* pmid = plain->allocState();
    for (int k = 0; k < 20; ++k)
    {
        sampler->sampleUniform(a);
        sampler->sampleUniform(b);
        plain->copyState(pa, a);
        plain->copyState(pb, b);
        EXPECT_EQ(bytes(*space, a), bytes(*plain, pa));
        EXPECT_EQ(space->distance(a, b), plain->distance(pa, pb));
        space->interpolate(a, b, 0.3, mid);
        plain->interpolate(pa, pb, 0.3, pmid);
        EXPECT_EQ(bytes(*space, mid), bytes(*plain, pmid));

        std::vector<double> reals, plainReals;
        space->copyToReals(reals, a);
        plain->copyToReals(plainReals, pa);
        EXPECT_EQ(reals, plainReals);
        space->copyFromReals(mid, plainReals);
        EXPECT_TRUE(space->equalStates(mid, a));

        ob::State* clone = space->cloneState(b);
        EXPECT_EQ(bytes(*space, clone), bytes(*plain, pb));
        space->freeState(clone);
    }

    // Distinct poses for every robot read back unchanged: no robot's component shares memory with another's.
    for (int i = 0; i < robots; ++i)
    {
        Pose p = dimension == 2
                     ? pose2(0.01 * i, 0.02 * i, 0.001 * i)
                     : pose3(0.01 * i, 0.02 * i, 0.03 * i,
                             Eigen::Quaterniond(Eigen::AngleAxisd(0.001 * i, Eigen::Vector3d::UnitX())));
        space->setPose(a, i, p);
    }
    for (int i = 0; i < robots; ++i)
    {
        const Pose p = space->pose(a, i);
        EXPECT_DOUBLE_EQ(p.position.x(), 0.01 * i);
        EXPECT_DOUBLE_EQ(p.position.y(), 0.02 * i);
        if (dimension == 2)
            EXPECT_DOUBLE_EQ(p.yaw, 0.001 * i);
        else
        {
            EXPECT_DOUBLE_EQ(p.position.z(), 0.03 * i);
            EXPECT_NEAR(p.orientation.angularDistance(
                            Eigen::Quaterniond(Eigen::AngleAxisd(0.001 * i, Eigen::Vector3d::UnitX()))),
                        0.0, 1e-9);
        }
    }
    for (ob::State* s : {a, b, mid})
        space->freeState(s);
    for (ob::State* s : {pa, pb, pmid})
        plain->freeState(s);
}

INSTANTIATE_TEST_SUITE_P(TwoAndThreeDimensions, MultiRobotSpaceLayout,
                         ::testing::Values(std::pair{2, 1}, std::pair{2, 7}, std::pair{2, 100},
                                           std::pair{3, 1}, std::pair{3, 6}, std::pair{3, 100}),
                         [](const auto& info) {
                             return std::to_string(info.param.first) + "D_" +
                                    std::to_string(info.param.second);
                         });
