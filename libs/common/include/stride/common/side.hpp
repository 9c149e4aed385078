// The one encoding of a body side (support foot, stance leg, swing leg) for every library and
// process, and its wire form: the int8 SIDE_LEFT = 0 / SIDE_RIGHT = 1 constants of the .lcm
// types that carry a side (est_state_t, step_plan_t, gait_state_t, hzd_state_t).
#pragma once

#include <cstddef>
#include <cstdint>

namespace stride::common {

/// Left/right. The values are the wire values; do not reorder.
enum class Side : std::uint8_t { kLeft = 0, kRight = 1 };

constexpr Side opposite(Side s) {
    return s == Side::kLeft ? Side::kRight : Side::kLeft;
}

constexpr const char* name(Side s) {
    return s == Side::kLeft ? "left" : "right";
}

/// Index 0 (left) / 1 (right) into per-side arrays.
constexpr std::size_t index(Side s) {
    return static_cast<std::size_t>(s);
}

/// The int8 written into an LCM side field (SIDE_LEFT = 0, SIDE_RIGHT = 1).
constexpr std::int8_t toWire(Side s) {
    return static_cast<std::int8_t>(s);
}

/// Result of reading a side from the wire: `ok` false with a reason for any other value.
struct SideFromWire {
    bool ok = false;
    Side side = Side::kLeft;  ///< valid only if ok
    const char* reason = "";  ///< "" if ok, else why the value was rejected
};

/// Reads an LCM side field; only SIDE_LEFT (0) and SIDE_RIGHT (1) are accepted.
constexpr SideFromWire fromWire(std::int8_t v) {
    if (v == 0) return {true, Side::kLeft, ""};
    if (v == 1) return {true, Side::kRight, ""};
    return {false, Side::kLeft, "side is neither SIDE_LEFT (0) nor SIDE_RIGHT (1)"};
}

}  // namespace stride::common
