#include "stride/model/robot_model.hpp"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include "stride/model/urdf_pose.hpp"

namespace stride::model {
namespace {

const char* jointTypeName(int type) {
    switch (type) {
        case urdf::Joint::REVOLUTE:
            return "revolute";
        case urdf::Joint::CONTINUOUS:
            return "continuous";
        case urdf::Joint::PRISMATIC:
            return "prismatic";
        case urdf::Joint::FLOATING:
            return "floating";
        case urdf::Joint::PLANAR:
            return "planar";
        case urdf::Joint::FIXED:
            return "fixed";
        default:
            return "unknown";
    }
}

// Rotation about a unit axis (Rodrigues).
Eigen::Matrix3d axisRotation(const Eigen::Vector3d& axis, double angle) {
    return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

}  // namespace

RobotModel RobotModel::fromUrdfFile(const std::string& path,
                                    const std::vector<std::string>& joint_order) {
    std::ifstream in(path);
    if (!in) {
        throw std::runtime_error("RobotModel: cannot open URDF file '" + path +
                                 "': check the path (relative paths are relative to the working "
                                 "directory)");
    }
    std::stringstream ss;
    ss << in.rdbuf();
    return fromUrdfString(ss.str(), joint_order, path);
}

RobotModel RobotModel::fromUrdfString(const std::string& xml,
                                      const std::vector<std::string>& joint_order,
                                      const std::string& source_name) {
    urdf::ModelInterfaceSharedPtr urdf_model;
    try {
        urdf_model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
        throw std::runtime_error("RobotModel: URDF '" + source_name +
                                 "' is malformed: " + e.what());
    }
    if (!urdf_model) {
        throw std::runtime_error("RobotModel: URDF '" + source_name +
                                 "' is malformed (urdfdom rejected it, see its message above; "
                                 "`check_urdf` on the file gives details)");
    }
    const urdf::LinkConstSharedPtr root = urdf_model->getRoot();
    if (!root) {
        throw std::runtime_error("RobotModel: URDF '" + source_name + "' has no root link");
    }

    RobotModel model;
    model.name_ = urdf_model->getName();
    model.source_ = source_name;

    // Links and joints in depth-first order from the root, children sorted by joint name, so that
    // indices do not depend on urdfdom's container order.
    std::function<void(const urdf::LinkConstSharedPtr&, int)> visit =
        [&](const urdf::LinkConstSharedPtr& ulink, int parent_joint) {
            const int link_index = static_cast<int>(model.links_.size());
            LinkInfo li;
            li.name = ulink->name;
            li.parent_joint = parent_joint;
            if (ulink->inertial) {
                const urdf::Inertial& in = *ulink->inertial;
                if (!(in.mass >= 0.0) || !std::isfinite(in.mass)) {
                    throw std::runtime_error("RobotModel: URDF '" + source_name + "': link '" +
                                             ulink->name + "' has invalid mass " +
                                             std::to_string(in.mass) + " (must be >= 0)");
                }
                const Eigen::Isometry3d frame = isometryFromUrdf(in.origin);
                Eigen::Matrix3d inertia;
                inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
                li.mass_kg = in.mass;
                li.com_m = frame.translation();
                li.inertia_com_kgm2 = frame.linear() * inertia * frame.linear().transpose();
            }
            model.links_.push_back(li);
            if (parent_joint >= 0)
                model.joints_[static_cast<size_t>(parent_joint)].child_link = link_index;

            std::vector<urdf::JointSharedPtr> children = ulink->child_joints;
            std::sort(children.begin(), children.end(),
                      [](const auto& a, const auto& b) { return a->name < b->name; });
            for (const auto& uj : children) {
                JointInfo ji;
                ji.name = uj->name;
                ji.parent_link = link_index;
                ji.origin = isometryFromUrdf(uj->parent_to_joint_origin_transform);
                switch (uj->type) {
                    case urdf::Joint::REVOLUTE:
                    case urdf::Joint::CONTINUOUS: {
                        ji.type = JointType::kRevolute;
                        Eigen::Vector3d axis(uj->axis.x, uj->axis.y, uj->axis.z);
                        if (!(axis.norm() > 1e-12)) {
                            throw std::runtime_error("RobotModel: URDF '" + source_name +
                                                     "': joint '" + uj->name +
                                                     "' has a zero-length axis");
                        }
                        ji.axis = axis.normalized();
                        if (uj->type == urdf::Joint::REVOLUTE && uj->limits) {
                            ji.lower_rad = uj->limits->lower;
                            ji.upper_rad = uj->limits->upper;
                        }
                        if (uj->limits) {
                            if (uj->limits->velocity > 0.0)
                                ji.velocity_limit_rad_s = uj->limits->velocity;
                            if (uj->limits->effort > 0.0) ji.effort_limit_nm = uj->limits->effort;
                        }
                        break;
                    }
                    case urdf::Joint::FIXED:
                        ji.type = JointType::kFixed;
                        break;
                    default:
                        throw std::runtime_error(
                            "RobotModel: URDF '" + source_name + "': joint '" + uj->name +
                            "' has type '" + jointTypeName(uj->type) +
                            "'; only revolute, continuous and fixed joints are supported");
                }
                if (uj->mimic) {
                    throw std::runtime_error("RobotModel: URDF '" + source_name + "': joint '" +
                                             uj->name + "' is a mimic joint (not supported)");
                }
                const int joint_index = static_cast<int>(model.joints_.size());
                model.joints_.push_back(ji);
                model.links_[static_cast<size_t>(link_index)].child_joints.push_back(joint_index);
                urdf::LinkConstSharedPtr child = urdf_model->getLink(uj->child_link_name);
                if (!child) {
                    throw std::runtime_error("RobotModel: URDF '" + source_name + "': joint '" +
                                             uj->name + "' has unknown child link '" +
                                             uj->child_link_name + "'");
                }
                visit(child, joint_index);
            }
        };
    visit(root, -1);
    model.root_link_ = 0;
    model.build(joint_order, source_name);
    return model;
}

void RobotModel::build(const std::vector<std::string>& joint_order, const std::string& source) {
    // q order.
    std::vector<int> revolute;
    for (int j = 0; j < numJoints(); ++j)
        if (joints_[static_cast<size_t>(j)].type == JointType::kRevolute) revolute.push_back(j);
    if (joint_order.empty()) {
        dof_joints_ = revolute;
    } else {
        std::vector<std::string> missing;
        for (const std::string& name : joint_order) {
            const int j = findJointAny(name);
            if (j < 0 || joints_[static_cast<size_t>(j)].type != JointType::kRevolute) {
                throw std::runtime_error("RobotModel: URDF '" + source + "': joint '" + name +
                                         "' of the requested joint order is " +
                                         (j < 0 ? "not in the URDF" : "fixed"));
            }
            if (std::find(dof_joints_.begin(), dof_joints_.end(), j) != dof_joints_.end()) {
                throw std::runtime_error("RobotModel: joint '" + name +
                                         "' appears twice in the requested joint order");
            }
            dof_joints_.push_back(j);
        }
        for (int j : revolute)
            if (std::find(dof_joints_.begin(), dof_joints_.end(), j) == dof_joints_.end())
                missing.push_back(joints_[static_cast<size_t>(j)].name);
        if (!missing.empty()) {
            std::string list;
            for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
            throw std::runtime_error("RobotModel: URDF '" + source +
                                     "': the requested joint order misses revolute joint(s) " +
                                     list + "; list every movable joint");
        }
    }
    dof_names_.clear();
    for (size_t i = 0; i < dof_joints_.size(); ++i) {
        joints_[static_cast<size_t>(dof_joints_[i])].q_index = static_cast<int>(i);
        dof_names_.push_back(joints_[static_cast<size_t>(dof_joints_[i])].name);
    }
    total_mass_kg_ = 0.0;
    for (const auto& l : links_) total_mass_kg_ += l.mass_kg;
    trees_.clear();
    for (int l = 0; l < numLinks(); ++l) trees_.push_back(makeTree(l));
}

RobotModel::Tree RobotModel::makeTree(int root) const {
    Tree t;
    t.node_of_link.assign(links_.size(), -1);
    Node r;
    r.link = root;
    t.nodes.push_back(r);
    t.node_of_link[static_cast<size_t>(root)] = 0;
    // Breadth-first over the undirected tree keeps parents before children.
    for (size_t k = 0; k < t.nodes.size(); ++k) {
        const int link = t.nodes[k].link;
        const LinkInfo& li = links_[static_cast<size_t>(link)];
        std::vector<std::pair<int, bool>> edges;  // (joint, reversed)
        for (int j : li.child_joints) edges.emplace_back(j, false);
        if (li.parent_joint >= 0) edges.emplace_back(li.parent_joint, true);
        for (const auto& [j, reversed] : edges) {
            const JointInfo& ji = joints_[static_cast<size_t>(j)];
            const int other = reversed ? ji.parent_link : ji.child_link;
            if (t.node_of_link[static_cast<size_t>(other)] >= 0) continue;
            Node n;
            n.link = other;
            n.parent = static_cast<int>(k);
            n.joint = j;
            n.reversed = reversed;
            n.q_index = ji.type == JointType::kRevolute ? ji.q_index : -1;
            const Eigen::Matrix3d& Ro = ji.origin.linear();
            const Eigen::Vector3d po = ji.origin.translation();
            n.axis = ji.axis;
            if (!reversed) {
                n.rot0 = Ro;
                n.pos0 = po;
                if (n.q_index >= 0) n.s_w = ji.axis;
            } else {
                // This node is the URDF parent P, its parent node the URDF child C. P moves
                // relative to C with angular velocity -axis*qd about the axis line through C's
                // origin: in P coordinates that line passes through po with direction Ro*axis.
                n.rot0 = Ro.transpose();
                n.pos0 = -Ro.transpose() * po;
                if (n.q_index >= 0) {
                    const Eigen::Vector3d u = Ro * ji.axis;
                    n.s_w = -u;
                    n.s_v = -po.cross(u);
                }
            }
            t.node_of_link[static_cast<size_t>(other)] = static_cast<int>(t.nodes.size());
            t.nodes.push_back(n);
        }
    }
    return t;
}

int RobotModel::resolveFrame(int frame) const {
    if (frame == -1) return root_link_;
    if (frame < 0 || frame >= numLinks()) {
        throw std::out_of_range("RobotModel: link index " + std::to_string(frame) +
                                " out of range [0, " + std::to_string(numLinks()) + ")");
    }
    return frame;
}

const RobotModel::Tree& RobotModel::tree(int frame) const {
    return trees_[static_cast<size_t>(resolveFrame(frame))];
}

void RobotModel::checkQ(const Eigen::VectorXd& v, const char* what) const {
    if (v.size() != numDofs()) {
        throw std::invalid_argument(std::string("RobotModel: ") + what + " has size " +
                                    std::to_string(v.size()) + ", the model has " +
                                    std::to_string(numDofs()) + " joints");
    }
}

int RobotModel::findLink(std::string_view name) const {
    for (int i = 0; i < numLinks(); ++i)
        if (links_[static_cast<size_t>(i)].name == name) return i;
    return -1;
}

int RobotModel::linkIndex(std::string_view name) const {
    const int i = findLink(name);
    if (i < 0) {
        std::string list;
        for (const auto& l : links_) list += (list.empty() ? "" : ", ") + l.name;
        throw std::out_of_range("RobotModel '" + name_ + "': no link named '" + std::string(name) +
                                "' (links: " + list + ")");
    }
    return i;
}

int RobotModel::findJointAny(std::string_view name) const {
    for (int i = 0; i < numJoints(); ++i)
        if (joints_[static_cast<size_t>(i)].name == name) return i;
    return -1;
}

int RobotModel::findJoint(std::string_view name) const {
    const int j = findJointAny(name);
    return j < 0 ? -1 : joints_[static_cast<size_t>(j)].q_index;
}

int RobotModel::jointIndex(std::string_view name) const {
    const int i = findJoint(name);
    if (i < 0) {
        std::string list;
        for (const auto& n : dof_names_) list += (list.empty() ? "" : ", ") + n;
        throw std::out_of_range("RobotModel '" + name_ + "': no revolute joint named '" +
                                std::string(name) + "' (joints: " + list + ")");
    }
    return i;
}

Eigen::VectorXd RobotModel::lowerLimits() const {
    Eigen::VectorXd v(numDofs());
    for (int i = 0; i < numDofs(); ++i) v[i] = dofJoint(i).lower_rad;
    return v;
}

Eigen::VectorXd RobotModel::upperLimits() const {
    Eigen::VectorXd v(numDofs());
    for (int i = 0; i < numDofs(); ++i) v[i] = dofJoint(i).upper_rad;
    return v;
}

// ---- kinematics -------------------------------------------------------------------------------

void RobotModel::nodeTransform(const Node& n, const Eigen::VectorXd& q, Eigen::Matrix3d& R,
                               Eigen::Vector3d& p) {
    if (n.q_index < 0) {
        R = n.rot0;
        p = n.pos0;
        return;
    }
    const double angle = q[n.q_index];
    if (!n.reversed) {
        R = n.rot0 * axisRotation(n.axis, angle);
        p = n.pos0;
    } else {
        const Eigen::Matrix3d Rq = axisRotation(n.axis, -angle);
        R = Rq * n.rot0;
        p = Rq * n.pos0;
    }
}

void RobotModel::nodePoses(const Tree& t, const Eigen::VectorXd& q, std::vector<Eigen::Matrix3d>& R,
                           std::vector<Eigen::Vector3d>& p) const {
    const size_t n = t.nodes.size();
    R.resize(n);
    p.resize(n);
    R[0].setIdentity();
    p[0].setZero();
    Eigen::Matrix3d Rl;
    Eigen::Vector3d pl;
    for (size_t k = 1; k < n; ++k) {
        const Node& nd = t.nodes[k];
        nodeTransform(nd, q, Rl, pl);
        const size_t a = static_cast<size_t>(nd.parent);
        p[k] = p[a] + R[a] * pl;
        R[k] = R[a] * Rl;
    }
}

std::vector<Eigen::Isometry3d> RobotModel::forwardKinematics(const Eigen::VectorXd& q,
                                                             int frame) const {
    checkQ(q, "q");
    const Tree& t = tree(frame);
    std::vector<Eigen::Matrix3d> R;
    std::vector<Eigen::Vector3d> p;
    nodePoses(t, q, R, p);
    std::vector<Eigen::Isometry3d> out(links_.size());
    for (size_t k = 0; k < t.nodes.size(); ++k) {
        Eigen::Isometry3d& T = out[static_cast<size_t>(t.nodes[k].link)];
        T.setIdentity();
        T.linear() = R[k];
        T.translation() = p[k];
    }
    return out;
}

Eigen::Isometry3d RobotModel::linkPose(const Eigen::VectorXd& q, int link, int frame) const {
    checkQ(q, "q");
    const Tree& t = tree(frame);
    int k = t.node_of_link[static_cast<size_t>(resolveFrame(link))];
    // Compose from the link up to the frame: T = T_{root,..} ... T_{parent,link}.
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    Eigen::Matrix3d Rl;
    Eigen::Vector3d pl;
    while (k > 0) {
        const Node& nd = t.nodes[static_cast<size_t>(k)];
        nodeTransform(nd, q, Rl, pl);
        p = pl + Rl * p;
        R = Rl * R;
        k = nd.parent;
    }
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = R;
    T.translation() = p;
    return T;
}

Eigen::Vector3d RobotModel::centerOfMass(const Eigen::VectorXd& q, int frame) const {
    checkQ(q, "q");
    const Tree& t = tree(frame);
    std::vector<Eigen::Matrix3d> R;
    std::vector<Eigen::Vector3d> p;
    nodePoses(t, q, R, p);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (size_t k = 0; k < t.nodes.size(); ++k) {
        const LinkInfo& l = links_[static_cast<size_t>(t.nodes[k].link)];
        sum += l.mass_kg * (p[k] + R[k] * l.com_m);
    }
    return total_mass_kg_ > 0.0 ? Eigen::Vector3d(sum / total_mass_kg_) : Eigen::Vector3d::Zero();
}

Eigen::MatrixXd RobotModel::comJacobian(const Eigen::VectorXd& q, int frame) const {
    checkQ(q, "q");
    const Tree& t = tree(frame);
    std::vector<Eigen::Matrix3d> R;
    std::vector<Eigen::Vector3d> p;
    nodePoses(t, q, R, p);
    const size_t n = t.nodes.size();
    // Mass-weighted CoM sums of every subtree (children after parents: sweep backwards).
    std::vector<double> m(n, 0.0);
    std::vector<Eigen::Vector3d> mc(n, Eigen::Vector3d::Zero());
    for (size_t k = 0; k < n; ++k) {
        const LinkInfo& l = links_[static_cast<size_t>(t.nodes[k].link)];
        m[k] = l.mass_kg;
        mc[k] = l.mass_kg * (p[k] + R[k] * l.com_m);
    }
    for (size_t k = n - 1; k > 0; --k) {
        const size_t a = static_cast<size_t>(t.nodes[k].parent);
        m[a] += m[k];
        mc[a] += mc[k];
    }
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3, numDofs());
    if (!(total_mass_kg_ > 0.0)) return J;
    for (size_t k = 1; k < n; ++k) {
        const Node& nd = t.nodes[k];
        if (nd.q_index < 0) continue;
        // The subtree moves rigidly with node k: v(x) = R s_v + (R s_w) x (x - p_k).
        const Eigen::Vector3d w = R[k] * nd.s_w;
        J.col(nd.q_index) =
            (m[k] * (R[k] * nd.s_v) + w.cross(mc[k] - m[k] * p[k])) / total_mass_kg_;
    }
    return J;
}

Eigen::Vector3d RobotModel::centerOfMassVelocity(const Eigen::VectorXd& q,
                                                 const Eigen::VectorXd& qd, int frame) const {
    checkQ(qd, "qd");
    return comJacobian(q, frame) * qd;
}

Eigen::MatrixXd RobotModel::frameJacobian(const Eigen::VectorXd& q, int link, int frame,
                                          const Eigen::Vector3d& point_in_link) const {
    checkQ(q, "q");
    const Tree& t = tree(frame);
    std::vector<Eigen::Matrix3d> R;
    std::vector<Eigen::Vector3d> p;
    nodePoses(t, q, R, p);
    int k = t.node_of_link[static_cast<size_t>(resolveFrame(link))];
    const Eigen::Vector3d x = p[static_cast<size_t>(k)] + R[static_cast<size_t>(k)] * point_in_link;
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(6, numDofs());
    while (k > 0) {
        const Node& nd = t.nodes[static_cast<size_t>(k)];
        if (nd.q_index >= 0) {
            const Eigen::Vector3d w = R[static_cast<size_t>(k)] * nd.s_w;
            J.block<3, 1>(0, nd.q_index) =
                R[static_cast<size_t>(k)] * nd.s_v + w.cross(x - p[static_cast<size_t>(k)]);
            J.block<3, 1>(3, nd.q_index) = w;
        }
        k = nd.parent;
    }
    return J;
}

// ---- dynamics ---------------------------------------------------------------------------------

Eigen::VectorXd RobotModel::inverseDynamics(int root, const Eigen::VectorXd& q,
                                            const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                            const Eigen::Vector3d& gravity_in_root_m_s2) const {
    Eigen::VectorXd tau;
    inverseDynamics(root, q, qd, qdd, gravity_in_root_m_s2, tau);
    return tau;
}

void RobotModel::inverseDynamics(int root, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                 const Eigen::VectorXd& qdd,
                                 const Eigen::Vector3d& gravity_in_root_m_s2,
                                 Eigen::VectorXd& tau) const {
    Eigen::Vector3d force, moment;
    inverseDynamics(root, q, qd, qdd, gravity_in_root_m_s2, tau, force, moment);
}

void RobotModel::inverseDynamics(int root, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                 const Eigen::VectorXd& qdd,
                                 const Eigen::Vector3d& gravity_in_root_m_s2, Eigen::VectorXd& tau,
                                 Eigen::Vector3d& root_force_n,
                                 Eigen::Vector3d& root_moment_nm) const {
    checkQ(q, "q");
    checkQ(qd, "qd");
    checkQ(qdd, "qdd");
    const Tree& t = tree(root);
    const size_t n = t.nodes.size();
    // Spatial quantities as pairs of 3-vectors in each node frame (Featherstone's RNEA):
    // motion (w, v at the origin), force (moment n at the origin, force f).
    struct State {
        Eigen::Matrix3d R;  // node in parent node frame
        Eigen::Vector3d p;
        Eigen::Vector3d w, v, dw, dv;  // velocity and spatial acceleration
        Eigen::Vector3d n, f;          // force transmitted from the parent across the joint
    };
    std::vector<State> s(n);
    s[0].w.setZero();
    s[0].v.setZero();
    // Gravity as a fictitious upward acceleration of the fixed root.
    s[0].dw.setZero();
    s[0].dv = -gravity_in_root_m_s2;
    for (size_t k = 0; k < n; ++k) {
        const Node& nd = t.nodes[k];
        State& c = s[k];
        if (k > 0) {
            const State& a = s[static_cast<size_t>(nd.parent)];
            nodeTransform(nd, q, c.R, c.p);
            const Eigen::Matrix3d Rt = c.R.transpose();
            c.w = Rt * a.w;
            c.v = Rt * (a.v + a.w.cross(c.p));
            c.dw = Rt * a.dw;
            c.dv = Rt * (a.dv + a.dw.cross(c.p));
            if (nd.q_index >= 0) {
                const double qdi = qd[nd.q_index];
                const double qddi = qdd[nd.q_index];
                const Eigen::Vector3d vjw = nd.s_w * qdi;
                const Eigen::Vector3d vjv = nd.s_v * qdi;
                // a = X a_parent + S qdd + v x S qd (motion cross product).
                c.dw += nd.s_w * qddi + c.w.cross(vjw);
                c.dv += nd.s_v * qddi + c.w.cross(vjv) + c.v.cross(vjw);
                c.w += vjw;
                c.v += vjv;
            }
        }
        // f = I a + v x* I v with the spatial inertia at the node origin.
        const LinkInfo& l = links_[static_cast<size_t>(nd.link)];
        const double m = l.mass_kg;
        const Eigen::Vector3d& com = l.com_m;
        const Eigen::Vector3d hv = m * (c.v + c.w.cross(com));  // linear momentum
        const Eigen::Vector3d hw = l.inertia_com_kgm2 * c.w + com.cross(hv);
        const Eigen::Vector3d ia_f = m * (c.dv + c.dw.cross(com));
        const Eigen::Vector3d ia_n = l.inertia_com_kgm2 * c.dw + com.cross(ia_f);
        c.n = ia_n + c.w.cross(hw) + c.v.cross(hv);
        c.f = ia_f + c.w.cross(hv);
    }
    tau.setZero(numDofs());
    for (size_t k = n - 1; k > 0; --k) {
        const Node& nd = t.nodes[k];
        const State& c = s[k];
        if (nd.q_index >= 0) tau[nd.q_index] = nd.s_w.dot(c.n) + nd.s_v.dot(c.f);
        State& a = s[static_cast<size_t>(nd.parent)];
        const Eigen::Vector3d fp = c.R * c.f;
        a.f += fp;
        a.n += c.R * c.n + c.p.cross(fp);
    }
    // After the backward pass the root node holds the whole tree's (I a + v x* I v) with gravity
    // as the root's fictitious upward acceleration: the wrench its support must supply.
    root_force_n = s[0].f;
    root_moment_nm = s[0].n;
}

Eigen::VectorXd RobotModel::gravityTorques(int root, const Eigen::VectorXd& q,
                                           const Eigen::Vector3d& gravity_in_root_m_s2) const {
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(numDofs());
    return inverseDynamics(root, q, zero, zero, gravity_in_root_m_s2);
}

Eigen::MatrixXd RobotModel::massMatrix(int root, const Eigen::VectorXd& q) const {
    const int nq = numDofs();
    Eigen::MatrixXd M(nq, nq);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(nq);
    Eigen::VectorXd e = zero, col;
    for (int i = 0; i < nq; ++i) {
        e[i] = 1.0;
        inverseDynamics(root, q, zero, e, Eigen::Vector3d::Zero(), col);
        M.col(i) = col;
        e[i] = 0.0;
    }
    return M;
}

Eigen::Vector3d RobotModel::gravityInFrame(const Eigen::Quaterniond& world_from_frame,
                                           double g_m_s2) {
    return world_from_frame.normalized().conjugate() * Eigen::Vector3d(0.0, 0.0, -g_m_s2);
}

}  // namespace stride::model
