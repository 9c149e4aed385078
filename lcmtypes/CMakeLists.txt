# Generates C++ headers (header-only target stride_lcmtypes) and a Java jar (stride-lcmtypes.jar,
# for lcm-spy and lcm-logplayer-gui) from every .lcm file here.
file(GLOB STRIDE_LCM_FILES ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
list(SORT STRIDE_LCM_FILES)
set(_cpp_dir ${CMAKE_CURRENT_BINARY_DIR}/cpp)
set(_java_dir ${CMAKE_CURRENT_BINARY_DIR}/java)
set(_hpp_files)
set(_java_files)
foreach(_f ${STRIDE_LCM_FILES})
  get_filename_component(_n ${_f} NAME_WE)
  list(APPEND _hpp_files ${_cpp_dir}/stride/${_n}.hpp)
  list(APPEND _java_files ${_java_dir}/stride/${_n}.java)
endforeach()

# c++11 mode: c++98 mode emits in-class non-int constants that do not compile.
add_custom_command(
  OUTPUT ${_hpp_files}
  COMMAND lcm-gen -x --cpp-std c++11 --cpp-hpath ${_cpp_dir} ${STRIDE_LCM_FILES}
  DEPENDS ${STRIDE_LCM_FILES}
  COMMENT "lcm-gen C++ stride types")
add_custom_target(stride_lcmtypes_gen DEPENDS ${_hpp_files})
add_library(stride_lcmtypes INTERFACE)
add_dependencies(stride_lcmtypes stride_lcmtypes_gen)
target_include_directories(stride_lcmtypes SYSTEM INTERFACE ${_cpp_dir})
target_link_libraries(stride_lcmtypes INTERFACE PkgConfig::LCM)
# LCM 1.3.1's lcm_coretypes.h decodes doubles through an int64_t pointer (type punning): at -O2
# GCC may then return the field's old value. Every user of the generated code needs this flag.
target_compile_options(stride_lcmtypes INTERFACE -fno-strict-aliasing)

set(STRIDE_LCM_JAR ${CMAKE_BINARY_DIR}/stride-lcmtypes.jar CACHE INTERNAL "")
if(Java_FOUND)
  add_custom_command(
    OUTPUT ${STRIDE_LCM_JAR}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${_java_dir}
    COMMAND lcm-gen -j --jpath ${_java_dir} ${STRIDE_LCM_FILES}
    COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -cp /usr/share/java/lcm.jar -d ${_java_dir}/classes ${_java_files}
    COMMAND ${Java_JAR_EXECUTABLE} cf ${STRIDE_LCM_JAR} -C ${_java_dir}/classes .
    DEPENDS ${STRIDE_LCM_FILES}
    COMMENT "lcm-gen Java stride types -> stride-lcmtypes.jar")
  add_custom_target(stride_lcmtypes_jar ALL DEPENDS ${STRIDE_LCM_JAR})
endif()

# The .lcm sources are installed beside the build for tools that decode any stride message
# (spy, log export) from the schema.
set(STRIDE_LCM_SCHEMA_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "")

# stride_lcmtypes_checked: the .lcm texts built into a source file (regenerated when a .lcm file
# changes), parsed once at run time into the structural checker every decoder runs first.
set(_embed_cpp ${CMAKE_CURRENT_BINARY_DIR}/checked/lcm_sources.cpp)
add_custom_command(
  OUTPUT ${_embed_cpp}
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${_embed_cpp} -P
          ${CMAKE_CURRENT_SOURCE_DIR}/checked/embed_sources.cmake
  DEPENDS ${STRIDE_LCM_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/checked/embed_sources.cmake
  COMMENT "embed lcmtypes/*.lcm for the structural checker")
add_library(stride_lcmtypes_checked STATIC ${CMAKE_CURRENT_SOURCE_DIR}/checked/checked.cpp
                                           ${_embed_cpp})
target_include_directories(stride_lcmtypes_checked PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/checked/include)
target_link_libraries(stride_lcmtypes_checked PUBLIC stride_lcmtypes stride_lcmschema)
set_target_properties(stride_lcmtypes_checked PROPERTIES POSITION_INDEPENDENT_CODE ON)
