# concrete: the binding law of the paper's self-compacting concrete example
# (Section 5.2) as an ImpactSolver.
vedo_add_plugin(concrete ENTRY src/Plugin.cpp
  SOURCES
    src/Registration.cpp
    src/BindingSpringDashpotFriction.cpp)
vedo_plugin_tests(concrete)
