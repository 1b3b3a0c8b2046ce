# libvedo-sdk: the kernel. Shared, so that the host and every plugin see one
# copy of the registries and the kernel code.
add_library(vedo-sdk SHARED
  src/Error.cpp
  src/Params.cpp
  src/Bodies.cpp
  src/DiscreteObjectType.cpp
  src/Registry.cpp
  src/DOWorld.cpp
  src/Generators.cpp
  src/SizeDistribution.cpp
  src/BroadPhase.cpp
  src/Simulation.cpp
  src/Stepping.cpp
  src/Assembler.cpp
  src/BuiltinMotion.cpp
  src/ConstrainedMotion.cpp
  src/ZoneOfInterest.cpp
  src/Insertion.cpp
  src/Relaxation.cpp
  src/ExplicitMediator.cpp
  src/Checkpoint.cpp
  src/Coupling.cpp
  src/measurements/Lookup.cpp
  src/measurements/Builtins.cpp
  src/measurements/PlanePassage.cpp
  src/measurements/Extent.cpp
  src/measurements/GranularTemperature.cpp
  src/measurements/GridAverage.cpp
  src/measurements/PlaneFlux.cpp)
add_library(vedo::sdk ALIAS vedo-sdk)
target_include_directories(vedo-sdk PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(vedo-sdk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(vedo-sdk PUBLIC cxx_std_17)
target_link_libraries(vedo-sdk PUBLIC Eigen3::Eigen Boost::headers PRIVATE OpenMP::OpenMP_CXX)
target_compile_options(vedo-sdk PRIVATE ${VEDO_WARNINGS} ${VEDO_OPT_FLAGS})
set_target_properties(vedo-sdk PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME sdk)

install(TARGETS vedo-sdk EXPORT vedo-sdkTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT vedo-sdkTargets NAMESPACE vedo:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vedo-sdk)
include(CMakePackageConfigHelpers)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/vedo-sdkConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/vedo-sdkConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vedo-sdk)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/vedo-sdkConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/vedo-sdkConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/vedo-sdkConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/VedoPlugin.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vedo-sdk)
