#pragma once
// sim as a hostable process (stride::node::Process, and in lockstep the node::ClockMaster): the
// Bullet simulator below the servo bus. See sim_process.cpp.

#include <cstdint>
#include <string>

#include "stride/common/lockstep_barrier.hpp"
#include "stride/node/process.hpp"
#include "stride/sim/world.hpp"

namespace stride::processes {

// The simulator's own command-line options.
struct SimCommandLine {
    uint64_t seed = 1;        // IMU noise seed
    double max_time_s = 0.0;  // > 0: end the run after this much simulated time
};
void addSimOptions(CLI::App& app, SimCommandLine& cl);

// sim's section (besides lockstep.participants and initial_state): rates, the lockstep barrier,
// the ground contact. Defaults that belong to a library are its structs' member initializers.
struct SimLockstepParams {
    double startup_timeout_s = 30.0;
    double resend_after_s = common::LockstepParams{}.resend_after_s;
    double drop_after_s = common::LockstepParams{}.drop_after_s;
    double max_real_time_factor = 0.0;
    template <class V>
    void describe(V& v) {
        v.param("startup_timeout_s", startup_timeout_s, {0.0, 600.0}, "s",
                "wait this long for every participant's hello");
        v.param("resend_after_s", resend_after_s, {0.001, 10.0}, "s",
                "re-send SIM_CLOCK if a participant has not answered");
        v.param("drop_after_s", drop_after_s, {0.01, 600.0}, "s",
                "then stop waiting for it (reported)");
        v.param("max_real_time_factor", max_real_time_factor, {0.0, 100.0}, "",
                "> 0: simulated time at most this x the wall clock; 0: as fast as the group runs");
    }
};

struct SimSoftGroundParams {
    double stiffness_n_m = sim::ContactParams{}.soft_stiffness_n_m;
    double damping_n_s_m = sim::ContactParams{}.soft_damping_n_s_m;
    template <class V>
    void describe(V& v) {
        v.param("stiffness_n_m", stiffness_n_m, {1e2, 1e8}, "N/m",
                "soft ground, per contact point: normal force = k * penetration + c * its rate");
        v.param("damping_n_s_m", damping_n_s_m, {0.0, 1e6}, "N s/m",
                "soft ground, per contact point: c");
    }
};

struct SimContactParams {
    double ground_friction = sim::ContactParams{}.ground_friction;
    double restitution = sim::ContactParams{}.restitution;
    sim::GroundModel ground_model = sim::ContactParams{}.ground_model;
    SimSoftGroundParams soft;
    template <class V>
    void describe(V& v) {
        v.param("ground_friction", ground_friction, {0.0, 10.0}, "",
                "ground friction (Bullet multiplies the ground's and the link's)");
        v.param("restitution", restitution, {0.0, 1.0}, "", "ground restitution");
        v.choice("ground_model", ground_model,
                 {{"rigid", sim::GroundModel::kRigid}, {"soft", sim::GroundModel::kSoft}},
                 "at start-up (a scenario's ground event switches it)");
        v.section("soft", soft);  // steering paper §6.3
    }
};

// Bullet's solver for the robot's rigid contacts (sim::SolverParams; the adult robot's overlay
// sets them, config/overlays/adult.yaml).
struct SimSolverParams {
    int substeps = sim::SolverParams{}.substeps;
    int iterations = sim::SolverParams{}.solver_iterations;
    double contact_erp = sim::SolverParams{}.contact_erp;
    template <class V>
    void describe(V& v) {
        v.param("substeps", substeps, {1, 100}, "",
                "Bullet steps per physics step, the servo efforts re-evaluated before each");
        v.param("iterations", iterations, {1, 10000}, "",
                "sequential-impulse iterations per Bullet step");
        v.param("contact_erp", contact_erp, {0.0, 1.0}, "",
                "share of a contact's penetration removed per Bullet step (as a velocity)");
    }
};

struct SimProcessParams {
    double physics_rate_hz = 1000.0;
    double sensor_rate_hz = 1000.0;
    double truth_rate_hz = 1000.0;
    SimLockstepParams lockstep;
    SimContactParams contact;
    SimSolverParams solver;
    template <class V>
    void describe(V& v) {
        v.param("physics_rate_hz", physics_rate_hz, {100.0, 10000.0}, "Hz", "Bullet fixed step");
        v.param("sensor_rate_hz", sensor_rate_hz, {1.0, 10000.0}, "Hz", "SERVO_STATE and IMU");
        v.param("truth_rate_hz", truth_rate_hz, {1.0, 10000.0}, "Hz", "SIM_TRUTH");
        v.section("lockstep", lockstep);
        v.section("contact", contact);
        v.section("solver", solver);
    }
};

// Loads and checks sim's configuration and the robot; the factory builds the simulator.
node::ProcessSpec simSpec(const node::ProcessArgs& args, const SimCommandLine& cl);

}  // namespace stride::processes
