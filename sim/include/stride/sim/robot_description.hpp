#pragma once
// A URDF tree reduced to what the simulator builds: rigid bodies joined by revolute joints. Links
// attached by fixed joints (head, IMU board) are merged into their parent body: their mass and
// inertia are added, their collision shapes moved over, and their frames kept as named frames.

#include "stride/sim/types.hpp"

#include <Eigen/Geometry>

#include <map>
#include <string>
#include <vector>

namespace stride::sim {

struct CollisionShape {
    enum class Type { Box, Sphere, Cylinder };
    Type type = Type::Box;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // in the body's URDF frame
    Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  // box: edge lengths; sphere: (r, -, -);
                                                       // cylinder (axis z): (r, length, -)
    std::string link;                                  // URDF link it came from
};

struct Body {
    std::string link;  // URDF link whose frame is the body frame
    int parent = -1;   // parent body index; -1 for the root
    // Joint to the parent (empty for the root). The joint frame, at q = 0, sits at
    // parent_to_joint in the parent body's URDF frame; the body's URDF frame is the joint frame
    // rotated by q about `axis` (unit, joint frame).
    std::string joint;
    Eigen::Isometry3d parent_to_joint = Eigen::Isometry3d::Identity();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    bool has_limits = false;
    double lower_rad = 0.0, upper_rad = 0.0;
    double effort_nm = 0.0, velocity_rad_s = 0.0;  // URDF limits (0: not given)
    // Merged inertial data, in the body's URDF frame.
    double mass_kg = 0.0;
    Eigen::Vector3d com_m = Eigen::Vector3d::Zero();
    Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Zero();  // about the CoM
    std::vector<CollisionShape> collisions;
    int limb = 0;  // 0 for the root body; else the index (1..) of the root's child subtree
};

struct Frame {
    int body = 0;  // body it is rigidly attached to
    Eigen::Isometry3d body_to_frame = Eigen::Isometry3d::Identity();  // in the body's URDF frame
};

struct RobotDescription {
    std::string name;
    std::string source;                   // file name (or origin) it was read from, for messages
    std::vector<Body> bodies;             // [0] is the root; every parent comes before its children
    std::map<std::string, Frame> frames;  // every URDF link by name

    double totalMass() const;
    // Body index of a movable joint, or -1.
    int bodyOfJoint(const std::string& joint) const;
    // Throws SimError naming the link and the URDF when the link does not exist.
    const Frame& frame(const std::string& link) const;
};

// Reads a URDF file. Throws SimError for a missing/unreadable file, malformed XML or URDF
// (with the parser's reason), unsupported joint types (prismatic, planar, floating), moving links
// without mass, non-positive-definite inertia, and mesh collision geometry.
RobotDescription loadRobotDescription(const std::string& urdf_path);
// Same, from URDF text; `origin` names it in messages.
RobotDescription parseRobotDescription(const std::string& urdf_xml, const std::string& origin);

}  // namespace stride::sim
