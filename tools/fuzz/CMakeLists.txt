add_executable(stride-fuzz main.cpp mutator.cpp)
target_link_libraries(stride-fuzz PRIVATE stride_lcmtypes stride_lcmtypes_checked stride_model PkgConfig::LCM)
target_include_directories(stride-fuzz PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
