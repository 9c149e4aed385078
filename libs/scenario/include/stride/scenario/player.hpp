#pragma once
// The scenario player: plays a Script on the group's clock. Each step() is one tick of the
// scenario process: the events due by then (in script order), the walk command in force, and
// whether the run is over (duration_s reached, or end_after_fall_s after the first fall).

#include <cstdint>
#include <vector>

#include "stride/scenario/script.hpp"

namespace stride::scenario {

class Player {
  public:
    struct Input {
        int64_t now_us = 0;   ///< the group's clock; the first step's time is the script's t = 0
        bool fallen = false;  ///< the robot is down (only used with end_after_fall_s >= 0)
    };
    struct Output {
        int64_t t_us = 0;              ///< time since the script started
        std::vector<Event> due;        ///< events whose time has come this step, in script order
        WalkEvent walk{false};         ///< the walk command in force (walk = false: standing)
        bool fall_noticed = false;     ///< this step is the first one with `fallen`
        bool done = false;             ///< the run should end now
        bool done_after_fall = false;  ///< ... because of the fall
    };

    explicit Player(Script script);

    const Output& step(const Input& in);
    const Script& script() const { return script_; }

  private:
    Script script_;
    Output out_;
    int64_t start_us_ = -1;
    int64_t fall_t_us_ = -1;
    std::size_t next_ = 0;
};

}  // namespace stride::scenario
