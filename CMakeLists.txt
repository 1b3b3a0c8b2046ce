cmake_minimum_required(VERSION 3.20)
project(vedo VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(VEDO_BUILD_TESTS "Build the Catch2 test suite" ON)
option(VEDO_NATIVE "Optimise for this machine's CPU (-march=native)" OFF)
option(VEDO_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(VEDO_FUZZ "Build the libFuzzer targets in fuzz/ (clang; implies VEDO_SANITIZE)" OFF)
if(VEDO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VEDO_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(VEDO_SANITIZE ON)
endif()
set(VEDO_PYTHON AUTO CACHE STRING "Build the vedo Python module: AUTO (if pybind11, Python headers and NumPy are found), ON, OFF")
set_property(CACHE VEDO_PYTHON PROPERTY STRINGS AUTO ON OFF)

include(GNUInstallDirs)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(VEDO_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/lib/vedo/plugins)
set(VEDO_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/vedo/plugins)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(yaml-cpp REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(OpenMP REQUIRED COMPONENTS CXX)

# Warnings are errors in the project's own code.
set(VEDO_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Werror)
# Vectorisable hot loops (the contact laws' `omp simd` batches): no code here
# reads errno after a math call or enables floating-point traps, so square
# roots need no error branch and a selected-away lane may divide by zero.
# -fopenmp-simd honours `omp simd` without the OpenMP runtime.
set(VEDO_OPT_FLAGS -fno-math-errno -fno-trapping-math -fopenmp-simd)
if(VEDO_NATIVE)
  # With AVX-512, GCC 12 reports Eigen's use of its own intrinsics
  # (avx512fintrin.h) as maybe-uninitialized: a false positive in the
  # compiler's headers, silenced for native builds only.
  list(APPEND VEDO_OPT_FLAGS -march=native -Wno-maybe-uninitialized)
endif()
# __FILE__ in any header the code expands (HDF5's, Boost's, ours) names the
# file relative to the tree: an installed binary names no build or source path.
add_compile_options(-fmacro-prefix-map=${PROJECT_SOURCE_DIR}/=
  -fmacro-prefix-map=${PROJECT_BINARY_DIR}/=)
if(VEDO_SANITIZE)
  # GCC 12's flow analysis gives false maybe-uninitialized reports on
  # libstdc++'s own std::function/std::regex once ASan instruments them.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()
if(VEDO_FUZZ)
  # Coverage for libFuzzer in every library the targets reach, plugins too.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(cmake/VedoPlugin.cmake)

if(VEDO_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2 REQUIRED)
  include(Catch)
  # Catch2's main is the slowest file to compile: built once for all tests.
  add_library(vedo-catch-main STATIC ${PROJECT_SOURCE_DIR}/tests/support/main.cpp)
  target_link_libraries(vedo-catch-main PUBLIC Catch2::Catch2)
endif()

# vedo_plugin_tests(<plugin>): the plugin's tests/*.cpp as one Catch2
# executable linked to the plugin's classes (<plugin>-impl) and the host library.
function(vedo_plugin_tests name)
  if(NOT VEDO_BUILD_TESTS)
    return()
  endif()
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
  if(NOT _src)
    return()
  endif()
  add_executable(test-plugin-${name} ${_src})
  target_link_libraries(test-plugin-${name} PRIVATE ${name}-impl vedo-host vedo-catch-main)
  target_include_directories(test-plugin-${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_options(test-plugin-${name} PRIVATE ${VEDO_WARNINGS})
  target_compile_definitions(test-plugin-${name} PRIVATE
    VEDO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VEDO_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_dependencies(test-plugin-${name} ${name})
  catch_discover_tests(test-plugin-${name} TEST_PREFIX "plugin ${name}: " PROPERTIES TIMEOUT 3600)
endfunction()

add_subdirectory(sdk)
add_subdirectory(host)
add_subdirectory(plugins)
# The Python module (python/). Not with sanitizers: an interpreter built
# without them cannot load a sanitized module.
if(NOT VEDO_PYTHON STREQUAL "OFF" AND NOT VEDO_SANITIZE)
  add_subdirectory(python)
endif()
if(VEDO_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(VEDO_FUZZ)
  add_subdirectory(fuzz)
endif()

# Tools (Python 3 with h5py and matplotlib), scenarios, docs, and the .deb.
include(cmake/Package.cmake)
