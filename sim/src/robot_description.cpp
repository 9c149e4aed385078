#include "stride/sim/robot_description.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <sstream>
#include "stride/model/urdf_pose.hpp"

namespace stride::sim {

namespace {

// Collects what urdfdom reports through console_bridge so that the exception carries the reason
// instead of it only going to stderr.
class CaptureHandler : public console_bridge::OutputHandler {
  public:
    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
        if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
            if (!text_.empty()) text_ += "; ";
            text_ += text;
        }
    }
    const std::string& text() const { return text_; }

  private:
    std::string text_;
};

struct Builder {
    const std::string& origin;
    RobotDescription& out;

    [[noreturn]] void fail(const std::string& what, const std::string& todo) const {
        throw SimError("sim: URDF '" + origin + "': " + what + "; " + todo);
    }

    // Adds link `link` (and, recursively, the links fixed to it) to body `b`; `body_to_link` is
    // the link frame in the body's URDF frame.
    void addLink(int b, const urdf::LinkConstSharedPtr& link,
                 const Eigen::Isometry3d& body_to_link) {
        out.frames[link->name] = Frame{b, body_to_link};
        Body& body = out.bodies[static_cast<std::size_t>(b)];
        if (link->inertial && link->inertial->mass != 0.0) {
            const urdf::Inertial& in = *link->inertial;
            if (!(in.mass > 0.0) || !std::isfinite(in.mass)) {
                fail("link '" + link->name + "' has mass " + std::to_string(in.mass),
                     "give every link a positive mass");
            }
            Eigen::Matrix3d i_link;
            i_link << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
            const Eigen::Isometry3d inertial_in_body =
                body_to_link * model::isometryFromUrdf(in.origin);
            const Eigen::Matrix3d r = inertial_in_body.linear();
            const Eigen::Matrix3d i_body = r * i_link * r.transpose();
            const Eigen::Vector3d c = inertial_in_body.translation();
            // Parallel-axis merge of two rigidly joined masses.
            const double m0 = body.mass_kg, m1 = in.mass, m = m0 + m1;
            const Eigen::Vector3d com = (m0 * body.com_m + m1 * c) / m;
            auto shift = [](double mass, const Eigen::Vector3d& d) {
                return mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
            };
            body.inertia_kg_m2 =
                body.inertia_kg_m2 + shift(m0, body.com_m - com) + i_body + shift(m1, c - com);
            body.mass_kg = m;
            body.com_m = com;
        }
        for (const auto& col : link->collision_array) {
            if (!col || !col->geometry) continue;
            CollisionShape s;
            s.pose = body_to_link * model::isometryFromUrdf(col->origin);
            s.link = link->name;
            switch (col->geometry->type) {
                case urdf::Geometry::BOX: {
                    const auto& d = static_cast<const urdf::Box&>(*col->geometry).dim;
                    s.type = CollisionShape::Type::Box;
                    s.size_m = Eigen::Vector3d(d.x, d.y, d.z);
                    break;
                }
                case urdf::Geometry::SPHERE:
                    s.type = CollisionShape::Type::Sphere;
                    s.size_m.x() = static_cast<const urdf::Sphere&>(*col->geometry).radius;
                    break;
                case urdf::Geometry::CYLINDER: {
                    const auto& cy = static_cast<const urdf::Cylinder&>(*col->geometry);
                    s.type = CollisionShape::Type::Cylinder;
                    s.size_m = Eigen::Vector3d(cy.radius, cy.length, 0.0);
                    break;
                }
                default:
                    fail("link '" + link->name + "' has a mesh collision shape",
                         "use box, sphere or cylinder collision geometry (meshes are not "
                         "supported)");
            }
            if (!(s.size_m.array() >= 0).all() || !s.size_m.allFinite() || s.size_m.x() <= 0) {
                fail("link '" + link->name + "' has a collision shape of non-positive size",
                     "fix its <geometry> dimensions");
            }
            body.collisions.push_back(s);
        }
        for (const auto& j : link->child_joints) {
            urdf::LinkConstSharedPtr child_link;
            for (const auto& cl : link->child_links) {
                if (cl->name == j->child_link_name) child_link = cl;
            }
            if (!child_link) fail("joint '" + j->name + "' has no child link", "fix the URDF");
            const Eigen::Isometry3d to_joint =
                body_to_link * model::isometryFromUrdf(j->parent_to_joint_origin_transform);
            switch (j->type) {
                case urdf::Joint::FIXED:
                    addLink(b, child_link, to_joint);
                    break;
                case urdf::Joint::REVOLUTE:
                case urdf::Joint::CONTINUOUS:
                    addBody(b, *j, child_link, to_joint);
                    break;
                default:
                    fail(
                        "joint '" + j->name + "' has an unsupported type",
                        "use revolute, continuous or fixed joints (the simulator has no prismatic, "
                        "planar or floating joints)");
            }
        }
    }

    void addBody(int parent, const urdf::Joint& j, const urdf::LinkConstSharedPtr& link,
                 const Eigen::Isometry3d& parent_to_joint) {
        Body body;
        body.link = link->name;
        body.parent = parent;
        body.joint = j.name;
        body.parent_to_joint = parent_to_joint;
        Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
        if (!(axis.norm() > 1e-9))
            fail("joint '" + j.name + "' has a zero axis", "give it an <axis>");
        body.axis = axis.normalized();
        if (j.limits) {
            body.effort_nm = j.limits->effort;
            body.velocity_rad_s = j.limits->velocity;
            if (j.type == urdf::Joint::REVOLUTE) {
                body.has_limits = true;
                body.lower_rad = j.limits->lower;
                body.upper_rad = j.limits->upper;
                if (!(body.lower_rad <= body.upper_rad)) {
                    fail("joint '" + j.name + "' has lower limit above upper limit",
                         "fix its <limit>");
                }
            }
        }
        body.limb = (parent == 0) ? static_cast<int>(out.bodies.size())
                                  : out.bodies[static_cast<std::size_t>(parent)].limb;
        out.bodies.push_back(body);
        const int b = static_cast<int>(out.bodies.size()) - 1;
        addLink(b, link, Eigen::Isometry3d::Identity());
        checkInertia(b, j.name);
    }

    void checkInertia(int b, const std::string& joint) {
        const Body& body = out.bodies[static_cast<std::size_t>(b)];
        if (!(body.mass_kg > 0.0)) {
            fail("link '" + body.link + "' (moved by '" + (joint.empty() ? "-" : joint) +
                     "') has no mass",
                 "give it an <inertial> with positive mass (Bullet cannot move massless links)");
        }
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(body.inertia_kg_m2);
        if (!(es.eigenvalues().minCoeff() > 0.0)) {
            fail("link '" + body.link + "' has an inertia tensor that is not positive definite",
                 "fix its <inertia> (all principal moments must be > 0)");
        }
    }
};

}  // namespace

double RobotDescription::totalMass() const {
    double m = 0.0;
    for (const auto& b : bodies) m += b.mass_kg;
    return m;
}

int RobotDescription::bodyOfJoint(const std::string& joint) const {
    for (std::size_t i = 1; i < bodies.size(); ++i) {
        if (bodies[i].joint == joint) return static_cast<int>(i);
    }
    return -1;
}

const Frame& RobotDescription::frame(const std::string& link) const {
    auto it = frames.find(link);
    if (it == frames.end()) {
        throw SimError("sim: URDF '" + source + "' has no link '" + link +
                       "'; use one of the URDF's link names");
    }
    return it->second;
}

RobotDescription parseRobotDescription(const std::string& urdf_xml, const std::string& origin) {
    // console_bridge's output handler is process-global: one parse at a time.
    static std::mutex parse_mutex;
    const std::lock_guard<std::mutex> lock(parse_mutex);
    CaptureHandler capture;
    console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
    console_bridge::useOutputHandler(&capture);
    urdf::ModelInterfaceSharedPtr model;
    try {
        model = urdf::parseURDF(urdf_xml);
    } catch (const std::exception& e) {
        console_bridge::useOutputHandler(previous);
        throw SimError("sim: URDF '" + origin + "' could not be parsed: " + e.what() +
                       "; fix the file (it must be a valid URDF <robot>)");
    }
    console_bridge::useOutputHandler(previous);
    if (!model) {
        throw SimError("sim: URDF '" + origin + "' could not be parsed" +
                       (capture.text().empty() ? std::string() : ": " + capture.text()) +
                       "; fix the file (it must be a valid URDF <robot>)");
    }
    if (!model->getRoot()) {
        throw SimError("sim: URDF '" + origin + "' has no root link; fix the file");
    }
    RobotDescription d;
    d.name = model->getName();
    d.source = origin;
    Body root;
    root.link = model->getRoot()->name;
    d.bodies.push_back(root);
    Builder builder{origin, d};
    builder.addLink(0, model->getRoot(), Eigen::Isometry3d::Identity());
    builder.checkInertia(0, "");
    return d;
}

RobotDescription loadRobotDescription(const std::string& urdf_path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::is_regular_file(urdf_path, ec)) {
        throw SimError("sim: URDF file '" + urdf_path +
                       "' not found; check the path (WorldParams::urdf_path, or 'robot.urdf' in "
                       "robot.yaml, relative to that file)");
    }
    std::ifstream in(urdf_path);
    std::stringstream ss;
    ss << in.rdbuf();
    if (!in) {
        throw SimError("sim: URDF file '" + urdf_path + "' could not be read; check permissions");
    }
    return parseRobotDescription(ss.str(), urdf_path);
}

}  // namespace stride::sim
