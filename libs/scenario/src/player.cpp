#include "stride/scenario/player.hpp"

#include <cmath>
#include <utility>

namespace stride::scenario {

Player::Player(Script script) : script_(std::move(script)) {}

const Player::Output& Player::step(const Input& in) {
    if (start_us_ < 0) start_us_ = in.now_us;
    out_.t_us = in.now_us - start_us_;
    out_.due.clear();
    for (const auto& events = script_.events;
         next_ < events.size() && events[next_].t_us <= out_.t_us; ++next_) {
        const Event& e = events[next_];
        out_.due.push_back(e);
        if (e.kind == Event::Kind::kWalk) out_.walk = e.walk;
    }
    const ScriptParams& p = script_.params;
    const bool duration_over =
        p.duration_s != 0.0 && out_.t_us >= static_cast<int64_t>(p.duration_s * 1e6);
    out_.fall_noticed = p.end_after_fall_s >= 0.0 && in.fallen && fall_t_us_ < 0;
    if (out_.fall_noticed) fall_t_us_ = out_.t_us;
    out_.done_after_fall =
        fall_t_us_ >= 0 && out_.t_us >= fall_t_us_ + static_cast<int64_t>(p.end_after_fall_s * 1e6);
    out_.done = duration_over || out_.done_after_fall;
    return out_;
}

}  // namespace stride::scenario
