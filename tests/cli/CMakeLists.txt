# vedo-sim's command line, run as a child process: messages and exit codes.
file(GLOB _cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test-cli ${_cli_tests})
target_link_libraries(test-cli PRIVATE HDF5::HDF5 vedo-catch-main)
target_compile_options(test-cli PRIVATE ${VEDO_WARNINGS})
target_compile_definitions(test-cli PRIVATE VEDO_SIM="$<TARGET_FILE:vedo-sim>")
add_dependencies(test-cli vedo-sim spheres walls contact-laws)
catch_discover_tests(test-cli TEST_PREFIX "cli: " PROPERTIES TIMEOUT 3600)

# Hostile and absurd scenarios and data files (issue 17).
add_executable(test-hostile-input test_hostile_input.cpp)
target_link_libraries(test-hostile-input PRIVATE HDF5::HDF5 vedo-catch-main)
target_compile_options(test-hostile-input PRIVATE ${VEDO_WARNINGS})
target_compile_definitions(test-hostile-input PRIVATE VEDO_SIM="$<TARGET_FILE:vedo-sim>")
add_dependencies(test-hostile-input vedo-sim spheres walls contact-laws polyhedra)
catch_discover_tests(test-hostile-input TEST_PREFIX "hostile: " PROPERTIES TIMEOUT 3600)
