#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <vector>

#include "ompl_cdr/RobotGeometry.h"
#include "ompl_cdr/skeleton/Workspace.h"

namespace fcl
{
template <typename S>
class CollisionGeometry;
template <typename S>
class CollisionObject;
}  // namespace fcl

namespace ompl_cdr
{
struct Scenario;

/// \brief FCL collision checking for a team of robots in a scenario's workspace: robot vs workspace
/// bounds, robot vs obstacles (FCL broadphase over the static obstacles) and robot vs robot (a spatial
/// hash on the robot centres, so one composite check costs about O(N) rather than O(N^2)).
///
/// 2D obstacles are extruded into prisms (polygons are triangulated into convex prisms) and 2D robots sit
/// at z = 0; since the prisms do not vary along z, a disc robot is checked as a sphere of the same radius
/// with the exact same result. Every robot is grown by a safety margin (default 10 um) so that FCL's
/// iterative narrowphase tolerance cannot accept a touching configuration.
///
/// All queries are const and thread safe (PRM checks from two threads).
class CollisionChecker
{
public:
    /// \brief Builds the obstacle broadphase and the robot shapes of \a scenario.
    explicit CollisionChecker(const Scenario& scenario, double safetyMargin = 1e-5);
    /// \brief The checker for robots of shapes \a robots (robot i = robots[i]) in \a workspace (its
    /// dimension is the robots'). Throws std::invalid_argument for a dimension other than 2 or 3.
    CollisionChecker(const skeleton::Workspace& workspace, std::vector<RobotGeometry> robots,
                     double safetyMargin = 1e-5);
    /// \brief The checker for a team of discs (2D) or spheres (3D) of radii \a radii in \a workspace:
    /// what a planner knows from an OMPL user's bounding radii.
    static std::shared_ptr<CollisionChecker> forDiscs(const skeleton::Workspace& workspace,
                                                      const std::vector<double>& radii,
                                                      double safetyMargin = 1e-5);
    ~CollisionChecker();

    /// \brief A checker on the same (shared) obstacles whose robot i is grown by \a extra[i] metres more.
    /// Used to check discrete motions conservatively.
    std::shared_ptr<CollisionChecker> inflated(const std::vector<double>& extra) const;

    /// \brief Number of robots.
    std::size_t robotCount() const { return robots_.size(); }
    /// \brief 2 or 3.
    int dimension() const { return dimension_; }
    /// \brief How much robot \a robot is grown beyond its true shape (safety margin + inflation), metres.
    double growth(std::size_t robot) const { return robots_[robot].growth; }
    /// \brief Radius of the ball around the robot's position containing its grown shape.
    double boundingRadius(std::size_t robot) const { return robots_[robot].boundingRadius; }
    /// \brief True if the robot is checked as a sphere (disc, sphere, 2D cylinder): rotation is irrelevant
    /// and exact continuous checks of translations are available.
    bool isSphere(std::size_t robot) const { return robots_[robot].sphere; }
    /// \brief True if every robot is checked as a sphere.
    bool allSpheres() const { return allSpheres_; }
    /// \brief Number of FCL obstacle objects (boxes and convex polygon pieces).
    std::size_t obstacleObjectCount() const;

    /// \brief Robot \a robot's (grown) shape at \a pose lies inside the workspace bounds.
    bool inBounds(std::size_t robot, const Eigen::Isometry3d& pose) const;
    /// \brief Robot \a robot's (grown) shape at \a pose touches no obstacle.
    bool obstacleFree(std::size_t robot, const Eigen::Isometry3d& pose) const;
    /// \brief inBounds and obstacleFree.
    bool robotValid(std::size_t robot, const Eigen::Isometry3d& pose) const;
    /// \brief Robots \a a and \a b at the given poses do not touch.
    bool pairFree(std::size_t a, const Eigen::Isometry3d& poseA, std::size_t b,
                  const Eigen::Isometry3d& poseB) const;

    /// \brief The full composite check: every robot in bounds, off the obstacles and off every other robot.
    /// \a poses holds one pose per robot. Robot pairs come from a spatial hash over the robot centres.
    bool isValid(const std::vector<Eigen::Isometry3d>& poses) const;

    /// \brief Exact continuous check of one sphere-like robot translating from \a from to \a to: its
    /// swept capsule is checked against the bounds and the obstacles.
    bool sweptFree(std::size_t robot, const Eigen::Vector3d& from, const Eigen::Vector3d& to) const;

    /// \brief Exact continuous check of two sphere-like robots translating simultaneously and linearly
    /// (a from \a a0 to \a a1, b from \a b0 to \a b1): their closest approach.
    bool sweptPairFree(std::size_t a, const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, std::size_t b,
                       const Eigen::Vector3d& b0, const Eigen::Vector3d& b1) const;

    /// \brief Exact continuous check of a composite motion of sphere-like robots (requires allSpheres()):
    /// all robots translate simultaneously and linearly from \a from to \a to. Pairs come from a
    /// sweep-and-prune over the robots' swept boxes.
    bool isMotionValid(const std::vector<Eigen::Vector3d>& from,
                       const std::vector<Eigen::Vector3d>& to) const;

    /// \brief A robot's grown collision shape.
    struct RobotShape
    {
        std::shared_ptr<fcl::CollisionGeometry<double>> geometry;
        RobotGeometry::Shape shape{RobotGeometry::Shape::Disc};
        bool sphere{true};            ///< checked as a sphere of \a radius
        double radius{0.0};           ///< grown radius (sphere, cylinder)
        double halfLength{0.0};       ///< grown half length (3D cylinder)
        Eigen::Vector3d halfExtents;  ///< grown half extents (box; 2D: z is the slab thickness)
        double growth{0.0};
        double boundingRadius{0.0};
    };
    struct Obstacles;

private:
    using ObjectList = std::vector<std::unique_ptr<fcl::CollisionObject<double>>>;

    CollisionChecker() = default;
    void buildRobots(const std::vector<double>& growth);
    /// This thread's FCL objects for this checker's robots.
    ObjectList& threadObjects() const;
    bool collidesWithObstacles(fcl::CollisionObject<double>& object, std::size_t robot,
                               const Eigen::Isometry3d& pose) const;
    bool pairFreeWith(ObjectList& objects, std::size_t a, const Eigen::Isometry3d& poseA, std::size_t b,
                      const Eigen::Isometry3d& poseB) const;
    bool robotPairsFree(const std::vector<Eigen::Isometry3d>& poses, ObjectList& objects) const;
    bool sphereInBounds(std::size_t robot, const Eigen::Vector3d& position) const;

    std::uint64_t id_{0};  ///< unique per instance: keys the per-thread FCL objects

    int dimension_{2};
    Eigen::Vector3d boundsMin_;
    Eigen::Vector3d boundsMax_;
    std::shared_ptr<const Obstacles> obstacles_;
    std::vector<RobotShape> robots_;
    std::vector<RobotGeometry> geometries_;
    double cellSize_{1.0};
    bool allSpheres_{true};
};

using CollisionCheckerPtr = std::shared_ptr<CollisionChecker>;
}  // namespace ompl_cdr
