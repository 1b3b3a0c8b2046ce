# Spheres: the "sphere" shape and the sphere-sphere contact detector.
vedo_add_plugin(spheres ENTRY src/Plugin.cpp
  SOURCES src/Sphere.cpp src/SphereSphereDetector.cpp src/Registration.cpp)
vedo_plugin_tests(spheres)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # Under the sanitizers clang leaves the batched `omp simd` loop scalar and
  # says so as a warning (-Wpass-failed): a missed optimisation, not a fault.
  set_source_files_properties(src/SphereSphereDetector.cpp PROPERTIES COMPILE_OPTIONS
    -Wno-pass-failed)
endif()
