# Off-line generator of the steering paper's periodic reference gait h^d(θ), ZMP^d(θ) (§3): a
# nonlinear program over Bézier coefficients solved with IPOPT on the libs/model / libs/hzd model
# that the controller runs. Output: config/robots/<robot>/reference_gait.txt.
find_package(CLI11 REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
get_target_property(_ipopt_inc PkgConfig::IPOPT INTERFACE_INCLUDE_DIRECTORIES)
set_target_properties(PkgConfig::IPOPT PROPERTIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${_ipopt_inc}")
add_library(stride_hzd_reference_core STATIC src/gait_nlp.cpp src/initial_guess.cpp)
target_include_directories(stride_hzd_reference_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(stride_hzd_reference_core PUBLIC stride_hzd PkgConfig::IPOPT)
add_executable(stride-hzd-reference src/main.cpp)
target_link_libraries(stride-hzd-reference PRIVATE stride_hzd_reference_core CLI11::CLI11)
