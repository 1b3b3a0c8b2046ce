# One executable per layer; every TEST_CASE is its own ctest entry.
function(vedo_test_exe name)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT _src)
    return()
  endif()
  add_executable(test-${name} ${_src} ${CMAKE_CURRENT_SOURCE_DIR}/support/main.cpp)
  target_link_libraries(test-${name} PRIVATE vedo-host Catch2::Catch2 ${ARGN})
  target_include_directories(test-${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_options(test-${name} PRIVATE ${VEDO_WARNINGS})
  target_compile_definitions(test-${name} PRIVATE
    VEDO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VEDO_BINARY_DIR="${PROJECT_BINARY_DIR}"
    VEDO_SIM="$<TARGET_FILE:vedo-sim>")
  catch_discover_tests(test-${name} TEST_PREFIX "${name}: " PROPERTIES TIMEOUT 600)
endfunction()

vedo_test_exe(unit)
vedo_test_exe(host)
vedo_test_exe(scenario)
