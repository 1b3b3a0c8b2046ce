# colloids: the paper's section 5.3 (centrifugal casting of colloidal Al2O3):
# Langevin and Brownian motion laws and the DLVO + JKR interaction mechanism.
# The influence-range detector is the spheres plugin's sphere-sphere detector,
# which already commits every pair whose gap is below the solver's maxGap().
vedo_add_plugin(colloids ENTRY src/Plugin.cpp
  SOURCES
    src/Registration.cpp
    src/Langevin.cpp
    src/Brownian.cpp
    src/Jkr.cpp
    src/DlvoJkr.cpp
    src/Structure.cpp
    src/Measurements.cpp)
vedo_plugin_tests(colloids)
