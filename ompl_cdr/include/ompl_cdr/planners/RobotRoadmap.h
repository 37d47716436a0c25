#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>

namespace ompl_cdr
{
class MultiRobotProblem;
class RobotPRM;

/// \brief Biases where a RobotRoadmap samples (e.g. DR-PRM's regions): it proposes samples and hears what
/// became of them.
class RoadmapGuide
{
public:
    virtual ~RoadmapGuide() = default;
    /// \brief Writes a sample of the robot's subspace into \a state; false if it found no valid one.
    virtual bool sample(ompl::base::State* state) = 0;
    /// \brief \a state was added to the roadmap; \a joined tells whether it got an edge to an earlier vertex,
    /// \a connected whether it is in the start's component.
    virtual void added(const ompl::base::State* state, bool joined, bool connected) = 0;
};

/// \brief One robot's roadmap for the decoupled baselines (DecoupledPRM, MRdRRT): a graph on the robot's
/// own SE2/SE3 subspace of the problem's MultiRobotSpace whose vertices and edges are valid for that robot
/// alone against the workspace (bounds and obstacles; other robots are ignored).
///
/// build() grows it with OMPL's PRM on a SpaceInformation of the robot's subspace, whose validity checker
/// and motion validator check this robot alone with the problem's CollisionChecker (exact swept checks for
/// round robots, the composite motion validator's inflated discrete checks otherwise), so every roadmap
/// edge passes the composite motion validator when the other robots are far away. Vertices and edges can
/// also be added by hand (tests). Edge weights are traversal times at the robot's top speed.
class RobotRoadmap
{
public:
    /// \brief A neighbour of a vertex and the time to reach it.
    struct Edge
    {
        std::size_t to;
        double duration;
    };

    /// \brief An empty roadmap for robot \a robot of \a problem (which must outlive it).
    RobotRoadmap(const MultiRobotProblem& problem, unsigned int robot);
    ~RobotRoadmap();
    RobotRoadmap(const RobotRoadmap&) = delete;
    RobotRoadmap& operator=(const RobotRoadmap&) = delete;

    /// \brief Adds \a start and \a goal (robot substates) as vertices and grows a PRM until they are
    /// connected and the roadmap has at least \a minVertices vertices, or \a ptc. Deterministic for a given
    /// OMPL seed (no time-sliced roadmap construction). Returns true if start and goal are connected;
    /// stopped by \a ptc before that, it returns false without copying the PRM's vertices into this
    /// roadmap (size() does not grow; a later grow() copies them).
    bool build(const ompl::base::State* start, const ompl::base::State* goal, unsigned int minVertices,
               const ompl::base::PlannerTerminationCondition& ptc);
    /// \brief As build(), but every sample comes from \a guide (which must outlive the roadmap's growth).
    bool build(const ompl::base::State* start, const ompl::base::State* goal, unsigned int minVertices,
               const ompl::base::PlannerTerminationCondition& ptc, RoadmapGuide& guide);
    /// \brief Adds \a vertices more samples to a built roadmap (from \a guide if given) and updates the
    /// vertices, edges and times to goal; existing vertex indices stay valid. Returns true if start and goal
    /// are connected.
    bool grow(unsigned int vertices, const ompl::base::PlannerTerminationCondition& ptc,
              RoadmapGuide* guide = nullptr);

    /// \brief Longest edge (distance between the positions, metres) build() and grow() add; 0: no limit
    /// (PRM's k nearest neighbours). Short edges keep CBS-MP's constraints local.
    void setMaxEdgeLength(double metres) { maxEdgeLength_ = metres; }

    /// \brief Adds a copy of the robot substate \a state; returns its index.
    std::size_t addVertex(const ompl::base::State* state);
    /// \brief Adds the undirected edge u-v (not checked: build() adds only checked edges).
    void addEdge(std::size_t u, std::size_t v);
    /// \brief Marks the start and goal vertices and computes every vertex's time to the goal.
    void setQuery(std::size_t start, std::size_t goal);

    unsigned int robot() const { return robot_; }
    std::size_t size() const { return states_.size(); }
    std::size_t edgeCount() const;
    std::size_t start() const { return start_; }
    std::size_t goal() const { return goal_; }
    const ompl::base::State* state(std::size_t v) const { return states_[v]; }
    const Eigen::Vector3d& position(std::size_t v) const { return positions_[v]; }
    const std::vector<Edge>& edges(std::size_t v) const { return edges_[v]; }
    /// \brief Shortest time from \a v to the goal along the roadmap (+inf if not connected).
    double timeToGoal(std::size_t v) const { return timeToGoal_[v]; }
    /// \brief The next vertex on a shortest roadmap path from \a v to the goal (v itself at the goal or
    /// when \a v is not connected to it).
    std::size_t nextTowardsGoal(std::size_t v) const { return nextTowardsGoal_[v]; }

    /// \brief The robot's (own) space information.
    const ompl::base::SpaceInformationPtr& spaceInformation() const { return si_; }
    /// \brief True if the robot is round (rotation does not change what it occupies).
    bool round() const { return round_; }
    /// \brief Time to move from \a a to \a b: translation / top speed, and rotation / angular speed for
    /// robots that are not round.
    double duration(const ompl::base::State* a, const ompl::base::State* b) const;
    /// \brief Body -> world transform of a robot substate.
    Eigen::Isometry3d transform(const ompl::base::State* state) const;
    /// \brief The transform at \a fraction of the way along OMPL's interpolation from vertex \a u to \a v.
    Eigen::Isometry3d transformBetween(std::size_t u, std::size_t v, double fraction) const;

private:
    /// Starts the PRM with \a start and \a goal as its first milestones.
    void begin(const ompl::base::State* start, const ompl::base::State* goal);
    /// Samples until \a done or \a ptc; from \a guide when given, otherwise PRM's own sampler.
    void growUntil(const std::function<bool()>& done, const ompl::base::PlannerTerminationCondition& ptc,
                   RoadmapGuide* guide);
    /// Copies the PRM's new vertices and edges and recomputes the times to goal; true if start and goal
    /// are connected.
    bool sync();
    /// build()'s end: sync() if start and goal are connected, otherwise false at once.
    bool finishBuild();
    void computeTimesToGoal();

    const MultiRobotProblem& problem_;
    unsigned int robot_;
    int dimension_;
    bool round_;
    double speed_;
    double angularSpeed_;
    ompl::base::SpaceInformationPtr si_;
    ompl::base::State* scratch_;
    std::vector<ompl::base::State*> states_;
    std::vector<Eigen::Vector3d> positions_;
    std::vector<std::vector<Edge>> edges_;
    std::vector<double> timeToGoal_;
    std::vector<std::size_t> nextTowardsGoal_;
    std::size_t start_{0};
    std::size_t goal_{0};
    /// The PRM that build() grew (kept for grow()), its milestone count already copied, the index of its
    /// first milestone here, and its start and goal milestones.
    std::shared_ptr<RobotPRM> prm_;
    double maxEdgeLength_{0.0};
    std::size_t synced_{0};
    std::size_t offset_{0};
    std::size_t prmStart_{0};
    std::size_t prmGoal_{0};
};
}  // namespace ompl_cdr
