# One executable per layer; every TEST_CASE is its own ctest entry.
# Timeouts (3600 s) are only a guard against a hang: the longest test takes
# about a minute of CPU, so a loaded machine (a co-runner on every core) can
# not reach them; no test asserts on wall-clock time.
function(vedo_test_exe name)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT _src)
    return()
  endif()
  add_executable(test-${name} ${_src})
  target_link_libraries(test-${name} PRIVATE vedo-host vedo-catch-main ${ARGN})
  target_include_directories(test-${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_options(test-${name} PRIVATE ${VEDO_WARNINGS})
  target_compile_definitions(test-${name} PRIVATE
    VEDO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VEDO_BINARY_DIR="${PROJECT_BINARY_DIR}"
    VEDO_SIM="$<TARGET_FILE:vedo-sim>")
  catch_discover_tests(test-${name} TEST_PREFIX "${name}: " PROPERTIES TIMEOUT 3600)
endfunction()

vedo_test_exe(unit OpenMP::OpenMP_CXX)
vedo_test_exe(host)
vedo_test_exe(scenario OpenMP::OpenMP_CXX)

# Fault plugins, the command line and the installed SDK (tests/faults,
# tests/cli, tests/out-of-tree).
add_subdirectory(faults)
add_subdirectory(cli)
# tests/out-of-tree is a standalone project built against the installed SDK,
# not part of this build; run.sh installs, builds it and runs it.
add_test(NAME out-of-tree COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/out-of-tree/run.sh ${PROJECT_BINARY_DIR})
set_tests_properties(out-of-tree PROPERTIES TIMEOUT 3600)

# The sanitizer pass is not a test here: a whole second build inside one
# ctest entry hit its timeout on a loaded machine. .ci/run configures a
# second tree with -DVEDO_SANITIZE=ON (and the fuzz targets) and runs its ctest.

# vedo-plot draws snapshots, contours and series from a real result file.
add_test(NAME vedo-plot COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plot/test_vedo_plot.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(vedo-plot PROPERTIES TIMEOUT 3600 SKIP_RETURN_CODE 77)

# A tiny run of the benchmark comparison (the peers are skipped if absent).
add_test(NAME bench-smoke COMMAND ${PROJECT_SOURCE_DIR}/bench/smoke.sh $<TARGET_FILE:vedo-sim>)
set_tests_properties(bench-smoke PROPERTIES TIMEOUT 3600)

# The .deb: built, extracted into a scratch prefix, the quick start run from
# there with the build and source trees out of reach.
add_test(NAME package COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/test_package.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(package PROPERTIES TIMEOUT 3600 SKIP_RETURN_CODE 77 RUN_SERIAL ON)

# Every shipped scenario, a few steps of it, opened with ParaView's pvpython
# (skipped without ParaView).
add_test(NAME paraview-scenarios COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/host/paraview_scenarios.py ${PROJECT_SOURCE_DIR} $<TARGET_FILE:vedo-sim>)
set_tests_properties(paraview-scenarios PROPERTIES TIMEOUT 3600 SKIP_RETURN_CODE 77)
# vedo-sim view in headless Chromium (skipped without it; .ci/run installs it).
add_test(NAME view-chromium COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/host/view_chromium.py ${PROJECT_SOURCE_DIR} $<TARGET_FILE:vedo-sim>)
set_tests_properties(view-chromium PROPERTIES TIMEOUT 3600 SKIP_RETURN_CODE 77)
