# Walls: large bodies (plate, plane, cylinder) and their sphere detectors.
vedo_add_plugin(walls ENTRY src/Plugin.cpp
  SOURCES
    src/Plate.cpp
    src/Plane.cpp
    src/Cylinder.cpp
    src/SpherePlateDetector.cpp
    src/SpherePlaneDetector.cpp
    src/SphereCylinderDetector.cpp
    src/Registration.cpp)
vedo_plugin_tests(walls)
