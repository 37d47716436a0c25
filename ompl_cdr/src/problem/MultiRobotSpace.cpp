#include "ompl_cdr/MultiRobotSpace.h"

#include <ompl/base/spaces/RealVectorBounds.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/base/spaces/SO3StateSpace.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <new>
#include <stdexcept>
#include <vector>
#ifdef __linux__
#include <sys/mman.h>
#endif

#include "detail/AddressSanitizer.h"
#include "ompl_cdr/Angles.h"

namespace ob = ompl::base;

namespace ompl_cdr
{
namespace
{
using PositionState = ob::RealVectorStateSpace::StateType;

// One robot's piece of an allocState() block, in this order (offsets from the piece's start): its SE2/SE3
// state (a compound state), that state's two component pointers, the position (RealVector) state, its values
// array and the SO2/SO3 state. Every piece has the same size, a multiple of the block's alignment.
struct RobotPiece
{
    std::size_t parts, position, values, rotation, stride;
};

std::size_t alignUp(std::size_t at, std::size_t alignment)
{
    return (at + alignment - 1) / alignment * alignment;
}

RobotPiece robotPiece(int dimension)
{
    static_assert(sizeof(ob::SE2StateSpace::StateType) == sizeof(ob::SE3StateSpace::StateType) &&
                      alignof(ob::SE2StateSpace::StateType) == alignof(ob::SE3StateSpace::StateType),
                  "SE2 and SE3 states are both plain compound states");
    static_assert(alignof(ob::SE3StateSpace::StateType) <= alignof(std::max_align_t) &&
                      alignof(PositionState) <= alignof(std::max_align_t) &&
                      alignof(ob::SO2StateSpace::StateType) <= alignof(std::max_align_t) &&
                      alignof(ob::SO3StateSpace::StateType) <= alignof(std::max_align_t),
                  "operator new's alignment suffices for every state type");
    const std::size_t rotationSize =
        dimension == 2 ? sizeof(ob::SO2StateSpace::StateType) : sizeof(ob::SO3StateSpace::StateType);
    const std::size_t rotationAlign =
        dimension == 2 ? alignof(ob::SO2StateSpace::StateType) : alignof(ob::SO3StateSpace::StateType);
    RobotPiece piece{};
    std::size_t at = sizeof(ob::SE2StateSpace::StateType);
    piece.parts = at = alignUp(at, alignof(ob::State*));
    at += 2 * sizeof(ob::State*);
    piece.position = at = alignUp(at, alignof(PositionState));
    at += sizeof(PositionState);
    piece.values = at = alignUp(at, alignof(double));
    at += static_cast<std::size_t>(dimension) * sizeof(double);
    piece.rotation = at = alignUp(at, rotationAlign);
    at += rotationSize;
    piece.stride = alignUp(at, alignof(std::max_align_t));
    return piece;
}

// Offset of the composite state's component pointers (the state itself is at the block's start).
std::size_t componentArray()
{
    return alignUp(sizeof(ob::CompoundState), alignof(ob::State*));
}

// Offset of the first robot's piece: after the composite state and its robotCount component pointers.
std::size_t firstPiece(unsigned int robotCount)
{
    return alignUp(componentArray() + robotCount * sizeof(ob::State*), alignof(std::max_align_t));
}
constexpr bool kPooled = !OMPL_CDR_ADDRESS_SANITIZER;
}  // namespace

// Blocks of one size carved from chunks (2 MB, doubling up to 64 MB) that are asked to be transparent huge
// pages: first touching a chunk then faults once per 2 MB instead of once per 4 kB page (~20x less time
// for 115 MB of states on this machine, measured with a stand-alone loop); freed blocks are kept on a stack
// and handed out first. The stack is threaded through the freed blocks themselves (each holds the next
// one's address), so releasing a block allocates nothing and cannot throw: OMPL frees states in
// destructors.
class MultiRobotSpace::StatePool
{
public:
    /// Blocks of \a robotCount robots' pieces \a piece after the composite state.
    StatePool(unsigned int robotCount, const RobotPiece& piece)
        : piece_(piece), blockSize_(firstPiece(robotCount) + robotCount * piece.stride)
    {
    }
    StatePool(const StatePool&) = delete;
    StatePool& operator=(const StatePool&) = delete;
    ~StatePool()
    {
        for (void* chunk : chunks_)
            std::free(chunk);
    }

    /// The layout of one robot's piece of a block.
    const RobotPiece& piece() const { return piece_; }

    void* allocate()
    {
        if constexpr (!kPooled)
            return ::operator new(blockSize_);
        std::lock_guard<std::mutex> lock(mutex_);
        if (freed_)
        {
            void* block = freed_;
            std::memcpy(&freed_, block, sizeof freed_);
            return block;
        }
        if (next_ + blockSize_ > end_)
            addChunk();
        void* block = next_;
        next_ += blockSize_;
        return block;
    }

    void release(void* block) noexcept
    {
        if constexpr (!kPooled)
        {
            ::operator delete(block);
            return;
        }
        std::lock_guard<std::mutex> lock(mutex_);
        std::memcpy(block, &freed_, sizeof freed_);
        freed_ = block;
    }

private:
    static constexpr std::size_t kHugePage = std::size_t{2} << 20;
    static constexpr std::size_t kMaxChunk = std::size_t{64} << 20;

    void addChunk()
    {
        const std::size_t bytes = std::max(chunkBytes_, (blockSize_ + kHugePage - 1) / kHugePage * kHugePage);
        // Reserved before the chunk exists, so a failure leaks nothing.
        chunks_.reserve(chunks_.size() + 1);
        char* chunk = static_cast<char*>(std::aligned_alloc(kHugePage, bytes));
        if (!chunk)
            throw std::bad_alloc();
#ifdef __linux__
        madvise(chunk, bytes, MADV_HUGEPAGE);  // a hint: without huge pages the chunk works as well
#endif
        chunks_.push_back(chunk);
        next_ = chunk;
        end_ = chunk + bytes;
        chunkBytes_ = std::min(2 * chunkBytes_, kMaxChunk);
    }

    const RobotPiece piece_;
    const std::size_t blockSize_;  // a multiple of alignof(std::max_align_t), at least a pointer
    std::mutex mutex_;
    /// The last block released (its first bytes: the one released before it), or null.
    void* freed_{nullptr};
    std::vector<void*> chunks_;
    char* next_{nullptr};
    char* end_{nullptr};
    std::size_t chunkBytes_{kHugePage};
};

double robotInscribedRadius(const RobotGeometry& geometry, int dimension)
{
    switch (geometry.shape)
    {
        case RobotGeometry::Shape::Disc:
        case RobotGeometry::Shape::Sphere:
            return geometry.radius;
        case RobotGeometry::Shape::Cylinder:
            return dimension == 2 ? geometry.radius : std::min(geometry.radius, 0.5 * geometry.length);
        case RobotGeometry::Shape::Box:
            return dimension == 2 ? geometry.halfExtents.head<2>().minCoeff()
                                  : geometry.halfExtents.minCoeff();
    }
    return 0.0;
}

double rotationAngle(const Pose& a, const Pose& b, int dimension)
{
    if (dimension == 2)
    {
        const double d = wrapToPi(b.yaw - a.yaw);
        return std::abs(d);
    }
    const double dot = std::abs(a.orientation.normalized().dot(b.orientation.normalized()));
    return 2.0 * std::acos(std::min(1.0, dot));
}

MultiRobotSpace::MultiRobotSpace(const Scenario& scenario)
    : robotCount_(static_cast<unsigned int>(scenario.robots.size())), dimension_(scenario.dimension)
{
    if (dimension_ != 2 && dimension_ != 3)
        throw std::invalid_argument("MultiRobotSpace: dimension must be 2 or 3");
    if (robotCount_ == 0)
        throw std::invalid_argument("MultiRobotSpace: the scenario has no robots");
    setName("MultiRobot" + std::to_string(dimension_) + "D");
    const skeleton::Box& ws = scenario.workspace.bounds;
    for (const Robot& robot : scenario.robots)
    {
        const double shrink = robotInscribedRadius(robot.geometry, dimension_);
        ob::RealVectorBounds bounds(dimension_);
        for (int k = 0; k < dimension_; ++k)
        {
            double lo = ws.min[k] + shrink;
            double hi = ws.max[k] - shrink;
            if (lo >= hi)  // a robot as wide as the workspace: keep a degenerate but usable interval
                lo = hi = 0.5 * (ws.min[k] + ws.max[k]);
            bounds.setLow(k, lo);
            bounds.setHigh(k, hi);
        }
        ob::StateSpacePtr sub;
        if (dimension_ == 2)
        {
            auto se2 = std::make_shared<ob::SE2StateSpace>();
            se2->setBounds(bounds);
            sub = se2;
        }
        else
        {
            auto se3 = std::make_shared<ob::SE3StateSpace>();
            se3->setBounds(bounds);
            sub = se3;
        }
        sub->setName(robot.name);
        addSubspace(sub, 1.0);
    }
    lock();
    pool_ = std::make_unique<StatePool>(robotCount_, robotPiece(dimension_));
}

MultiRobotSpace::~MultiRobotSpace() = default;

// OMPL allocates a composite state as 2 + 5 * robotCount blocks (compound state, its component array; per
// robot the SE2/SE3 state, its component array, the RealVector state, its values and the SO2/SO3 state); at
// N = 100 that allocation was nearly all of Retimer::toPath's cost. Here the same objects, constructed the
// same way (value-initialised, values left uninitialised as OMPL's new double[n]), share one block, so every
// CompoundStateSpace / SE2 / SE3 / RealVector / SO2 / SO3 operation sees the layout it expects.
ob::State* MultiRobotSpace::allocState() const
{
    const RobotPiece& piece = pool_->piece();
    char* block = static_cast<char*>(pool_->allocate());
    auto* state = new (block) StateType();
    auto** robots = reinterpret_cast<ob::State**>(block + componentArray());
    state->components = robots;
    char* at = block + firstPiece(robotCount_);
    for (unsigned int r = 0; r < robotCount_; ++r, at += piece.stride)
    {
        ob::CompoundState* robot;
        if (dimension_ == 2)
            robot = new (at) ob::SE2StateSpace::StateType();
        else
            robot = new (at) ob::SE3StateSpace::StateType();
        auto** parts = reinterpret_cast<ob::State**>(at + piece.parts);
        robot->components = parts;
        auto* position = new (at + piece.position) PositionState();
        position->values = reinterpret_cast<double*>(at + piece.values);
        parts[0] = position;
        if (dimension_ == 2)
            parts[1] = new (at + piece.rotation) ob::SO2StateSpace::StateType();
        else
            parts[1] = new (at + piece.rotation) ob::SO3StateSpace::StateType();
        robots[r] = robot;
    }
    return state;
}

void MultiRobotSpace::freeState(ob::State* state) const
{
    // The state objects' destructors do nothing (OMPL's are defaulted, the members are pointers and doubles),
    // so releasing the block ends their lifetimes; the composite state sits at the block's start. A null
    // state (a path whose state allocation threw part way) must not enter the free list.
    if (!state)
        return;
    pool_->release(static_cast<void*>(state->as<StateType>()));
}

Eigen::Vector3d MultiRobotSpace::position(const ob::State* state, unsigned int robot) const
{
    if (dimension_ == 2)
    {
        const auto* s = se2(state, robot);
        return {s->getX(), s->getY(), 0.0};
    }
    const auto* s = se3(state, robot);
    return {s->getX(), s->getY(), s->getZ()};
}

double MultiRobotSpace::yaw(const ob::State* state, unsigned int robot) const
{
    return se2(state, robot)->getYaw();
}

Eigen::Quaterniond MultiRobotSpace::orientation(const ob::State* state, unsigned int robot) const
{
    if (dimension_ == 2)
        return Eigen::Quaterniond(Eigen::AngleAxisd(se2(state, robot)->getYaw(), Eigen::Vector3d::UnitZ()));
    const auto& r = se3(state, robot)->rotation();
    return Eigen::Quaterniond(r.w, r.x, r.y, r.z);
}

Eigen::AlignedBox3d MultiRobotSpace::positionBounds(unsigned int robot) const
{
    const ob::RealVectorBounds bounds = dimension_ == 2
                                            ? robotSpace(robot)->as<ob::SE2StateSpace>()->getBounds()
                                            : robotSpace(robot)->as<ob::SE3StateSpace>()->getBounds();
    Eigen::AlignedBox3d box(Eigen::Vector3d::Zero());
    for (std::size_t a = 0; a < bounds.low.size(); ++a)
    {
        box.min()[static_cast<Eigen::Index>(a)] = bounds.low[a];
        box.max()[static_cast<Eigen::Index>(a)] = bounds.high[a];
    }
    return box;
}

Pose MultiRobotSpace::pose(const ob::State* state, unsigned int robot) const
{
    Pose p;
    p.position = position(state, robot);
    if (dimension_ == 2)
    {
        p.yaw = yaw(state, robot);
        p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()));
    }
    else
        p.orientation = orientation(state, robot);
    return p;
}

Eigen::Isometry3d MultiRobotSpace::transform(const ob::State* state, unsigned int robot) const
{
    Eigen::Isometry3d tf = Eigen::Isometry3d::Identity();
    tf.translation() = position(state, robot);
    tf.linear() = orientation(state, robot).toRotationMatrix();
    return tf;
}

double MultiRobotSpace::translation(const ob::State* a, const ob::State* b, unsigned int robot) const
{
    return (position(a, robot) - position(b, robot)).norm();
}

double MultiRobotSpace::rotation(const ob::State* a, const ob::State* b, unsigned int robot) const
{
    if (dimension_ == 2)
        return std::abs(wrapToPi(yaw(b, robot) - yaw(a, robot)));
    const double dot = std::abs(orientation(a, robot).dot(orientation(b, robot)));
    return 2.0 * std::acos(std::min(1.0, dot));
}

void MultiRobotSpace::setPose(ob::State* state, unsigned int robot, const Pose& pose) const
{
    auto* compound = state->as<StateType>();
    if (dimension_ == 2)
    {
        auto* s = compound->as<ob::SE2StateSpace::StateType>(robot);
        s->setXY(pose.position.x(), pose.position.y());
        s->setYaw(pose.yaw);
        return;
    }
    auto* s = compound->as<ob::SE3StateSpace::StateType>(robot);
    s->setXYZ(pose.position.x(), pose.position.y(), pose.position.z());
    const Eigen::Quaterniond q = pose.orientation.normalized();
    s->rotation().w = q.w();
    s->rotation().x = q.x();
    s->rotation().y = q.y();
    s->rotation().z = q.z();
}

void MultiRobotSpace::setStartState(ob::State* state, const Scenario& scenario) const
{
    for (unsigned int i = 0; i < robotCount_; ++i)
        setPose(state, i, scenario.robots[i].start);
}

void MultiRobotSpace::setGoalState(ob::State* state, const Scenario& scenario) const
{
    for (unsigned int i = 0; i < robotCount_; ++i)
        setPose(state, i, scenario.robots[i].goal);
}
}  // namespace ompl_cdr
