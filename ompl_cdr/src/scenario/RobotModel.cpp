#include "ompl_cdr/RobotModel.h"

#include "ompl_cdr/ScenarioLimits.h"

#include <console_bridge/console.h>
#include <urdf_model/link.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace ompl_cdr
{
namespace
{
[[noreturn]] void fail(const std::string& path, const std::string& message)
{
    throw ScenarioError(path + ": " + message);
}

/// While alive, collects urdfdom's console_bridge messages instead of letting them go to stderr, so that
/// a bad URDF produces one message in the project's style (which quotes them).
class UrdfMessages : public console_bridge::OutputHandler
{
public:
    UrdfMessages() { console_bridge::useOutputHandler(this); }
    ~UrdfMessages() override { console_bridge::restorePreviousOutputHandler(); }
    UrdfMessages(const UrdfMessages&) = delete;
    UrdfMessages& operator=(const UrdfMessages&) = delete;

    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override
    {
        if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN)
            text_ += (text_.empty() ? "" : "; ") + text;
    }
    const std::string& text() const { return text_; }

private:
    std::string text_;
};

bool positiveFinite(double v)
{
    return std::isfinite(v) && v > 0.0;
}
}  // namespace

RobotGeometry loadUrdfGeometry(const std::string& path, int dimension)
{
    if (!std::filesystem::is_regular_file(path))
        fail(path, "URDF file not found (or not a regular file)");
    std::ifstream in(path);
    if (!in)
        fail(path, "URDF file not readable");
    std::error_code sizeError;
    const std::uintmax_t bytes = std::filesystem::file_size(path, sizeError);
    if (!sizeError && bytes > limits::maxFileBytes)
        fail(path, "the URDF file has " + std::to_string(bytes) + " bytes; the limit is " +
                       std::to_string(limits::maxFileBytes >> 20) + " MiB");
    std::stringstream xml;
    xml << in.rdbuf();

    urdf::ModelInterfaceSharedPtr model;
    std::string messages;
    {
        const UrdfMessages captured;
        model = urdf::parseURDF(xml.str());
        messages = captured.text();
    }
    if (!model)
        fail(path, "not a valid URDF robot description (urdfdom: " +
                       (messages.empty() ? std::string("could not parse it") : messages) + ")");
    const urdf::LinkConstSharedPtr root = model->getRoot();
    if (!root)
        fail(path, "URDF has no root link");
    if (!root->collision)
        fail(path, "root link '" + root->name + "' has no <collision> element");
    if (root->collision_array.size() > 1)
        fail(path, "root link '" + root->name + "' has " + std::to_string(root->collision_array.size()) +
                       " <collision> elements; exactly one is supported");

    const urdf::Pose& origin = root->collision->origin;
    double qx, qy, qz, qw;
    origin.rotation.getQuaternion(qx, qy, qz, qw);
    const double rotationError = std::hypot(qx, qy, qz);
    const double planarOffset = std::hypot(origin.position.x, origin.position.y);
    const double offset = dimension == 2 ? planarOffset : std::hypot(planarOffset, origin.position.z);
    if (rotationError > 1e-9 || offset > 1e-9)
        fail(path, "the collision origin of root link '" + root->name + "' must have no rotation" +
                       (dimension == 2 ? " and no x/y offset" : " and no offset"));

    const urdf::GeometrySharedPtr geometry = root->collision->geometry;
    if (!geometry)
        fail(path, "root link '" + root->name + "' collision has no <geometry>");

    RobotGeometry result;
    result.urdf = path;
    switch (geometry->type)
    {
        case urdf::Geometry::SPHERE:
        {
            const auto& sphere = static_cast<const urdf::Sphere&>(*geometry);
            if (!positiveFinite(sphere.radius))
                fail(path, "sphere radius must be positive and finite");
            result.shape = dimension == 2 ? RobotGeometry::Shape::Disc : RobotGeometry::Shape::Sphere;
            result.radius = sphere.radius;
            break;
        }
        case urdf::Geometry::CYLINDER:
        {
            const auto& cylinder = static_cast<const urdf::Cylinder&>(*geometry);
            if (!positiveFinite(cylinder.radius) || !positiveFinite(cylinder.length))
                fail(path, "cylinder radius and length must be positive and finite");
            result.shape = RobotGeometry::Shape::Cylinder;
            result.radius = cylinder.radius;
            result.length = cylinder.length;
            break;
        }
        case urdf::Geometry::BOX:
        {
            const auto& box = static_cast<const urdf::Box&>(*geometry);
            if (!positiveFinite(box.dim.x) || !positiveFinite(box.dim.y) || !positiveFinite(box.dim.z))
                fail(path, "box size must be positive and finite");
            result.shape = RobotGeometry::Shape::Box;
            result.halfExtents = 0.5 * Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
            break;
        }
        default:
            fail(path,
                 "root link '" + root->name +
                     "' collision geometry must be a cylinder, box or sphere (meshes are not supported)");
    }
    return result;
}
}  // namespace ompl_cdr
