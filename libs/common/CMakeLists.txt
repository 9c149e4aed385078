# Process-independent building blocks: configuration, loop timing statistics, counters.
# Pure C++ (yaml-cpp for configuration); no LCM, no clock reads.
stride_add_library(NAME common DEPS yaml-cpp)
