#pragma once
// What the timed IMU calibrations of the fused-angle paper §IV (gyro scale, IMU offset) share: the
// run that a start() opens for a duration and the accepted samples' dt advance, and the
// std::invalid_argument of a bad parameter.

#include <string>

namespace stride::estimation {

class TimedWindow {
  public:
    void start(double duration_s) {
        active_ = true;
        duration_s_ = duration_s;
        elapsed_s_ = 0.0;
    }
    void cancel() { active_ = false; }
    bool active() const { return active_; }
    double elapsedS() const { return elapsed_s_; }
    /// Adds an accepted sample's dt; true once the duration has elapsed.
    bool advance(double dt_s) {
        elapsed_s_ += dt_s;
        return elapsed_s_ + 1e-9 >= duration_s_;
    }
    /// Closes the run; false if none was open (the caller's result is then invalid).
    bool close() {
        const bool was = active_;
        active_ = false;
        return was;
    }

  private:
    bool active_ = false;
    double duration_s_ = 0.0;
    double elapsed_s_ = 0.0;
};

/// Throws std::invalid_argument("<where>.<field> = <v>: <what>").
[[noreturn]] void throwInvalidArgument(const std::string& where, const char* field, double v,
                                       const char* what);

}  // namespace stride::estimation
