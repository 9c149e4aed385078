// Per-call cost of the model computations on the 18-DOF kid robot (config/robots/kid/robot.urdf;
// falls back to the test biped of tests/unit/model/data when the kid URDF is missing).
#include "stride/model/feed_forward_torques.hpp"
#include "stride/model/kid_robot.hpp"
#include "stride/model/leg_kinematics.hpp"
#include "stride/model/robot_model.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

namespace {

using namespace stride::model;

const RobotModel& model() {
    static const RobotModel m = [] {
        std::string path = std::string(STRIDE_SOURCE_DIR) + "/config/robots/kid/robot.urdf";
        if (!std::filesystem::exists(path))
            path = std::string(STRIDE_SOURCE_DIR) + "/tests/unit/model/data/test_biped.urdf";
        return RobotModel::fromUrdfFile(path, kidJointOrder());
    }();
    return m;
}

Eigen::VectorXd randomVector(int n, double amplitude, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-amplitude, amplitude);
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = u(rng);
    return v;
}

Eigen::VectorXd walkingPose() {
    Eigen::VectorXd q = randomVector(18, 0.3, 1);
    q[3] = 0.8;  // knees bent
    q[9] = 0.7;
    q[14] = -0.5;  // elbows
    q[17] = -0.5;
    return q;
}

void BM_ForwardKinematicsAllLinks(benchmark::State& state) {
    const Eigen::VectorXd q = walkingPose();
    for (auto _ : state) benchmark::DoNotOptimize(model().forwardKinematics(q));
}
BENCHMARK(BM_ForwardKinematicsAllLinks)->Unit(benchmark::kMicrosecond);

void BM_LinkPoseFootInTrunk(benchmark::State& state) {
    const Eigen::VectorXd q = walkingPose();
    const int foot = model().linkIndex("left_foot");
    for (auto _ : state) benchmark::DoNotOptimize(model().linkPose(q, foot));
}
BENCHMARK(BM_LinkPoseFootInTrunk)->Unit(benchmark::kMicrosecond);

void BM_CenterOfMassInFootFrame(benchmark::State& state) {
    const Eigen::VectorXd q = walkingPose();
    const int foot = model().linkIndex("left_foot");
    for (auto _ : state) benchmark::DoNotOptimize(model().centerOfMass(q, foot));
}
BENCHMARK(BM_CenterOfMassInFootFrame)->Unit(benchmark::kMicrosecond);

void BM_CenterOfMassVelocity(benchmark::State& state) {
    const Eigen::VectorXd q = walkingPose();
    const Eigen::VectorXd qd = randomVector(18, 1.0, 2);
    const int foot = model().linkIndex("left_foot");
    for (auto _ : state) benchmark::DoNotOptimize(model().centerOfMassVelocity(q, qd, foot));
}
BENCHMARK(BM_CenterOfMassVelocity)->Unit(benchmark::kMicrosecond);

void BM_FrameJacobianFootInTrunk(benchmark::State& state) {
    const Eigen::VectorXd q = walkingPose();
    const int foot = model().linkIndex("left_foot");
    for (auto _ : state) benchmark::DoNotOptimize(model().frameJacobian(q, foot));
}
BENCHMARK(BM_FrameJacobianFootInTrunk)->Unit(benchmark::kMicrosecond);

const LegKinematics& leftLeg() {
    static const LegKinematics k = LegKinematics::fromModel(
        model(), LegJointNames::withPrefix("left_"), LegKinematicsParams{.foot_link = "left_foot"});
    return k;
}

void BM_LegForward(benchmark::State& state) {
    const Vector6d q = leftLeg().extract(walkingPose());
    for (auto _ : state) benchmark::DoNotOptimize(leftLeg().forward(q));
}
BENCHMARK(BM_LegForward)->Unit(benchmark::kMicrosecond);

void BM_LegInverse(benchmark::State& state) {
    const Eigen::Isometry3d T = leftLeg().forward(leftLeg().extract(walkingPose()));
    for (auto _ : state) benchmark::DoNotOptimize(leftLeg().inverse(T));
}
BENCHMARK(BM_LegInverse)->Unit(benchmark::kMicrosecond);

void BM_InverseDynamicsTrunkRoot(benchmark::State& state) {
    const Eigen::VectorXd q = walkingPose(), qd = randomVector(18, 2.0, 3),
                          qdd = randomVector(18, 10.0, 4);
    const int trunk = model().linkIndex("trunk");
    Eigen::VectorXd tau(18);
    for (auto _ : state) {
        model().inverseDynamics(trunk, q, qd, qdd, Eigen::Vector3d(0, 0, -9.81), tau);
        benchmark::DoNotOptimize(tau.data());
    }
}
BENCHMARK(BM_InverseDynamicsTrunkRoot)->Unit(benchmark::kMicrosecond);

void BM_InverseDynamicsFootRoot(benchmark::State& state) {
    const Eigen::VectorXd q = walkingPose(), qd = randomVector(18, 2.0, 3),
                          qdd = randomVector(18, 10.0, 4);
    const int foot = model().linkIndex("left_foot");
    Eigen::VectorXd tau(18);
    for (auto _ : state) {
        model().inverseDynamics(foot, q, qd, qdd, Eigen::Vector3d(0, 0, -9.81), tau);
        benchmark::DoNotOptimize(tau.data());
    }
}
BENCHMARK(BM_InverseDynamicsFootRoot)->Unit(benchmark::kMicrosecond);

void BM_FeedForwardTorquesDoubleSupport(benchmark::State& state) {
    const FeedForwardTorques ff(model());
    const Eigen::VectorXd q = walkingPose(), qd = randomVector(18, 2.0, 3),
                          qdd = randomVector(18, 10.0, 4);
    const Eigen::Vector2d c(0.4, 0.6);
    Eigen::VectorXd tau(18);
    for (auto _ : state) {
        ff.compute(q, qd, qdd, c, tau);
        benchmark::DoNotOptimize(tau.data());
    }
}
BENCHMARK(BM_FeedForwardTorquesDoubleSupport)->Unit(benchmark::kMicrosecond);

void BM_MassMatrixFromRnea(benchmark::State& state) {
    const Eigen::VectorXd q = walkingPose();
    for (auto _ : state) benchmark::DoNotOptimize(model().massMatrix(model().rootLink(), q));
}
BENCHMARK(BM_MassMatrixFromRnea)->Unit(benchmark::kMicrosecond);

void BM_LoadUrdf(benchmark::State& state) {
    const std::string path = std::string(STRIDE_SOURCE_DIR) + "/config/robots/kid/robot.urdf";
    if (!std::filesystem::exists(path)) {
        state.SkipWithError("kid URDF missing");
        return;
    }
    for (auto _ : state) benchmark::DoNotOptimize(RobotModel::fromUrdfFile(path, kidJointOrder()));
}
BENCHMARK(BM_LoadUrdf)->Unit(benchmark::kMicrosecond);

}  // namespace
