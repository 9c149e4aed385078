cmake_minimum_required(VERSION 3.22)
project(stride VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(STRIDE_WERROR "Treat compiler warnings as errors" ON)
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow=local -Wno-psabi)
if(STRIDE_WERROR)
  add_compile_options(-Werror)
endif()

# AddressSanitizer + UBSan build (`tools/stride sanitize` builds build-asan/ with it and runs the
# tests labelled `sanitize`): every over-read, overflow or undefined behaviour aborts.
option(STRIDE_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(STRIDE_SANITIZE)
  # vptr off: LCM 1.3's own C++ wrapper (lcm-cpp-impl.hpp:108, LCMMHUntypedSubscription::cb_func)
  # fails UBSan's vptr check on every message, in code that is not ours.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  # GCC 12 reports false -Wmaybe-uninitialized inside <regex> (std::function in _State) when the
  # sanitizers instrument it at -O1; the sanitizers themselves check such reads at run time.
  add_compile_options(-Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
# Double precision Bullet: BulletConfig.cmake has relative paths and the FindBullet module is
# single precision, so pkg-config is the only correct way.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
find_package(Java COMPONENTS Development)

# Third-party headers are not ours to fix: keep their warnings out of -Werror.
foreach(tgt PkgConfig::LCM PkgConfig::BULLET PkgConfig::URDFDOM Eigen3::Eigen)
  get_target_property(_inc ${tgt} INTERFACE_INCLUDE_DIRECTORIES)
  if(_inc)
    set_target_properties(${tgt} PROPERTIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${_inc}")
  endif()
endforeach()

enable_testing()
set(STRIDE_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(StrideHelpers)

# Every library, process, tool and test folder that has a CMakeLists.txt is part of the build.
add_subdirectory(lcmtypes)
# Developer convenience: -DSTRIDE_SKIP_DIRS="tools/spy;tests/unit/tools" leaves folders out.
set(STRIDE_SKIP_DIRS "" CACHE STRING "folders (relative to the source root) left out of the build")
macro(stride_add_subdirs parent)
  file(GLOB _dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/${parent}/*)
  list(SORT _dirs)
  foreach(_d ${_dirs})
    file(RELATIVE_PATH _rel ${CMAKE_CURRENT_SOURCE_DIR} ${_d})
    if(IS_DIRECTORY ${_d} AND EXISTS ${_d}/CMakeLists.txt AND NOT _rel IN_LIST STRIDE_SKIP_DIRS)
      add_subdirectory(${_d})
    endif()
  endforeach()
endmacro()
stride_add_subdirs(libs)
stride_add_subdirs(processes)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sim/CMakeLists.txt)
  add_subdirectory(sim)
endif()
stride_add_subdirs(tools)
stride_add_subdirs(tests/unit)
stride_add_subdirs(tests/bench)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/integration/CMakeLists.txt)
  add_subdirectory(tests/integration)
endif()
