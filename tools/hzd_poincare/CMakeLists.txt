# The steering paper's restricted Poincaré map on the rigid model (§5–6.1): fixed point, A^z and
# its eigenvalues, the step-size study, the M1 sweep of Fig. 5 (table + gnuplot plot), the yaw
# steering design of §7.2 (A^e, F, K, eig(A^e − F K)).
find_package(CLI11 REQUIRED)
add_executable(stride-hzd-poincare src/main.cpp)
target_link_libraries(stride-hzd-poincare PRIVATE stride_hzd CLI11::CLI11)
target_compile_definitions(stride-hzd-poincare PRIVATE STRIDE_SOURCE_DIR="${STRIDE_SOURCE_DIR}")
