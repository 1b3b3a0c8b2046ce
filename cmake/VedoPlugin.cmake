# vedo_add_plugin(<name> ENTRY <file> [SOURCES ...])
# Builds the plugin as one MODULE library "vedo-<name>.so" with hidden
# visibility (only the Boost.DLL entry is exported). SOURCES go into a static
# library <name>-impl as well, so that tests can call a plugin's classes
# directly; ENTRY holds the VEDO_PLUGIN(...) registration.
function(vedo_add_plugin name)
  cmake_parse_arguments(ARG "" "ENTRY" "SOURCES" ${ARGN})
  if(TARGET vedo-sdk)
    set(_sdk vedo-sdk)
  else()
    set(_sdk vedo::sdk)
  endif()
  set(_impl ${name}-impl)
  if(ARG_SOURCES)
    add_library(${_impl} STATIC ${ARG_SOURCES})
  else()
    add_library(${_impl} INTERFACE)
  endif()
  add_library(${name} MODULE ${ARG_ENTRY})
  if(ARG_SOURCES)
    target_link_libraries(${_impl} PUBLIC ${_sdk})
    target_include_directories(${_impl} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
    set_target_properties(${_impl} PROPERTIES POSITION_INDEPENDENT_CODE ON
      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  else()
    target_link_libraries(${_impl} INTERFACE ${_sdk})
  endif()
  target_link_libraries(${name} PRIVATE ${_impl} ${_sdk})
  set_target_properties(${name} PROPERTIES
    PREFIX ""
    OUTPUT_NAME "vedo-${name}"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    POSITION_INDEPENDENT_CODE ON)
  if(DEFINED VEDO_PLUGIN_OUTPUT_DIR)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${VEDO_PLUGIN_OUTPUT_DIR})
  endif()
  if(DEFINED VEDO_WARNINGS)
    target_compile_options(${name} PRIVATE ${VEDO_WARNINGS} ${VEDO_OPT_FLAGS})
    if(ARG_SOURCES)
      target_compile_options(${_impl} PRIVATE ${VEDO_WARNINGS} ${VEDO_OPT_FLAGS})
    endif()
  endif()
  if(DEFINED VEDO_PLUGIN_INSTALL_DIR)
    # Installed plugins find the installed libvedo-sdk by themselves (ldd,
    # loaders other than vedo-sim), not only because vedo-sim loaded it first.
    file(RELATIVE_PATH _to_lib ${CMAKE_INSTALL_PREFIX}/${VEDO_PLUGIN_INSTALL_DIR}
      ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
    set_target_properties(${name} PROPERTIES INSTALL_RPATH "$ORIGIN/${_to_lib}")
    install(TARGETS ${name} LIBRARY DESTINATION ${VEDO_PLUGIN_INSTALL_DIR})
  endif()
endfunction()
