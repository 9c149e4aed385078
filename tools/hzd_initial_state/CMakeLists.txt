# The simulator's start in motion on the reference gait (sim.initial_state overlays,
# config/overlays/adult_walk_start.yaml, adult_s9_start.yaml) from the robot's reference_gait.txt.
find_package(CLI11 REQUIRED)
add_executable(stride-hzd-initial-state src/main.cpp)
target_link_libraries(stride-hzd-initial-state PRIVATE stride_hzd CLI11::CLI11)
