#pragma once

#include <map>
#include <string>
#include <vector>

#include "ompl_cdr/Scenario.h"

namespace ompl_cdr
{
/// \brief The team sizes a scenario offers: min, min + step, ..., up to max.
struct TeamSizeRange
{
    int min{1};
    int max{1};
    int step{1};
    int defaultSize{1};

    /// \brief True if \a n is one of the offered sizes.
    bool contains(int n) const { return n >= min && n <= max && (n - min) % step == 0; }
};

/// \brief The robot every member of a generated team copies.
struct RobotTemplate
{
    RobotGeometry geometry;
    double maxSpeed{1.0};
};

/// \brief A numeric parameter of a family type, with its documented default.
struct FamilyParameter
{
    std::string name;
    double defaultValue{0.0};
    bool integer{false};  ///< must be a whole number
    std::string description;
};

/// \brief A kind of parametric scenario: what it is called, its dimension, its parameters and limits.
struct FamilyType
{
    std::string name;
    int dimension{2};
    bool pairs{false};  ///< team sizes must be even (two groups of N/2 that swap)
    int minRobots{1};
    int maxRobots{1};
    std::vector<FamilyParameter> parameters;
};

/// \brief A family as read from a scenario file.
struct FamilySpec
{
    std::string type;
    TeamSizeRange robots;
    RobotTemplate robot;
    std::map<std::string, double> parameters;  ///< given values; missing ones take the type's defaults
};

/// \brief A bad family parameter (or combination); \a parameter is its name, empty if it concerns the team.
class FamilyError : public ScenarioError
{
public:
    FamilyError(std::string parameter, const std::string& message)
        : ScenarioError(message), parameter_(std::move(parameter))
    {
    }
    const std::string& parameter() const { return parameter_; }

private:
    std::string parameter_;
};

/// \brief Every known family type: hallway_cross, hallway_flow, track, warehouse, open_cross, maze_cross_3d.
const std::vector<FamilyType>& familyTypes();

/// \brief The family type called \a name, or nullptr.
const FamilyType* findFamilyType(const std::string& name);

/// \brief Generates the workspace and the team of \a n robots of \a spec (docs/scenarios.md gives the
/// geometry as a function of n). Fills dimension, workspace, robots and family; the caller sets name,
/// file and tolerances. Throws FamilyError for unknown parameters, bad values or an unsupported n.
Scenario generateFamily(const FamilySpec& spec, int n);
}  // namespace ompl_cdr
