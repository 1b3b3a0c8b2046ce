# contact-laws: the interaction mechanisms (the paper's ISxxx classes) as
# ImpactSolvers registered by name.
vedo_add_plugin(contact-laws ENTRY src/Plugin.cpp
  SOURCES
    src/Registration.cpp
    src/SpringDashpotFriction.cpp
    src/HertzMindlin.cpp
    src/OneWaySpring.cpp
    src/TwoWaySpring.cpp
    src/ParallelBond.cpp)
vedo_plugin_tests(contact-laws)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # Under the sanitizers clang leaves the Hertz batch's `omp simd` loop scalar
  # and says so as a warning (-Wpass-failed): a missed optimisation, not a fault.
  set_source_files_properties(src/HertzMindlin.cpp PROPERTIES COMPILE_OPTIONS -Wno-pass-failed)
endif()
