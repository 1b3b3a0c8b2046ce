# The vedo-sim host: CLI, plugin loading, scenario reading, output, progress.
# Everything but main() sits in a static library so that tests can use it.
file(GLOB _host_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/*/*.cpp)
list(REMOVE_ITEM _host_sources ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
add_library(vedo-host STATIC ${_host_sources})
target_include_directories(vedo-host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(vedo-host PUBLIC vedo-sdk yaml-cpp HDF5::HDF5 Boost::filesystem ${CMAKE_DL_LIBS})
target_compile_definitions(vedo-host PUBLIC
  VEDO_BUILD_PLUGIN_DIR="${VEDO_PLUGIN_OUTPUT_DIR}"
  VEDO_INSTALL_PLUGIN_SUBDIR="${VEDO_PLUGIN_INSTALL_DIR}"
  VEDO_VERSION="${PROJECT_VERSION}")
target_compile_options(vedo-host PRIVATE ${VEDO_WARNINGS} ${VEDO_OPT_FLAGS})

# `vedo-sim view`: the page template is compiled in; three.js comes from
# Debian's libjs-three at run time (the installed package depends on it).
set(_viewer_template ${CMAKE_CURRENT_SOURCE_DIR}/src/view/page.html)
set(_viewer_inc ${CMAKE_CURRENT_BINARY_DIR}/generated/ViewerTemplate.inc)
add_custom_command(OUTPUT ${_viewer_inc}
  COMMAND ${CMAKE_COMMAND} -DIN=${_viewer_template} -DOUT=${_viewer_inc}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/EmbedText.cmake
  DEPENDS ${_viewer_template} ${CMAKE_CURRENT_SOURCE_DIR}/EmbedText.cmake
  COMMENT "Embedding the viewer page")
target_sources(vedo-host PRIVATE ${_viewer_inc})
target_include_directories(vedo-host PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(VEDO_THREE_DIR /usr/share/javascript/three CACHE PATH "three.js (Debian: libjs-three)")
target_compile_definitions(vedo-host PRIVATE
  VEDO_THREE_JS="${VEDO_THREE_DIR}/build/three.min.js"
  VEDO_ORBIT_CONTROLS_JS="${VEDO_THREE_DIR}/examples/js/controls/OrbitControls.js")

add_executable(vedo-sim src/main.cpp)
target_link_libraries(vedo-sim PRIVATE vedo-host)
target_compile_options(vedo-sim PRIVATE ${VEDO_WARNINGS} ${VEDO_OPT_FLAGS})
set_target_properties(vedo-sim PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS vedo-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
