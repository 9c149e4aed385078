#include "stride/common/sim_clock_filter.hpp"

#include <limits>

namespace stride::common {

bool SimClockFilter::consistent(const Input& in) {
    if (in.utime < 0 || in.step < 0 || in.step_us <= 0 || in.session == 0) return false;
    if (in.step > std::numeric_limits<int64_t>::max() / in.step_us) return false;
    return in.utime == in.step * in.step_us;
}

SimClockFilter::Output SimClockFilter::step(const Input& in) {
    if (!consistent(in)) return {Status::Inconsistent};
    if (!locked_) {
        locked_ = true;
        cur_ = in;
        return {Status::Advance};
    }
    Status status = Status::Foreign;
    if (in.session == cur_.session && in.step_us == cur_.step_us) {
        const bool within_gap =
            in.step > cur_.step && (in.step - cur_.step - 1) * in.step_us <= params_.max_gap_us;
        if (within_gap) {
            cur_ = in;
            have_candidate_ = false;
            return {Status::Advance};
        }
        if (in.step == cur_.step) return {Status::Repeat};
        status = Status::NotNext;
    }
    // A refused but consistent clock: is another stream running?
    if (have_candidate_ && in.session == cand_.session && in.step_us == cand_.step_us &&
        in.step == cand_.step + 1) {
        ++cand_run_;
    } else if (!(have_candidate_ && in.session == cand_.session && in.step == cand_.step)) {
        cand_run_ = 1;
    }
    have_candidate_ = true;
    cand_ = in;
    if (cand_run_ >= params_.resync_after_steps) {
        cur_ = in;
        have_candidate_ = false;
        return {Status::Resync};
    }
    return {status};
}

const char* SimClockFilter::reason(Status s) {
    switch (s) {
        case Status::Advance:
        case Status::Repeat:
        case Status::Resync:
            return "";
        case Status::Inconsistent:
            return "inconsistent";
        case Status::NotNext:
            return "not_next";
        case Status::Foreign:
            return "foreign";
    }
    return "";
}

}  // namespace stride::common
