#pragma once
// Lockstep clock integrity, the process side: a SIM_CLOCK is accepted only as the next step of
// the simulator the process follows (same session, same step size, step + 1 or at most
// max_gap_us further when datagrams were lost, utime = step x step size) or as a re-send of the
// current one. Anything else (a forged or corrupted clock, a
// second simulator) is refused with a reason and does not move the process's time.
//
// The first consistent clock seen is followed. If that was not the live simulator (a forged
// clock arrived first), the live one shows up as a run of consecutive steps of another stream:
// after `resync_after_steps` of them the filter follows that stream instead (reported as a
// resync, so the caller can restart its schedule).

#include <cstdint>

namespace stride::common {

struct SimClockFilterParams {
    // Consecutive steps of another consistent clock stream before it is followed instead. A
    // forged single message never makes a run; a live simulator makes one every step.
    int resync_after_steps = 5;
    // A forward gap in the followed stream accepted as lost datagrams, us: the simulator never
    // runs more than one of a participant's periods ahead of its last answer, so a participant
    // sets its period here (0: only the very next step).
    int64_t max_gap_us = 0;
};

class SimClockFilter {
  public:
    struct Input {
        int64_t utime = 0;    // simulated time of the step, us
        int64_t step = 0;     // step counter
        int64_t step_us = 0;  // simulator step size, us
        int64_t session = 0;  // the simulator's id for this run (its sender identity)
    };
    enum class Status {
        Advance,       // the next step (or a few on, datagrams lost): time moved on
        Repeat,        // the current step sent again (the simulator waits for an answer)
        Resync,        // now following another stream (time may have moved either way)
        Inconsistent,  // utime != step x step_us, or negative / zero fields: refused
        NotNext,       // the followed simulator, but not its next step: refused
        Foreign,       // another session or step size: refused
    };
    struct Output {
        Status status = Status::Inconsistent;
        bool accepted() const {
            return status == Status::Advance || status == Status::Repeat ||
                   status == Status::Resync;
        }
    };

    explicit SimClockFilter(SimClockFilterParams p = {}) : params_(p) {}

    Output step(const Input& in);

    bool locked() const { return locked_; }
    int64_t timeUs() const { return cur_.utime; }
    int64_t stepUs() const { return cur_.step_us; }

    // Counter suffix of a refusal ("inconsistent", "not_next", "foreign"); "" when accepted.
    static const char* reason(Status s);

  private:
    static bool consistent(const Input& in);
    SimClockFilterParams params_;
    bool locked_ = false;
    Input cur_{};
    bool have_candidate_ = false;
    Input cand_{};
    int cand_run_ = 0;
};

}  // namespace stride::common
