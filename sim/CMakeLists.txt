# stride_sim: the simulator core (Bullet world, URDF -> btMultiBody, servo / IMU / contact / push /
# terrain models). Pure C++ library: the LCM adapter is processes/sim.
# Bullet is linked privately: its BT_USE_DOUBLE_PRECISION define must not leak into users, and the
# public headers need only Eigen.
file(GLOB _sim_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(stride_sim STATIC ${_sim_srcs})
target_include_directories(stride_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stride_sim
  PUBLIC Eigen3::Eigen stride_common stride_actuation stride_robot
  PRIVATE stride_math stride_model
  PRIVATE PkgConfig::BULLET PkgConfig::URDFDOM)
set_target_properties(stride_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)
