#include "stride/sim/world.hpp"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletCollisionCommon.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "stride/math/rotations.hpp"

namespace stride::sim {

const char* toString(GroundModel m) {
    return m == GroundModel::kSoft ? "soft" : "rigid";
}

namespace {

btVector3 toBt(const Eigen::Vector3d& v) {
    return btVector3(v.x(), v.y(), v.z());
}
Eigen::Vector3d toEigen(const btVector3& v) {
    return Eigen::Vector3d(v.x(), v.y(), v.z());
}
btQuaternion toBt(const Eigen::Quaterniond& q) {
    return btQuaternion(q.x(), q.y(), q.z(), q.w());
}
Eigen::Quaterniond toEigen(const btQuaternion& q) {
    return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
}
btTransform toBt(const Eigen::Isometry3d& t) {
    btTransform r;
    r.setOrigin(toBt(Eigen::Vector3d(t.translation())));
    r.setRotation(toBt(Eigen::Quaterniond(t.linear()).normalized()));
    return r;
}

// Collision filter groups: the ground, the trunk (root body) and one bit per limb.
constexpr int kGroundGroup = 1 << 0;
constexpr int kTrunkGroup = 1 << 1;
int limbGroup(int limb) {
    return 1 << std::min(limb + 1, 30);
}
constexpr int kGroundTag = -2;  // userIndex of ground objects (robot colliders: body index)

struct InertialFrame {
    Eigen::Isometry3d urdf_to_com = Eigen::Isometry3d::Identity();  // COM frame in URDF frame
    Eigen::Vector3d principal = Eigen::Vector3d::Zero();            // diagonal inertia
};

// Bullet bodies live in their principal inertial frame (as URDF2Bullet does), so the URDF
// inertia is used as given, only diagonalised.
InertialFrame inertialFrame(const Body& b) {
    InertialFrame f;
    f.urdf_to_com.translation() = b.com_m;
    const Eigen::Matrix3d& i = b.inertia_kg_m2;
    const double off = std::abs(i(0, 1)) + std::abs(i(0, 2)) + std::abs(i(1, 2));
    if (off <= 1e-12 * i.trace()) {
        f.principal = i.diagonal();
        return f;
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(i);
    Eigen::Matrix3d r = es.eigenvectors();
    if (r.determinant() < 0) r.col(2) = -r.col(2);
    f.urdf_to_com.linear() = r;
    f.principal = es.eigenvalues();
    return f;
}

struct Push {
    int body = 0;
    Eigen::Vector3d point_com = Eigen::Vector3d::Zero();  // in the body's COM frame
    Eigen::Vector3d force_world = Eigen::Vector3d::Zero();
    std::int64_t steps_left = 0;
};

struct Hold {
    bool active = false;
    Eigen::Vector3d pos = Eigen::Vector3d::Zero();  // trunk URDF frame, world
    Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();
    Eigen::Vector3d lin_vel = Eigen::Vector3d::Zero();  // trunk origin, world
    Eigen::Vector3d ang_vel = Eigen::Vector3d::Zero();  // world
};

// Every Bullet object of one simulation, created together and destroyed together.
struct Scene {
    std::unique_ptr<btDefaultCollisionConfiguration> config;
    std::unique_ptr<btCollisionDispatcher> dispatcher;
    std::unique_ptr<btDbvtBroadphase> broadphase;
    std::unique_ptr<btMultiBodyConstraintSolver> solver;
    std::unique_ptr<btMultiBodyDynamicsWorld> world;
    std::unique_ptr<btMultiBody> mb;
    std::vector<std::unique_ptr<btCollisionShape>> shapes;
    std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;  // by body; may be null
    std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
    std::vector<btMultiBodyJointMotor*> friction_motors;  // by joint, owned by `constraints`
    std::vector<std::unique_ptr<btCollisionShape>> ground_shapes;
    std::vector<std::unique_ptr<btCollisionObject>> ground;
    int trunk_mask = kGroundGroup;

    void clearGround() {
        for (auto& g : ground) world->removeCollisionObject(g.get());
        ground.clear();
        ground_shapes.clear();
    }

    ~Scene() {
        if (world) {
            for (auto& c : constraints) world->removeMultiBodyConstraint(c.get());
            clearGround();
            for (auto& c : colliders) {
                if (c) world->removeCollisionObject(c.get());
            }
            if (mb) world->removeMultiBody(mb.get());
        }
        world.reset();
        constraints.clear();
        colliders.clear();
        mb.reset();
        shapes.clear();
        solver.reset();
        broadphase.reset();
        dispatcher.reset();
        config.reset();
    }
};

}  // namespace

struct World::Impl {
    WorldParams params;
    RobotDescription desc;
    std::vector<InertialFrame> inertial;  // by body
    std::vector<int> joint_body;          // joint index -> body index
    std::vector<ServoParams> servo_params;
    std::vector<ServoCommand> commands;
    std::vector<ServoEffort> efforts;
    std::vector<double> temperatures_c;
    std::vector<double> max_stiffness;  // numerical cap per joint (SolverParams)
    double battery_v = 15.0;
    ImuModel imu;
    ImuReading imu_reading;
    int imu_body = 0;
    Eigen::Isometry3d imu_in_body = Eigen::Isometry3d::Identity();  // sensor frame, body URDF
    std::array<int, 2> foot_body{0, 0};
    std::array<Eigen::Isometry3d, 2> foot_in_body{Eigen::Isometry3d::Identity(),
                                                  Eigen::Isometry3d::Identity()};
    // Bottom corners of each foot's collision box in the foot body's URDF frame (FootTruth).
    std::array<std::array<Eigen::Vector3d, 4>, 2> foot_corners_in_body{};
    GroundModel ground_model = GroundModel::kRigid;
    TerrainParams terrain;
    std::unique_ptr<Scene> scene;
    std::vector<Push> pushes;
    Hold hold;
    bool initial_hold = false;  // InitialMotion: re-place after each step until a torque command
    bool torque_commanded = false;
    std::int64_t steps = 0;
    double dt = 0.001;
    double sub_dt = 0.001;  // one Bullet step: dt / SolverParams::substeps

    // State after the last step (or placement).
    std::vector<Eigen::Isometry3d> com_pose;  // body COM frames, world
    std::vector<Eigen::Vector3d> com_vel;     // body COM linear velocity, world
    std::vector<Eigen::Vector3d> ang_vel;     // body angular velocity, world
    Eigen::Vector3d imu_point_vel = Eigen::Vector3d::Zero();
    std::array<FootTruth, 2> feet_contact;

    explicit Impl(const WorldParams& p)
        : params(p), desc(loadRobotDescription(p.urdf_path)), imu(p.imu, p.seed) {}

    btMultiBody& mb() { return *scene->mb; }
    const btMultiBody& mb() const { return *scene->mb; }

    [[noreturn]] void fail(const std::string& what, const std::string& todo) const {
        throw SimError("sim: " + what + " (URDF '" + desc.source + "'); " + todo);
    }

    void validate() {
        const SolverParams& s = params.solver;
        if (!(s.time_step_s > 0.0) || !std::isfinite(s.time_step_s) || s.time_step_s > 0.05) {
            fail("SolverParams::time_step_s must be in (0, 0.05] s", "use e.g. 0.001");
        }
        if (s.solver_iterations < 1)
            fail("SolverParams::solver_iterations must be >= 1", "use 50-100");
        if (s.substeps < 1 || s.substeps > 100)
            fail("SolverParams::substeps must be in [1, 100]", "use 1 (one Bullet step) to 10");
        if (!(params.battery_voltage_v >= 0.0) || !std::isfinite(params.battery_voltage_v)) {
            fail("WorldParams::battery_voltage_v must be finite and >= 0", "use e.g. 15");
        }
        if (!params.gravity_m_s2.allFinite())
            fail("WorldParams::gravity_m_s2 must be finite", "fix it");
        dt = s.time_step_s;
        sub_dt = dt / s.substeps;
        battery_v = params.battery_voltage_v;

        // Joint names: each a movable URDF joint, no duplicates, none of the URDF's missing.
        std::set<std::string> seen;
        for (std::size_t i = 0; i < params.joint_names.size(); ++i) {
            const std::string& n = params.joint_names[i];
            const int b = desc.bodyOfJoint(n);
            if (b < 0) {
                fail("joint '" + n + "' (WorldParams::joint_names[" + std::to_string(i) +
                         "]) is not a revolute joint of the URDF",
                     "use the URDF's joint names (check spelling and robot.yaml 'joints')");
            }
            if (!seen.insert(n).second) fail("joint '" + n + "' is listed twice", "list it once");
            joint_body.push_back(b);
        }
        for (std::size_t b = 1; b < desc.bodies.size(); ++b) {
            if (!seen.count(desc.bodies[b].joint)) {
                fail("URDF joint '" + desc.bodies[b].joint +
                         "' is missing from WorldParams::joint_names",
                     "list every movable joint (or make it fixed in the URDF)");
            }
        }
        const std::size_t n = joint_body.size();
        if (params.servos.empty()) {
            servo_params.assign(n, ServoParams{});
        } else if (params.servos.size() == n) {
            servo_params = params.servos;
        } else {
            fail("WorldParams::servos has " + std::to_string(params.servos.size()) +
                     " entries for " + std::to_string(n) + " joints",
                 "give one per joint in joint_names order, or none for defaults");
        }
        for (std::size_t j = 0; j < n; ++j)
            servo_params[j].validate("joint '" + params.joint_names[j] + "'");
        commands.assign(n, ServoCommand{});
        efforts.assign(n, ServoEffort{});
        temperatures_c.resize(n);
        for (std::size_t j = 0; j < n; ++j)
            temperatures_c[j] = servo_params[j].ambient_temperature_c;

        const auto frameOf = [&](const std::string& link, const std::string& what) -> const Frame& {
            auto it = desc.frames.find(link);
            if (it == desc.frames.end()) {
                fail(what + " '" + link + "' is not a link of the URDF",
                     "use one of its link names");
            }
            return it->second;
        };
        const Frame& imu_frame = frameOf(params.imu_link, "WorldParams::imu_link");
        imu_body = imu_frame.body;
        imu_in_body = imu_frame.body_to_frame;
        imu_in_body.linear() = imu_in_body.linear() * imu.mountOffset().toRotationMatrix();
        for (int f = 0; f < 2; ++f) {
            const Frame& ff =
                frameOf(params.foot_links[static_cast<std::size_t>(f)], "WorldParams::foot_links");
            foot_body[static_cast<std::size_t>(f)] = ff.body;
            foot_in_body[static_cast<std::size_t>(f)] = ff.body_to_frame;
            footCorners(f);
        }
        const ContactParams& cp = params.contact;
        if (!(cp.soft_stiffness_n_m > 0.0) || !std::isfinite(cp.soft_stiffness_n_m) ||
            !(cp.soft_damping_n_s_m >= 0.0) || !std::isfinite(cp.soft_damping_n_s_m)) {
            fail("ContactParams::soft_stiffness_n_m must be > 0 and soft_damping_n_s_m >= 0",
                 "use e.g. 4e4 N/m and 800 N s/m per contact point");
        }
        ground_model = cp.ground_model;
        for (const auto& b : desc.bodies) inertial.push_back(inertialFrame(b));
        computeStiffnessLimits();
        terrain = params.terrain;
    }

    // The foot's sole corners: the bottom face of the (first) box collision shape of the foot
    // link; without one, all four at the sole point.
    void footCorners(int f) {
        const auto k = static_cast<std::size_t>(f);
        const std::string& link = params.foot_links[k];
        const Body& body = desc.bodies[static_cast<std::size_t>(foot_body[k])];
        for (const auto& c : body.collisions) {
            if (c.type != CollisionShape::Type::Box || c.link != link) continue;
            const Eigen::Vector3d h = 0.5 * c.size_m;
            const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
            for (int i = 0; i < 4; ++i) {
                foot_corners_in_body[k][static_cast<std::size_t>(i)] =
                    c.pose * Eigen::Vector3d(sx[i] * h.x(), sy[i] * h.y(), -h.z());
            }
            return;
        }
        for (auto& p : foot_corners_in_body[k]) p = foot_in_body[k] * params.sole_offset_m;
    }

    // Lower bound of the inertia a joint moves about its axis, whatever the other joints do: the
    // child link about the axis, plus every deeper link's smallest principal moment.
    void computeStiffnessLimits() {
        max_stiffness.assign(joint_body.size(), std::numeric_limits<double>::infinity());
        const double factor = params.solver.servo_stiffness_limit;
        if (!(factor > 0.0)) return;
        for (std::size_t j = 0; j < joint_body.size(); ++j) {
            const int jb = joint_body[j];
            const Body& child = desc.bodies[static_cast<std::size_t>(jb)];
            const Eigen::Vector3d& a = child.axis;
            const Eigen::Vector3d c_perp = child.com_m - child.com_m.dot(a) * a;
            double i_min = a.dot(child.inertia_kg_m2 * a) + child.mass_kg * c_perp.squaredNorm();
            for (std::size_t b = 1; b < desc.bodies.size(); ++b) {
                int up = desc.bodies[b].parent;
                while (up > 0 && up != jb) up = desc.bodies[static_cast<std::size_t>(up)].parent;
                if (up != jb) continue;
                Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(desc.bodies[b].inertia_kg_m2);
                i_min += es.eigenvalues().minCoeff();
            }
            max_stiffness[j] = factor * i_min / (sub_dt * sub_dt);  // per Bullet step
        }
    }

    // ---- scene construction -------------------------------------------------------------

    void buildScene() {
        scene.reset();
        auto sc = std::make_unique<Scene>();
        sc->config = std::make_unique<btDefaultCollisionConfiguration>();
        sc->dispatcher = std::make_unique<btCollisionDispatcher>(sc->config.get());
        sc->broadphase = std::make_unique<btDbvtBroadphase>();
        sc->solver = std::make_unique<btMultiBodyConstraintSolver>();
        sc->world = std::make_unique<btMultiBodyDynamicsWorld>(
            sc->dispatcher.get(), sc->broadphase.get(), sc->solver.get(), sc->config.get());
        btMultiBodyDynamicsWorld& w = *sc->world;
        w.setGravity(toBt(params.gravity_m_s2));

        const SolverParams& s = params.solver;
        btContactSolverInfo& si = w.getSolverInfo();
        si.m_numIterations = s.solver_iterations;
        si.m_erp = s.joint_limit_erp;
        si.m_erp2 = s.contact_erp;
        si.m_frictionERP = s.friction_erp;
        si.m_globalCfm = 0.0;
        si.m_frictionCFM = 0.0;
        si.m_splitImpulse = 0;  // inert for multibody contacts anyway
        si.m_restitution = 0.0;
        si.m_linearSlop = s.linear_slop_m;
        si.m_warmstartingFactor = s.warmstarting_factor;
        si.m_leastSquaresResidualThreshold = s.residual_threshold;
        si.m_solverMode = SOLVER_USE_WARMSTARTING | SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_SIMD;

        const int n_links = static_cast<int>(desc.bodies.size()) - 1;
        const Body& root = desc.bodies[0];
        sc->mb = std::make_unique<btMultiBody>(n_links, root.mass_kg, toBt(inertial[0].principal),
                                               /*fixedBase=*/false, /*canSleep=*/false);
        btMultiBody& m = *sc->mb;
        for (int b = 1; b <= n_links; ++b) {
            const Body& body = desc.bodies[static_cast<std::size_t>(b)];
            const InertialFrame& pf = inertial[static_cast<std::size_t>(body.parent)];
            const InertialFrame& cf = inertial[static_cast<std::size_t>(b)];
            // Joint frame and child COM frame in the parent COM frame at q = 0 (URDF2Bullet's
            // parentComToThisPivotOffset / thisPivotToThisComOffset).
            const Eigen::Isometry3d joint_in_parent_com =
                pf.urdf_to_com.inverse() * body.parent_to_joint;
            const Eigen::Isometry3d child_in_parent_com = joint_in_parent_com * cf.urdf_to_com;
            const Eigen::Quaterniond rot_parent_to_this(child_in_parent_com.linear().transpose());
            const Eigen::Matrix3d com_r_t = cf.urdf_to_com.linear().transpose();
            const Eigen::Vector3d axis = com_r_t * body.axis;
            const Eigen::Vector3d parent_com_to_pivot = joint_in_parent_com.translation();
            const Eigen::Vector3d pivot_to_com = com_r_t * cf.urdf_to_com.translation();
            m.setupRevolute(b - 1, body.mass_kg, toBt(cf.principal), body.parent - 1,
                            toBt(rot_parent_to_this.normalized()), toBt(axis),
                            toBt(parent_com_to_pivot), toBt(pivot_to_com),
                            /*disableParentCollision=*/true);
        }
        m.finalizeMultiDof();
        m.setCanSleep(false);
        m.setHasSelfCollision(params.contact.self_collision);
        m.setLinearDamping(s.link_linear_damping);
        m.setAngularDamping(s.link_angular_damping);
        m.setMaxCoordinateVelocity(s.max_joint_velocity_rad_s);
        m.setUseGyroTerm(true);
        w.addMultiBody(&m);

        // Colliders: one compound per body, children placed in the body's COM frame. Every body
        // gets one: Bullet files a multibody constraint (friction motor, limit) under its link
        // collider's island and silently drops it when the link has none (and the unsplit-island
        // path of btMultiBodyDynamicsWorld 3.24 drops all multibody constraints).
        int all_limbs = 0;
        for (std::size_t b = 1; b < desc.bodies.size(); ++b)
            all_limbs |= limbGroup(desc.bodies[b].limb);
        sc->colliders.resize(desc.bodies.size());
        const ContactParams& cp = params.contact;
        for (std::size_t b = 0; b < desc.bodies.size(); ++b) {
            const Body& body = desc.bodies[b];
            auto compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false);
            for (const auto& c : body.collisions) {
                std::unique_ptr<btCollisionShape> child;
                switch (c.type) {
                    case CollisionShape::Type::Box:
                        child = std::make_unique<btBoxShape>(toBt(Eigen::Vector3d(0.5 * c.size_m)));
                        break;
                    case CollisionShape::Type::Sphere:
                        child = std::make_unique<btSphereShape>(c.size_m.x());
                        break;
                    case CollisionShape::Type::Cylinder:
                        child = std::make_unique<btCylinderShapeZ>(
                            btVector3(c.size_m.x(), c.size_m.x(), 0.5 * c.size_m.y()));
                        break;
                }
                child->setMargin(cp.collision_margin_m);
                compound->addChildShape(toBt(inertial[b].urdf_to_com.inverse() * c.pose),
                                        child.get());
                sc->shapes.push_back(std::move(child));
            }
            int group = 0, mask = 0;
            if (body.collisions.empty()) {
                // A collider that touches nothing (the root also needs one to be held
                // kinematically).
                auto dot = std::make_unique<btSphereShape>(0.001);
                compound->addChildShape(btTransform::getIdentity(), dot.get());
                sc->shapes.push_back(std::move(dot));
                group = b == 0 ? kTrunkGroup : 0;
                mask = 0;
            } else if (b == 0) {
                group = kTrunkGroup;
                mask = kGroundGroup;
            } else {
                group = limbGroup(body.limb);
                mask = kGroundGroup | (cp.self_collision ? (all_limbs & ~group) : 0);
            }
            if (b == 0) sc->trunk_mask = mask;
            auto col = std::make_unique<btMultiBodyLinkCollider>(&m, static_cast<int>(b) - 1);
            col->setCollisionShape(compound.get());
            sc->shapes.push_back(std::move(compound));
            col->setFriction(cp.link_friction);
            col->setRestitution(cp.restitution);
            col->setRollingFriction(0.0);
            col->setSpinningFriction(0.0);
            col->setActivationState(DISABLE_DEACTIVATION);
            col->setUserIndex(static_cast<int>(b));
            const bool is_foot =
                static_cast<int>(b) == foot_body[0] || static_cast<int>(b) == foot_body[1];
            if (is_foot && cp.friction_anchors) {
                col->setCollisionFlags(col->getCollisionFlags() |
                                       btCollisionObject::CF_HAS_FRICTION_ANCHOR);
            }
            w.addCollisionObject(col.get(), group, mask);
            if (b == 0) {
                m.setBaseCollider(col.get());
            } else {
                m.getLink(static_cast<int>(b) - 1).m_collider = col.get();
            }
            sc->colliders[b] = std::move(col);
        }

        // Joint limits, and per joint a zero-velocity motor whose impulse cap is the friction.
        for (std::size_t b = 1; b < desc.bodies.size(); ++b) {
            const Body& body = desc.bodies[b];
            if (!body.has_limits) continue;
            auto lim = std::make_unique<btMultiBodyJointLimitConstraint>(
                &m, static_cast<int>(b) - 1, body.lower_rad, body.upper_rad);
            w.addMultiBodyConstraint(lim.get());
            sc->constraints.push_back(std::move(lim));
        }
        for (std::size_t j = 0; j < joint_body.size(); ++j) {
            auto motor = std::make_unique<btMultiBodyJointMotor>(&m, joint_body[j] - 1, 0.0, 0.0);
            motor->setVelocityTarget(0.0, 1.0);
            motor->setPositionTarget(0.0, 0.0);
            sc->friction_motors.push_back(motor.get());
            w.addMultiBodyConstraint(motor.get());
            sc->constraints.push_back(std::move(motor));
        }
        scene = std::move(sc);
        buildGround();
    }

    // ---- terrain ------------------------------------------------------------------------

    // Terrain frame: the floor is flat at z = 0 (and step_height for x >= step_x) in a frame
    // rotated about y so that the world floor rises along x by tan(slope).
    Eigen::Matrix3d terrainRotation() const {
        return Eigen::AngleAxisd(-terrain.slope_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
    }

    void buildGround() {
        Scene& sc = *scene;
        sc.clearGround();
        constexpr double kHalfSize = 50.0;  // m
        constexpr double kThickness = 1.0;  // m
        const Eigen::Matrix3d r = terrainRotation();
        auto addBox = [&](double x0, double x1, double top) {
            const Eigen::Vector3d half(0.5 * (x1 - x0), kHalfSize, 0.5 * kThickness);
            auto shape = std::make_unique<btBoxShape>(toBt(half));
            shape->setMargin(params.contact.collision_margin_m);
            auto obj = std::make_unique<btCollisionObject>();
            obj->setCollisionShape(shape.get());
            Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
            t.linear() = r;
            t.translation() = r * Eigen::Vector3d(0.5 * (x0 + x1), 0.0, top - 0.5 * kThickness);
            obj->setWorldTransform(toBt(t));
            obj->setFriction(params.contact.ground_friction);
            obj->setRestitution(params.contact.restitution);
            obj->setRollingFriction(0.0);
            obj->setSpinningFriction(0.0);
            obj->setUserIndex(kGroundTag);
            if (ground_model == GroundModel::kSoft) {
                // The robot's colliders keep Bullet's (practically infinite) default stiffness:
                // the combined spring is the ground's.
                obj->setContactStiffnessAndDamping(params.contact.soft_stiffness_n_m,
                                                   params.contact.soft_damping_n_s_m);
            }
            sc.world->addCollisionObject(obj.get(), kGroundGroup, ~kGroundGroup);
            sc.ground_shapes.push_back(std::move(shape));
            sc.ground.push_back(std::move(obj));
        };
        // Boxes rather than a plane: box-box contact yields a full manifold every step.
        if (terrain.step_height_m == 0.0) {
            addBox(-kHalfSize, kHalfSize, 0.0);
        } else {
            addBox(-kHalfSize, terrain.step_x_m, 0.0);
            addBox(terrain.step_x_m, kHalfSize, terrain.step_height_m);
        }
    }

    double groundHeight(double x, double /*y*/) const {
        const double c = std::cos(terrain.slope_rad), s = std::sin(terrain.slope_rad);
        // Surface point (u, y, h) in the terrain frame is at world x = c u - s h, z = s u + c h.
        auto heightFor = [&](double h) { return x * std::tan(terrain.slope_rad) + h / c; };
        if (terrain.step_height_m != 0.0) {
            const double u_on_step = (x + s * terrain.step_height_m) / c;
            if (u_on_step >= terrain.step_x_m) return heightFor(terrain.step_height_m);
        }
        return heightFor(0.0);
    }

    // ---- state --------------------------------------------------------------------------

    Eigen::Isometry3d trunkPoseFromBase() const {
        return com_pose[0] * inertial[0].urdf_to_com.inverse();
    }

    // Refreshes link poses and velocities from Bullet.
    void readState() {
        const btMultiBody& m = mb();
        const int n = m.getNumLinks();
        btAlignedObjectArray<btQuaternion> world_to_local;
        btAlignedObjectArray<btVector3> local_origin;
        scene->mb->forwardKinematics(world_to_local, local_origin);
        std::vector<btVector3> omega(static_cast<std::size_t>(n) + 1),
            vel(static_cast<std::size_t>(n) + 1);
        m.compTreeLinkVelocities(omega.data(), vel.data());
        com_pose.resize(static_cast<std::size_t>(n) + 1);
        com_vel.resize(com_pose.size());
        ang_vel.resize(com_pose.size());
        for (int i = 0; i <= n; ++i) {
            const auto k = static_cast<std::size_t>(i);
            const Eigen::Quaterniond local_to_world = toEigen(world_to_local[i]).conjugate();
            Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
            t.linear() = local_to_world.toRotationMatrix();
            t.translation() = toEigen(local_origin[i]);
            com_pose[k] = t;
            com_vel[k] = local_to_world * toEigen(vel[k]);
            ang_vel[k] = local_to_world * toEigen(omega[k]);
        }
    }

    Eigen::Isometry3d bodyUrdfPose(int b) const {
        return com_pose[static_cast<std::size_t>(b)] *
               inertial[static_cast<std::size_t>(b)].urdf_to_com.inverse();
    }

    Eigen::Vector3d pointVelocity(int b, const Eigen::Vector3d& p_world) const {
        const auto k = static_cast<std::size_t>(b);
        return com_vel[k] + ang_vel[k].cross(p_world - com_pose[k].translation());
    }

    // Places the base so that the trunk URDF frame is at `trunk` and updates everything derived.
    void setTrunkPose(const Eigen::Isometry3d& trunk, const Eigen::Vector3d& lin_vel,
                      const Eigen::Vector3d& ang_vel_w) {
        btMultiBody& m = mb();
        const Eigen::Isometry3d base = trunk * inertial[0].urdf_to_com;
        m.setBaseWorldTransform(toBt(base));
        m.setBaseOmega(toBt(ang_vel_w));
        m.setBaseVel(toBt(
            Eigen::Vector3d(lin_vel + ang_vel_w.cross(base.translation() - trunk.translation()))));
        btAlignedObjectArray<btQuaternion> world_to_local;
        btAlignedObjectArray<btVector3> local_origin;
        m.forwardKinematics(world_to_local, local_origin);
        m.updateCollisionObjectWorldTransforms(world_to_local, local_origin);
    }

    void setTrunkKinematic(bool kinematic) {
        Scene& sc = *scene;
        btMultiBodyLinkCollider* col = sc.colliders[0].get();
        col->setDynamicType(kinematic ? btCollisionObject::CF_KINEMATIC_OBJECT
                                      : btCollisionObject::CF_DYNAMIC_OBJECT);
        // A kinematic trunk touching the static floor would give the solver two immovable bodies.
        if (btBroadphaseProxy* h = col->getBroadphaseHandle()) {
            h->m_collisionFilterMask = kinematic ? 0 : sc.trunk_mask;
            sc.broadphase->getOverlappingPairCache()->cleanProxyFromPairs(h, sc.dispatcher.get());
        }
    }

    void place(const std::vector<double>& q, const Eigen::Vector3d& xy_yaw) {
        buildScene();
        btMultiBody& m = mb();
        for (std::size_t j = 0; j < q.size(); ++j) {
            m.setJointPos(joint_body[j] - 1, q[j]);
            m.setJointVel(joint_body[j] - 1, 0.0);
        }
        Eigen::Isometry3d trunk = Eigen::Isometry3d::Identity();
        trunk.linear() = Eigen::AngleAxisd(xy_yaw.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
        trunk.translation() = Eigen::Vector3d(xy_yaw.x(), xy_yaw.y(), 0.0);
        setTrunkPose(trunk, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
        readState();
        // Lift the robot so that its lowest collision point touches the floor.
        double lift = -std::numeric_limits<double>::infinity();
        for (std::size_t b = 0; b < desc.bodies.size(); ++b) {
            const Eigen::Isometry3d pose = bodyUrdfPose(static_cast<int>(b));
            for (const auto& c : desc.bodies[b].collisions) {
                const Eigen::Isometry3d t = pose * c.pose;
                Eigen::Vector3d half = 0.5 * c.size_m;
                if (c.type == CollisionShape::Type::Sphere)
                    half = Eigen::Vector3d::Constant(c.size_m.x());
                if (c.type == CollisionShape::Type::Cylinder) {
                    half = Eigen::Vector3d(c.size_m.x(), c.size_m.x(), 0.5 * c.size_m.y());
                }
                for (int corner = 0; corner < 8; ++corner) {
                    const Eigen::Vector3d local((corner & 1) ? half.x() : -half.x(),
                                                (corner & 2) ? half.y() : -half.y(),
                                                (corner & 4) ? half.z() : -half.z());
                    Eigen::Vector3d p = t * local;
                    if (c.type == CollisionShape::Type::Sphere) {
                        p = t.translation() - Eigen::Vector3d(0, 0, c.size_m.x());
                    }
                    lift = std::max(lift, groundHeight(p.x(), p.y()) - p.z());
                }
            }
        }
        if (!std::isfinite(lift))
            lift = groundHeight(trunk.translation().x(), trunk.translation().y());
        trunk.translation().z() += lift;
        setTrunkPose(trunk, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
        readState();
        clearAfterPlacing();
    }

    // The state after place(): no efforts, no contacts, a fresh IMU sample.
    void clearAfterPlacing() {
        imu_point_vel = imuPointVelocity();
        for (auto& e : efforts) e = ServoEffort{};
        feet_contact = {};
        const std::int64_t seq = imu_reading.seq;  // the sensor keeps counting across resets
        imu_reading = ImuReading{};
        imu_reading.seq = seq;
        imu_reading.time_s = static_cast<double>(steps) * dt;
        imu_reading.temperature_c = imu.temperature();
    }

    // Trunk pose that puts foot `f`'s frame at `foot_world` with the joints at q (trunk at the
    // origin first: the foot's pose relative to the trunk).
    Eigen::Isometry3d trunkForFoot(const std::vector<double>& q, int f,
                                   const Eigen::Isometry3d& foot_world) {
        btMultiBody& m = mb();
        for (std::size_t j = 0; j < q.size(); ++j) m.setJointPos(joint_body[j] - 1, q[j]);
        setTrunkPose(Eigen::Isometry3d::Identity(), Eigen::Vector3d::Zero(),
                     Eigen::Vector3d::Zero());
        readState();
        const auto k = static_cast<std::size_t>(f);
        const Eigen::Isometry3d trunk_from_foot = bodyUrdfPose(foot_body[k]) * foot_in_body[k];
        return foot_world * trunk_from_foot.inverse();
    }

    // rebuild false (the InitialMotion hold): the scene and its contact manifolds stay, so that
    // the feet have all their contact points when the hold ends (a fresh scene finds them over
    // several steps and the first steps would rock the foot on one corner).
    void placeOnFoot(const std::vector<double>& q, const std::vector<double>& qd, int f,
                     const Eigen::Vector3d& xy_yaw, bool rebuild = true) {
        if (rebuild) buildScene();
        Eigen::Isometry3d foot = Eigen::Isometry3d::Identity();
        foot.linear() = Eigen::AngleAxisd(xy_yaw.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
        // The sole slightly in the floor: Bullet's box-box contact finds no point at zero depth,
        // so a foot placed exactly on the floor would carry no load in its first step.
        foot.translation() =
            Eigen::Vector3d(xy_yaw.x(), xy_yaw.y(),
                            groundHeight(xy_yaw.x(), xy_yaw.y()) - params.sole_offset_m.z() -
                                params.initial_motion.sole_penetration_m);
        // The trunk twist that keeps the foot still: central difference of the trunk pose along
        // q ± h q̇ with the foot fixed (exact to O(h²) for these smooth kinematics).
        const double h = 1e-6;
        std::vector<double> qp = q, qm = q;
        for (std::size_t j = 0; j < q.size(); ++j) {
            qp[j] += h * qd[j];
            qm[j] -= h * qd[j];
        }
        const Eigen::Isometry3d tp = trunkForFoot(qp, f, foot), tm = trunkForFoot(qm, f, foot);
        const Eigen::Vector3d v = (tp.translation() - tm.translation()) / (2.0 * h);
        const Eigen::AngleAxisd d(tp.linear() * tm.linear().transpose());
        const Eigen::Vector3d w = d.axis() * d.angle() / (2.0 * h);
        const Eigen::Isometry3d trunk = trunkForFoot(q, f, foot);
        btMultiBody& m = mb();
        for (std::size_t j = 0; j < q.size(); ++j) m.setJointVel(joint_body[j] - 1, qd[j]);
        setTrunkPose(trunk, v, w);
        readState();
        clearAfterPlacing();
    }

    Eigen::Isometry3d imuPose() const { return bodyUrdfPose(imu_body) * imu_in_body; }

    Eigen::Vector3d imuPointVelocity() const {
        if (hold.active && imu_body == 0) {
            return hold.lin_vel + hold.ang_vel.cross(imuPose().translation() - hold.pos);
        }
        return pointVelocity(imu_body, imuPose().translation());
    }

    Eigen::Vector3d imuBodyAngularVelocity() const {
        if (hold.active && imu_body == 0) return hold.ang_vel;
        return ang_vel[static_cast<std::size_t>(imu_body)];
    }

    // ---- stepping -----------------------------------------------------------------------

    void applyServos(double h) {
        btMultiBody& m = mb();
        for (std::size_t j = 0; j < joint_body.size(); ++j) {
            const int link = joint_body[j] - 1;
            const ServoParams& p = servo_params[j];
            const double q = m.getJointPos(link);
            const double qd = m.getJointVel(link);
            const ServoEffort e = ServoModel::evaluate(p, commands[j], ServoModel::quantize(p, q),
                                                       qd, battery_v, max_stiffness[j]);
            m.addJointTorque(link, e.motor_torque_nm);
            scene->friction_motors[j]->setMaxAppliedImpulse(e.resist_torque_nm * h);
            efforts[j] = e;
            temperatures_c[j] =
                ServoModel::updateTemperature(p, temperatures_c[j], e.motor_torque_nm, h);
        }
    }

    // Adds the active pushes' forces for the next Bullet step.
    void applyPushes() {
        btMultiBody& m = mb();
        for (const auto& p : pushes) {
            const auto k = static_cast<std::size_t>(p.body);
            const Eigen::Vector3d at = com_pose[k] * p.point_com;
            const Eigen::Vector3d torque = (at - com_pose[k].translation()).cross(p.force_world);
            if (p.body == 0) {
                m.addBaseForce(toBt(p.force_world));
                m.addBaseTorque(toBt(torque));
            } else {
                m.addLinkForce(p.body - 1, toBt(p.force_world));
                m.addLinkTorque(p.body - 1, toBt(torque));
            }
        }
    }

    // One World::step() of every push has passed.
    void countDownPushes() {
        for (auto& p : pushes) --p.steps_left;
        pushes.erase(std::remove_if(pushes.begin(), pushes.end(),
                                    [](const Push& p) { return p.steps_left <= 0; }),
                     pushes.end());
    }

    // The contact forces of the last Bullet step (its impulses over its length h).
    void readContacts(double h) {
        Scene& sc = *scene;
        std::array<Eigen::Vector3d, 2> force{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
        std::array<Eigen::Vector3d, 2> cop_sum{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
        std::array<double, 2> normal{0.0, 0.0};
        std::array<int, 2> points{0, 0};
        const btCollisionObject* foot_col[2] = {
            sc.colliders[static_cast<std::size_t>(foot_body[0])].get(),
            sc.colliders[static_cast<std::size_t>(foot_body[1])].get()};
        const int nm = sc.dispatcher->getNumManifolds();
        for (int i = 0; i < nm; ++i) {
            const btPersistentManifold* man = sc.dispatcher->getManifoldByIndexInternal(i);
            const btCollisionObject* a = man->getBody0();
            const btCollisionObject* b = man->getBody1();
            for (int f = 0; f < 2; ++f) {
                if (!foot_col[f]) continue;
                const bool foot_is_a = (a == foot_col[f] && b->getUserIndex() == kGroundTag);
                const bool foot_is_b = (b == foot_col[f] && a->getUserIndex() == kGroundTag);
                if (!foot_is_a && !foot_is_b) continue;
                for (int c = 0; c < man->getNumContacts(); ++c) {
                    const btManifoldPoint& pt = man->getContactPoint(c);
                    const double ln = pt.getAppliedImpulse();
                    if (ln <= 0.0) continue;
                    // The normal points from B to A; friction impulses act along +dir on A.
                    Eigen::Vector3d imp =
                        toEigen(pt.m_normalWorldOnB) * ln +
                        toEigen(pt.m_lateralFrictionDir1) * pt.m_appliedImpulseLateral1 +
                        toEigen(pt.m_lateralFrictionDir2) * pt.m_appliedImpulseLateral2;
                    if (foot_is_b) imp = -imp;
                    const Eigen::Vector3d on_ground =
                        toEigen(foot_is_a ? pt.getPositionWorldOnB() : pt.getPositionWorldOnA());
                    const auto k = static_cast<std::size_t>(f);
                    force[k] += imp / h;
                    ++points[k];
                    normal[k] += ln / h;
                    cop_sum[k] += (ln / h) * on_ground;
                }
            }
        }
        for (std::size_t f = 0; f < 2; ++f) {
            feet_contact[f].force_n = force[f];
            feet_contact[f].cop_m =
                normal[f] > 0.0 ? Eigen::Vector3d(cop_sum[f] / normal[f]) : Eigen::Vector3d::Zero();
            feet_contact[f].contact = normal[f] > params.contact.contact_force_threshold_n;
            feet_contact[f].contact_points = points[f];
        }
    }

    void step() {
        for (int k = 0; k < params.solver.substeps; ++k) {
            applyServos(sub_dt);
            applyPushes();
            scene->world->stepSimulation(sub_dt, 0, sub_dt);
            if (hold.active) {
                hold.pos += hold.lin_vel * sub_dt;
                const double w = hold.ang_vel.norm();
                if (w > 0.0)
                    hold.rot = Eigen::AngleAxisd(w * sub_dt, hold.ang_vel / w).toRotationMatrix() *
                               hold.rot;
                Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
                t.linear() = hold.rot;
                t.translation() = hold.pos;
                setTrunkPose(t, hold.lin_vel, hold.ang_vel);
            }
        }
        countDownPushes();
        ++steps;
        readState();
        readContacts(sub_dt);
        // IMU: specific force from the finite difference of the IMU point's world velocity.
        const Eigen::Vector3d v = imuPointVelocity();
        const Eigen::Vector3d f_world = (v - imu_point_vel) / dt - params.gravity_m_s2;
        imu_point_vel = v;
        const Eigen::Matrix3d r_sensor = imuPose().linear();
        imu_reading =
            imu.sample(r_sensor.transpose() * imuBodyAngularVelocity(),
                       r_sensor.transpose() * f_world, static_cast<double>(steps) * dt, dt);
    }
};

// ---- World -------------------------------------------------------------------------------

World::World(const WorldParams& params) : impl_(std::make_unique<Impl>(params)) {
    impl_->validate();
    std::vector<double> q = params.initial_joint_positions_rad;
    if (q.empty()) q.assign(numJoints(), 0.0);
    const InitialMotion& m = params.initial_motion;
    if (m.enabled) {
        placeOnFoot(q, m.joint_velocities_rad_s, m.stance_foot, params.initial_base_xy_yaw);
        impl_->initial_hold = m.hold_until_torque_command;
    } else {
        reset(q, params.initial_base_xy_yaw);
    }
}

bool World::initialMotionHeld() const {
    return impl_->initial_hold;
}

World::~World() = default;

std::size_t World::numJoints() const {
    return impl_->joint_body.size();
}
const std::vector<std::string>& World::jointNames() const {
    return impl_->params.joint_names;
}
const RobotDescription& World::description() const {
    return impl_->desc;
}
const WorldParams& World::params() const {
    return impl_->params;
}
double World::totalMass() const {
    return impl_->desc.totalMass();
}

std::size_t World::jointIndex(const std::string& name) const {
    const auto& n = impl_->params.joint_names;
    auto it = std::find(n.begin(), n.end(), name);
    if (it == n.end()) {
        throw SimError("sim: unknown joint '" + name + "'; use one of WorldParams::joint_names");
    }
    return static_cast<std::size_t>(it - n.begin());
}

void World::setServoCommand(const std::vector<ServoCommand>& commands) {
    if (commands.size() != numJoints()) {
        throw SimError("sim: setServoCommand got " + std::to_string(commands.size()) +
                       " commands for " + std::to_string(numJoints()) +
                       " joints; send one per joint in joint order");
    }
    for (std::size_t j = 0; j < commands.size(); ++j) {
        setServoCommand(j, commands[j]);
        if (commands[j].mode == ServoMode::kTorque) impl_->torque_commanded = true;
    }
}

void World::setServoCommand(std::size_t joint, const ServoCommand& command) {
    if (joint >= numJoints()) {
        throw SimError("sim: servo index " + std::to_string(joint) + " out of range (" +
                       std::to_string(numJoints()) + " joints)");
    }
    if (!std::isfinite(command.position_rad) || !std::isfinite(command.p_gain) ||
        command.p_gain < 0 || !std::isfinite(command.torque_nm) ||
        !std::isfinite(command.damping_nm_s_rad) || command.damping_nm_s_rad < 0) {
        throw SimError("sim: servo command for '" + impl_->params.joint_names[joint] +
                       "' is not finite or has a negative p_gain or damping; reject it before "
                       "sending");
    }
    impl_->commands[joint] = command;
}

void World::setBatteryVoltage(double volts) {
    if (!std::isfinite(volts) || volts < 0) {
        throw SimError("sim: battery voltage must be finite and >= 0 (got " +
                       std::to_string(volts) + ")");
    }
    impl_->battery_v = volts;
}

void World::step() {
    impl_->step();
    const WorldParams& p = impl_->params;
    if (impl_->initial_hold && impl_->torque_commanded &&
        time_s() >= p.initial_motion.min_hold_s - 1e-9)
        impl_->initial_hold = false;
    if (impl_->initial_hold) {
        // Back to the initial state; the step's IMU sample (of a state 1 ms from it) stays.
        const ImuReading imu = impl_->imu_reading;
        impl_->placeOnFoot(p.initial_joint_positions_rad, p.initial_motion.joint_velocities_rad_s,
                           p.initial_motion.stance_foot, p.initial_base_xy_yaw, false);
        impl_->imu_reading = imu;
    }
}

void World::step(int n) {
    for (int i = 0; i < n; ++i) step();
}

double World::time_s() const {
    return static_cast<double>(impl_->steps) * impl_->dt;
}
std::int64_t World::stepCount() const {
    return impl_->steps;
}
double World::timeStep_s() const {
    return impl_->dt;
}

std::vector<ServoReading> World::servos() const {
    const Impl& s = *impl_;
    std::vector<ServoReading> out(numJoints());
    for (std::size_t j = 0; j < out.size(); ++j) {
        const int link = s.joint_body[j] - 1;
        out[j].position_rad = ServoModel::quantize(s.servo_params[j], s.mb().getJointPos(link));
        out[j].velocity_rad_s = s.mb().getJointVel(link);
        // From the motor current: the drive torque less the back-EMF share at this speed.
        out[j].torque_nm = s.efforts[j].motor_torque_nm;
        const ServoCommand& c = s.commands[j];
        if (c.torque_enabled && c.mode == ServoMode::kPosition) {
            out[j].torque_nm -=
                ServoModel::backEmfDamping(s.servo_params[j]) * out[j].velocity_rad_s;
        } else if (c.torque_enabled && c.mode == ServoMode::kDamping) {
            out[j].torque_nm = -c.damping_nm_s_rad * out[j].velocity_rad_s;
        }
        out[j].temperature_c = s.temperatures_c[j];
    }
    return out;
}

ImuReading World::imu() const {
    return impl_->imu_reading;
}
ImuModel& World::imuModel() {
    return impl_->imu;
}

Eigen::Isometry3d World::linkPose(const std::string& link) const {
    const Frame& f = impl_->desc.frame(link);
    return impl_->bodyUrdfPose(f.body) * f.body_to_frame;
}

Truth World::truth() const {
    const Impl& s = *impl_;
    Truth t;
    t.time_s = time_s();
    const Eigen::Isometry3d trunk = s.bodyUrdfPose(0);
    t.base_pos_m = trunk.translation();
    t.base_quat = Eigen::Quaterniond(trunk.linear()).normalized();
    if (s.hold.active) {
        t.base_lin_vel_m_s = s.hold.lin_vel;
        t.base_ang_vel_world_rad_s = s.hold.ang_vel;
    } else {
        t.base_lin_vel_m_s = s.pointVelocity(0, trunk.translation());
        t.base_ang_vel_world_rad_s = s.ang_vel[0];
    }
    t.base_ang_vel_rad_s = trunk.linear().transpose() * t.base_ang_vel_world_rad_s;
    t.imu_quat = Eigen::Quaterniond(s.imuPose().linear()).normalized();
    double mass = 0.0;
    for (std::size_t b = 0; b < s.desc.bodies.size(); ++b) {
        const double m = s.desc.bodies[b].mass_kg;
        mass += m;
        t.com_pos_m += m * s.com_pose[b].translation();
        t.com_vel_m_s += m * s.com_vel[b];
    }
    t.com_pos_m /= mass;
    t.com_vel_m_s /= mass;
    for (std::size_t f = 0; f < 2; ++f) {
        t.feet[f] = s.feet_contact[f];
        const Eigen::Isometry3d foot = s.bodyUrdfPose(s.foot_body[f]) * s.foot_in_body[f];
        t.feet[f].sole_pos_m = foot * s.params.sole_offset_m;
        t.feet[f].sole_quat = Eigen::Quaterniond(foot.linear()).normalized();
        const Eigen::Isometry3d body = s.bodyUrdfPose(s.foot_body[f]);
        for (std::size_t c = 0; c < 4; ++c) {
            const Eigen::Vector3d p = body * s.foot_corners_in_body[f][c];
            t.feet[f].corner_pos_m[c] = p;
            t.feet[f].corner_height_m[c] = p.z() - s.groundHeight(p.x(), p.y());
        }
    }
    t.joint_pos_rad.resize(numJoints());
    t.joint_vel_rad_s.resize(numJoints());
    for (std::size_t j = 0; j < numJoints(); ++j) {
        t.joint_pos_rad[j] = s.mb().getJointPos(s.joint_body[j] - 1);
        t.joint_vel_rad_s[j] = s.mb().getJointVel(s.joint_body[j] - 1);
    }
    t.gyro_bias_rad_s = s.imu.gyroBias();
    t.gyro_scale = s.imu.gyroScale();
    t.imu_temperature_c = s.imu.temperature();
    t.ground_height_m = s.groundHeight(t.base_pos_m.x(), t.base_pos_m.y());
    const double tilt = std::acos(std::clamp(trunk.linear()(2, 2), -1.0, 1.0));
    t.fallen = (t.base_pos_m.z() - t.ground_height_m) < s.params.fall.min_trunk_height_m ||
               tilt > s.params.fall.max_tilt_rad;
    t.trunk_held = s.hold.active;
    return t;
}

void World::applyPush(const std::string& link, const Eigen::Vector3d& force_world_n,
                      const Eigen::Vector3d& point_link_m, double duration_s) {
    if (!force_world_n.allFinite() || !point_link_m.allFinite() || !std::isfinite(duration_s) ||
        duration_s < 0) {
        throw SimError("sim: push on '" + link +
                       "' has a non-finite force/point or a negative duration; fix the request");
    }
    const Frame& f = impl_->desc.frame(link);
    Push p;
    p.body = f.body;
    p.point_com = impl_->inertial[static_cast<std::size_t>(f.body)].urdf_to_com.inverse() *
                  (f.body_to_frame * point_link_m);
    p.force_world = force_world_n;
    p.steps_left = std::max<std::int64_t>(1, std::llround(duration_s / impl_->dt));
    impl_->pushes.push_back(p);
}

void World::setTerrain(double step_height_m, double step_x_m, double slope_rad) {
    if (!std::isfinite(step_height_m) || !std::isfinite(step_x_m) || !std::isfinite(slope_rad) ||
        std::abs(slope_rad) > 0.6 || std::abs(step_x_m) > 40.0 || std::abs(step_height_m) > 1.0) {
        throw SimError(
            "sim: terrain out of range (step height within +-1 m, step x within +-40 m, "
            "slope within +-0.6 rad); fix the request");
    }
    impl_->terrain = TerrainParams{step_height_m, step_x_m, slope_rad};
    impl_->buildGround();
}

void World::setGroundModel(GroundModel model) {
    impl_->ground_model = model;
    impl_->buildGround();
}

GroundModel World::groundModel() const {
    return impl_->ground_model;
}

double World::groundHeight(double x_m, double y_m) const {
    return impl_->groundHeight(x_m, y_m);
}

void World::holdTrunk(bool enable, const Eigen::Vector3d& pos_m, const Eigen::Vector3d& rpy_rad,
                      const Eigen::Vector3d& lin_vel_m_s, const Eigen::Vector3d& ang_vel_rad_s) {
    Impl& s = *impl_;
    // Puts the trunk at the hold pose with the hold's velocities. A new hold pose is a teleport:
    // the IMU sees only the motion given by the velocities.
    const auto applyHold = [&s] {
        Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
        t.linear() = s.hold.rot;
        t.translation() = s.hold.pos;
        s.setTrunkPose(t, s.hold.lin_vel, s.hold.ang_vel);
        s.readState();
        s.imu_point_vel = s.imuPointVelocity();
    };
    if (!enable) {
        if (!s.hold.active) return;
        s.setTrunkKinematic(false);
        s.hold.active = false;
        applyHold();  // released where it was held, with the hold's velocities
        return;
    }
    if (!pos_m.allFinite() || !rpy_rad.allFinite() || !lin_vel_m_s.allFinite() ||
        !ang_vel_rad_s.allFinite()) {
        throw SimError("sim: holdTrunk pose/velocity is not finite; fix the request");
    }
    if (!s.hold.active) s.setTrunkKinematic(true);
    s.hold.active = true;
    s.hold.pos = pos_m;
    s.hold.rot = math::rotmatFromEuler({rpy_rad.z(), rpy_rad.y(), rpy_rad.x()});
    s.hold.lin_vel = lin_vel_m_s;
    s.hold.ang_vel = ang_vel_rad_s;
    applyHold();
}

void World::moveHeldTrunk(const Eigen::Vector3d& pos_m, const Eigen::Vector3d& rpy_rad,
                          double duration_s) {
    if (!(duration_s > 0.0) || !std::isfinite(duration_s) || !pos_m.allFinite() ||
        !rpy_rad.allFinite()) {
        throw SimError("sim: moveHeldTrunk needs a finite pose and a duration > 0 s");
    }
    const Truth t = truth();
    const Eigen::Matrix3d r0 = t.base_quat.toRotationMatrix();
    const Eigen::Matrix3d r1 = math::rotmatFromEuler({rpy_rad.z(), rpy_rad.y(), rpy_rad.x()});
    const Eigen::AngleAxisd d(r1 * r0.transpose());  // the rotation still to go, world frame
    const Eigen::Vector3d w = d.axis() * (d.angle() / duration_s);
    const Eigen::Vector3d v = (pos_m - t.base_pos_m) / duration_s;
    const math::EulerZYX e0 = math::eulerFromRotmat(r0);
    holdTrunk(true, t.base_pos_m, Eigen::Vector3d(e0.roll, e0.pitch, e0.yaw), v, w);
}

bool World::trunkHeld() const {
    return impl_->hold.active;
}

void World::reset(const std::vector<double>& joint_positions_rad,
                  const Eigen::Vector3d& base_xy_yaw) {
    if (joint_positions_rad.size() != numJoints()) {
        throw SimError("sim: reset got " + std::to_string(joint_positions_rad.size()) +
                       " joint positions for " + std::to_string(numJoints()) +
                       " joints; give one per joint in joint order");
    }
    for (double q : joint_positions_rad) {
        if (!std::isfinite(q))
            throw SimError("sim: reset joint position is not finite; fix the pose");
    }
    if (!base_xy_yaw.allFinite()) throw SimError("sim: reset base x/y/yaw is not finite; fix it");
    impl_->hold = Hold{};
    impl_->pushes.clear();
    impl_->initial_hold = false;  // a reset ends the InitialMotion hold
    impl_->place(joint_positions_rad, base_xy_yaw);
}

void World::placeOnFoot(const std::vector<double>& joint_positions_rad,
                        const std::vector<double>& joint_velocities_rad_s, int foot,
                        const Eigen::Vector3d& foot_xy_yaw) {
    if (joint_positions_rad.size() != numJoints() || joint_velocities_rad_s.size() != numJoints())
        throw SimError("sim: placeOnFoot needs " + std::to_string(numJoints()) +
                       " joint positions and velocities in joint order");
    for (std::size_t j = 0; j < numJoints(); ++j) {
        if (!std::isfinite(joint_positions_rad[j]) || !std::isfinite(joint_velocities_rad_s[j]))
            throw SimError("sim: placeOnFoot joint state is not finite; fix it");
    }
    if (foot != 0 && foot != 1) throw SimError("sim: placeOnFoot foot must be 0 or 1");
    if (!foot_xy_yaw.allFinite()) throw SimError("sim: placeOnFoot x/y/yaw is not finite; fix it");
    impl_->hold = Hold{};
    impl_->pushes.clear();
    impl_->placeOnFoot(joint_positions_rad, joint_velocities_rad_s, foot, foot_xy_yaw);
}

}  // namespace stride::sim
