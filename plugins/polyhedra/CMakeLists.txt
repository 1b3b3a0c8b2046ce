# Polyhedra: convex polyhedral aggregates, a sieve, their detectors and law.
vedo_add_plugin(polyhedra ENTRY src/Plugin.cpp
  SOURCES
    src/ConvexMesh.cpp
    src/Hull.cpp
    src/MassProperties.cpp
    src/MeshLibrary.cpp
    src/AggregateGenerator.cpp
    src/Polyhedron.cpp
    src/SieveSize.cpp
    src/Manifold.cpp
    src/ConvexCollision.cpp
    src/PolyhedronPolyhedronDetector.cpp
    src/PolyhedronPlaneDetector.cpp
    src/PolyhedronPlateDetector.cpp
    src/PolyhedronSphereDetector.cpp
    src/Sieve.cpp
    src/PolyhedronSieveDetector.cpp
    src/SphereSieveDetector.cpp
    src/PolyhedralContact.cpp
    src/Shaker.cpp
    src/SievePassing.cpp
    src/Drawing.cpp
    src/Registration.cpp)
vedo_plugin_tests(polyhedra)
