# What `cmake --install` puts in a prefix besides the binaries, and the .deb
# CPack makes of it (`cpack -G DEB` in the build folder). The installed tree
# is relocatable: vedo-sim finds its plugins and libvedo-sdk relative to its
# own location (/proc/self/exe, $ORIGIN RPATHs), the Python tools beside
# themselves; nothing refers to the build or source tree.
install(PROGRAMS tools/vedo-plot tools/vedo-render tools/colloids-analysis tools/sieve-analysis
  tools/concrete-analysis/concrete-analysis DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES tools/concrete-analysis/make_scenarios.py
  DESTINATION ${CMAKE_INSTALL_DATADIR}/vedo/tools)
install(DIRECTORY scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/vedo/scenarios)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME vedo)
set(CPACK_PACKAGE_VENDOR "VEDO")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "versatile discrete objects simulation (DEM): vedo-sim, plugins, SDK and tools")
set(CPACK_PACKAGE_CONTACT "VEDO maintainers <vedo@example.org>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# Run-time libraries from dpkg-shlibdeps (libvedo-sdk is the package's own);
# the Python tools and the SDK's headers need these Debian packages.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS ${CMAKE_BINARY_DIR}/lib)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3, python3-h5py, python3-numpy, libjs-three")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3-matplotlib")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "paraview, libeigen3-dev, libboost-dev, cmake, g++")
include(CPack)
