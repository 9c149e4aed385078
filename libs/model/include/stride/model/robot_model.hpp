// Rigid-body model of a robot loaded from URDF: kinematic tree, forward kinematics, centre of mass,
// Jacobians and recursive Newton-Euler inverse dynamics with any link as the fixed root.
//
// Every computation takes an explicit `frame` (a link index): results are expressed in, and taken
// relative to, that link's frame, as if that link were the fixed root of the tree. This is how the
// fused-angle paper's *single support models* (§III-A: "one per root link", each assuming its root
// link is fixed in free space) are expressed: a model rooted at `left_foot` is just `frame =
// linkIndex("left_foot")`. The tree is re-rooted internally, joint angle signs stay those of URDF.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace stride::model {

/// Standard gravity (m/s^2).
inline constexpr double kStandardGravity_m_s2 = 9.80665;

enum class JointType {
    kRevolute,  ///< URDF revolute or continuous (continuous: infinite position limits)
    kFixed,
};

/// One URDF joint. `origin` is the joint (= child link) frame in the parent link frame at q = 0.
struct JointInfo {
    std::string name;
    JointType type = JointType::kFixed;
    int parent_link = -1;
    int child_link = -1;
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit, in the child link frame
    int q_index = -1;                                 ///< index into q, -1 for fixed joints
    double lower_rad = -std::numeric_limits<double>::infinity();
    double upper_rad = std::numeric_limits<double>::infinity();
    double velocity_limit_rad_s = std::numeric_limits<double>::infinity();
    double effort_limit_nm = std::numeric_limits<double>::infinity();
};

/// One URDF link with its inertial parameters (zero mass when the URDF has no <inertial>).
struct LinkInfo {
    std::string name;
    int parent_joint = -1;  ///< -1 for the URDF root link
    std::vector<int> child_joints;
    double mass_kg = 0.0;
    Eigen::Vector3d com_m = Eigen::Vector3d::Zero();             ///< in the link frame
    Eigen::Matrix3d inertia_com_kgm2 = Eigen::Matrix3d::Zero();  ///< about the CoM, link axes
};

class RobotModel {
  public:
    /// Loads a URDF file. `joint_order`, when not empty, fixes the order of the joint vector q and
    /// must list every revolute/continuous joint exactly once; otherwise q follows a depth-first
    /// traversal from the root with children sorted by joint name. Throws std::runtime_error naming
    /// the file and the problem (missing file, malformed XML, unsupported joint type, ...).
    static RobotModel fromUrdfFile(const std::string& path,
                                   const std::vector<std::string>& joint_order = {});
    /// Same from URDF text; `source_name` is used in error messages.
    static RobotModel fromUrdfString(const std::string& xml,
                                     const std::vector<std::string>& joint_order = {},
                                     const std::string& source_name = "<urdf string>");

    // ---- structure -------------------------------------------------------------------------
    int numDofs() const { return static_cast<int>(dof_joints_.size()); }
    int numLinks() const { return static_cast<int>(links_.size()); }
    int numJoints() const { return static_cast<int>(joints_.size()); }  ///< including fixed
    int rootLink() const { return root_link_; }
    const std::string& name() const { return name_; }

    /// Link index by name; throws std::out_of_range listing the known links.
    int linkIndex(std::string_view name) const;
    /// Link index by name or -1.
    int findLink(std::string_view name) const;
    /// Index into q of a revolute joint; throws std::out_of_range (also for fixed joints).
    int jointIndex(std::string_view name) const;
    /// Index into q or -1.
    int findJoint(std::string_view name) const;
    /// Index of any joint (fixed included) into joints(), or -1.
    int findJointAny(std::string_view name) const;

    const std::vector<LinkInfo>& links() const { return links_; }
    const std::vector<JointInfo>& joints() const { return joints_; }
    const LinkInfo& link(int index) const { return links_.at(static_cast<size_t>(index)); }
    /// The joint driven by q[i].
    const JointInfo& dofJoint(int i) const {
        return joints_[static_cast<size_t>(dof_joints_.at(static_cast<size_t>(i)))];
    }
    /// Joint names in q order.
    const std::vector<std::string>& jointNames() const { return dof_names_; }
    Eigen::VectorXd lowerLimits() const;
    Eigen::VectorXd upperLimits() const;
    double totalMass() const { return total_mass_kg_; }

    // ---- kinematics --------------------------------------------------------------------------
    /// Pose of every link relative to link `frame` (indexed by link). -1 means rootLink().
    std::vector<Eigen::Isometry3d> forwardKinematics(const Eigen::VectorXd& q,
                                                     int frame = -1) const;
    /// Pose of `link` relative to `frame` (walks only the path between them).
    Eigen::Isometry3d linkPose(const Eigen::VectorXd& q, int link, int frame = -1) const;

    /// Whole-body centre of mass in `frame`.
    Eigen::Vector3d centerOfMass(const Eigen::VectorXd& q, int frame = -1) const;
    /// d/dt of centerOfMass(q, frame) = comJacobian(q, frame) * qd (3 x numDofs).
    Eigen::MatrixXd comJacobian(const Eigen::VectorXd& q, int frame = -1) const;
    Eigen::Vector3d centerOfMassVelocity(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                         int frame = -1) const;

    /// Geometric Jacobian (6 x numDofs) of the point `point_in_link` (link coordinates) fixed on
    /// `link`, relative to `frame` and expressed in it: rows 0-2 the point's linear velocity,
    /// rows 3-5 the link's angular velocity.
    Eigen::MatrixXd frameJacobian(
        const Eigen::VectorXd& q, int link, int frame = -1,
        const Eigen::Vector3d& point_in_link = Eigen::Vector3d::Zero()) const;

    // ---- dynamics ----------------------------------------------------------------------------
    /// Recursive Newton-Euler inverse dynamics with link `root` fixed in space: joint torques (Nm,
    /// URDF sign: torque on the child about +axis) producing qdd at (q, qd) under the gravity
    /// acceleration vector `gravity_in_root_m_s2` expressed in the root link frame (e.g.
    /// R_world_root^T * (0, 0, -9.81)). No external forces act on any link but the root.
    Eigen::VectorXd inverseDynamics(int root, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                    const Eigen::VectorXd& qdd,
                                    const Eigen::Vector3d& gravity_in_root_m_s2) const;
    /// Same with gravity from the root link's orientation in the world (z up, |g| = g_m_s2).
    Eigen::VectorXd inverseDynamics(int root, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                    const Eigen::VectorXd& qdd,
                                    const Eigen::Quaterniond& world_from_root,
                                    double g_m_s2 = kStandardGravity_m_s2) const {
        return inverseDynamics(root, q, qd, qdd, gravityInFrame(world_from_root, g_m_s2));
    }
    /// Same, writing into `tau` (resized if needed).
    void inverseDynamics(int root, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                         const Eigen::VectorXd& qdd, const Eigen::Vector3d& gravity_in_root_m_s2,
                         Eigen::VectorXd& tau) const;
    /// Same, also giving the wrench that the support holding the root exerts on the root link:
    /// force and moment about the root frame origin, in the root frame. For a stance foot as root
    /// these are F and M of eq. (1), steering paper (the ground reaction), from which the ZMP
    /// follows.
    void inverseDynamics(int root, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                         const Eigen::VectorXd& qdd, const Eigen::Vector3d& gravity_in_root_m_s2,
                         Eigen::VectorXd& tau, Eigen::Vector3d& root_force_n,
                         Eigen::Vector3d& root_moment_nm) const;
    /// Gravity torques g(q) for link `root` fixed (inverseDynamics with qd = qdd = 0).
    Eigen::VectorXd gravityTorques(int root, const Eigen::VectorXd& q,
                                   const Eigen::Vector3d& gravity_in_root_m_s2) const;
    /// Joint-space mass matrix M(q) of the model rooted at `root` (columns from inverse dynamics).
    Eigen::MatrixXd massMatrix(int root, const Eigen::VectorXd& q) const;
    /// Gravity vector in a link frame given that link's orientation in the world (z up).
    static Eigen::Vector3d gravityInFrame(const Eigen::Quaterniond& world_from_frame,
                                          double g_m_s2 = kStandardGravity_m_s2);

  private:
    // The tree seen from one root link: nodes in parent-before-child order.
    struct Node {
        int link = -1;
        int parent = -1;        // node index, -1 for the root
        int joint = -1;         // joint to the parent node, -1 for the root
        bool reversed = false;  // the joint's URDF child is the parent node
        int q_index = -1;
        // Pose of this node in the parent node frame: forward joint T = O * Rot(axis, q); reversed
        // T = Rot(axis, -q) * O^-1 with axis in the parent node frame.
        Eigen::Matrix3d rot0 = Eigen::Matrix3d::Identity();
        Eigen::Vector3d pos0 = Eigen::Vector3d::Zero();
        Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
        // Motion subspace in this node frame: angular part s_w, linear (at the origin) s_v.
        Eigen::Vector3d s_w = Eigen::Vector3d::Zero();
        Eigen::Vector3d s_v = Eigen::Vector3d::Zero();
    };
    struct Tree {
        std::vector<Node> nodes;
        std::vector<int> node_of_link;
    };

    RobotModel() = default;
    void build(const std::vector<std::string>& joint_order, const std::string& source);
    Tree makeTree(int root) const;
    const Tree& tree(int frame) const;
    int resolveFrame(int frame) const;
    void checkQ(const Eigen::VectorXd& v, const char* what) const;
    // Node pose in its parent node frame.
    static void nodeTransform(const Node& n, const Eigen::VectorXd& q, Eigen::Matrix3d& R,
                              Eigen::Vector3d& p);
    // Node poses in the tree root frame.
    void nodePoses(const Tree& t, const Eigen::VectorXd& q, std::vector<Eigen::Matrix3d>& R,
                   std::vector<Eigen::Vector3d>& p) const;

    std::string name_;
    std::string source_;
    std::vector<LinkInfo> links_;
    std::vector<JointInfo> joints_;
    std::vector<int> dof_joints_;  // q index -> joint index
    std::vector<std::string> dof_names_;
    int root_link_ = -1;
    double total_mass_kg_ = 0.0;
    std::vector<Tree> trees_;  // one per link as root
};

}  // namespace stride::model
