# concrete: the binding law of the paper's self-compacting concrete example
# (Section 5.2) as an ImpactSolver, and the V-funnel and L-box measurements.
vedo_add_plugin(concrete ENTRY src/Plugin.cpp
  SOURCES
    src/Registration.cpp
    src/BindingSpringDashpotFriction.cpp
    src/Measurements.cpp)
vedo_plugin_tests(concrete)
