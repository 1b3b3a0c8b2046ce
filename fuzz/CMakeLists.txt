# libFuzzer targets (configure with clang and -DVEDO_FUZZ=ON): the scenario
# reader, the body-file reader and the restart reader, under ASan and UBSan.
# Seed corpora: fuzz/corpus/<target>/; fuzz/run.sh runs each for N inputs.
foreach(target scenario bodyfile restart)
  add_executable(fuzz-${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz-${target} PRIVATE vedo-host)
  target_link_options(fuzz-${target} PRIVATE -fsanitize=fuzzer)
  target_compile_options(fuzz-${target} PRIVATE -fsanitize=fuzzer ${VEDO_WARNINGS})
  target_compile_definitions(fuzz-${target} PRIVATE
    VEDO_BINARY_DIR="${PROJECT_BINARY_DIR}" VEDO_SIM="$<TARGET_FILE:vedo-sim>")
  add_dependencies(fuzz-${target} spheres walls contact-laws polyhedra)
endforeach()
add_dependencies(fuzz-restart vedo-sim)
