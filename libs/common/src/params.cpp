#include "stride/common/params.hpp"

#include <charconv>

namespace stride::common::detail {

// The shortest text that reads back as the same double.
std::string ParamLister::num(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

}  // namespace stride::common::detail
