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
