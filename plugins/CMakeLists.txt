# Every folder here with a CMakeLists.txt is a plugin: dropping a new folder in
# adds it to the build, and no other file changes.
file(GLOB _plugin_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _plugin_dirs)
foreach(_dir ${_plugin_dirs})
  if(IS_DIRECTORY ${_dir} AND EXISTS ${_dir}/CMakeLists.txt)
    add_subdirectory(${_dir})
  endif()
endforeach()
