# Spheres: the "sphere" shape and the sphere-sphere contact detector.
vedo_add_plugin(spheres ENTRY src/Plugin.cpp
  SOURCES src/Sphere.cpp src/SphereSphereDetector.cpp src/Registration.cpp)
vedo_plugin_tests(spheres)
