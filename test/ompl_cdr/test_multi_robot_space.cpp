// MultiRobotSpace's one-block composite states: every robot's SE2/SE3 component is laid out as OMPL's own
// CompoundStateSpace states are (copy, serialisation, interpolation, real-vector views agree with a plain
// OMPL compound space over the same subspaces), and no two robots' components overlap.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <thread>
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

/// Expects every robot's pose in \a a and \a b (states of \a space, or of any compound space over its
/// subspaces) to be the same, bit for bit.
void expectSamePoses(const MultiRobotSpace& space, const ob::State* a, const ob::State* b)
{
    for (unsigned int i = 0; i < space.robotCount(); ++i)
    {
        EXPECT_EQ(space.position(a, i), space.position(b, i)) << "robot " << i;
        if (space.dimension() == 2)
            EXPECT_EQ(space.yaw(a, i), space.yaw(b, i)) << "robot " << i;
        else
            EXPECT_EQ(space.orientation(a, i).coeffs(), space.orientation(b, i).coeffs()) << "robot " << i;
    }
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
        // Copies between one-block states and OMPL's own, either way, keep every pose.
        plain->copyState(pa, a);
        plain->copyState(pb, b);
        expectSamePoses(*space, a, pa);
        expectSamePoses(*space, b, pb);
        space->copyState(mid, pb);
        expectSamePoses(*space, mid, b);
        space->copyState(mid, a);
        expectSamePoses(*space, mid, a);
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
        expectSamePoses(*space, mid, a);

        ob::State* clone = space->cloneState(b);
        expectSamePoses(*space, clone, b);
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
        EXPECT_EQ(p.position.x(), 0.01 * i);
        EXPECT_EQ(p.position.y(), 0.02 * i);
        if (dimension == 2)
            EXPECT_EQ(p.yaw, 0.001 * i);
        else
        {
            EXPECT_EQ(p.position.z(), 0.03 * i);
            // setPose stores the normalised quaternion.
            const Eigen::Quaterniond q =
                Eigen::Quaterniond(Eigen::AngleAxisd(0.001 * i, Eigen::Vector3d::UnitX())).normalized();
            EXPECT_EQ(p.orientation.coeffs(), q.coeffs());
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

namespace
{
/// Sets every robot of \a state to a pose that encodes \a tag and the robot.
void stamp(const MultiRobotSpace& space, ob::State* state, int tag)
{
    for (unsigned int i = 0; i < space.robotCount(); ++i)
    {
        Pose p;
        p.position = Eigen::Vector3d(tag, i, 0.5);
        p.yaw = 0.001 * i;
        space.setPose(state, i, p);
    }
}

/// True if every robot of \a state still has stamp()'s pose for \a tag.
bool stamped(const MultiRobotSpace& space, const ob::State* state, int tag)
{
    for (unsigned int i = 0; i < space.robotCount(); ++i)
    {
        const Eigen::Vector3d p = space.position(state, i);
        if (p.x() != tag || p.y() != i || (space.dimension() == 2 && space.yaw(state, i) != 0.001 * i))
            return false;
    }
    return true;
}
}  // namespace

TEST(MultiRobotSpacePool, ManyStatesAcrossChunksStayApartAndFreedBlocksAreReused)
{
    // 100 robots: ~9 kB a state, so 3000 states span several pool chunks.
    auto space = std::make_shared<MultiRobotSpace>(team(2, 100));
    space->setup();
    std::vector<ob::State*> states;
    for (int k = 0; k < 3000; ++k)
    {
        states.push_back(space->allocState());
        stamp(*space, states.back(), k);
    }
    for (int k = 0; k < 3000; ++k)
        ASSERT_TRUE(stamped(*space, states[k], k)) << k;
    // Free every other state; new ones take blocks again and overwrite none of the live ones.
    for (int k = 0; k < 3000; k += 2)
        space->freeState(states[k]);
    for (int k = 0; k < 3000; k += 2)
    {
        states[k] = space->allocState();
        stamp(*space, states[k], -k - 1);
    }
    for (int k = 0; k < 3000; ++k)
        ASSERT_TRUE(stamped(*space, states[k], k % 2 ? k : -k - 1)) << k;
    // OMPL's own operations on pooled states.
    ob::State* copy = space->cloneState(states[1]);
    EXPECT_TRUE(stamped(*space, copy, 1));
    EXPECT_DOUBLE_EQ(space->distance(copy, states[1]), 0.0);
    space->freeState(copy);
    for (ob::State* s : states)
        space->freeState(s);
}

TEST(MultiRobotSpacePool, ThreadsAllocatingAndFreeingGetDistinctBlocks)
{
    auto space = std::make_shared<MultiRobotSpace>(team(3, 7));
    space->setup();
    auto work = [&](int thread, bool& ok)
    {
        std::vector<ob::State*> live;
        for (int k = 0; k < 20000; ++k)
        {
            live.push_back(space->allocState());
            stamp(*space, live.back(), thread * 100000 + k);
            if (k % 3 == 2)  // free one of the older ones now and then
            {
                const std::size_t at = static_cast<std::size_t>(k) / 2;
                ok = ok && stamped(*space, live[at], thread * 100000 + static_cast<int>(at));
                space->freeState(live[at]);
                live[at] = space->allocState();
                stamp(*space, live[at], thread * 100000 + static_cast<int>(at));
            }
        }
        for (std::size_t at = 0; at < live.size(); ++at)
        {
            ok = ok && stamped(*space, live[at], thread * 100000 + static_cast<int>(at));
            space->freeState(live[at]);
        }
    };
    bool ok0 = true, ok1 = true;
    std::thread t0(work, 0, std::ref(ok0));
    std::thread t1(work, 1, std::ref(ok1));
    t0.join();
    t1.join();
    EXPECT_TRUE(ok0);
    EXPECT_TRUE(ok1);
}
