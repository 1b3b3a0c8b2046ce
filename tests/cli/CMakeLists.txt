# vedo-sim's command line, run as a child process: messages and exit codes.
add_executable(test-cli test_cli.cpp test_stability.cpp)
target_link_libraries(test-cli PRIVATE HDF5::HDF5 vedo-catch-main)
target_compile_options(test-cli PRIVATE ${VEDO_WARNINGS})
target_compile_definitions(test-cli PRIVATE VEDO_SIM="$<TARGET_FILE:vedo-sim>")
add_dependencies(test-cli vedo-sim spheres walls contact-laws)
catch_discover_tests(test-cli TEST_PREFIX "cli: " PROPERTIES TIMEOUT 300)
