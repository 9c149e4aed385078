#include "stride/estimation/timed_calibration.hpp"

#include <stdexcept>

namespace stride::estimation {

void throwInvalidArgument(const std::string& where, const char* field, double v, const char* what) {
    throw std::invalid_argument(where + "." + field + " = " + std::to_string(v) + ": " + what);
}

}  // namespace stride::estimation
