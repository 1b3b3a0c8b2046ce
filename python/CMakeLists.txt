# The `vedo` Python module: scripting, coupling and results as NumPy arrays.
# pybind11 and NumPy come from Debian (pybind11-dev, python3-dev, python3-numpy);
# the tests need python3-pytest and python3-h5py.
#
# VEDO_PYTHON=AUTO (default) builds the module when those are found and says
# why not otherwise; ON makes their absence an error; OFF skips it.

# Debian's pybind11 and NumPy are built for Debian's interpreter; a python3
# found first on PATH (pyenv, conda) would have neither, so Debian's is the
# default when it exists. -DPython_EXECUTABLE=... chooses another.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()

set(_required)
if(VEDO_PYTHON STREQUAL "ON")
  set(_required REQUIRED)
endif()
find_package(Python 3.8 COMPONENTS Interpreter Development.Module ${_required})
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG ${_required})
endif()
set(_missing)
if(NOT Python_FOUND)
  set(_missing "Python 3 with its headers (python3-dev)")
elseif(NOT pybind11_FOUND)
  set(_missing "pybind11 (pybind11-dev)")
else()
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import numpy" RESULT_VARIABLE _np
    OUTPUT_QUIET ERROR_QUIET)
  if(NOT _np EQUAL 0)
    set(_missing "NumPy for ${Python_EXECUTABLE} (python3-numpy)")
  endif()
endif()
if(_missing)
  if(VEDO_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "VEDO_PYTHON=ON but ${_missing} was not found")
  endif()
  message(STATUS "vedo Python module: not built, ${_missing} not found")
  return()
endif()
message(STATUS "vedo Python module: built for ${Python_EXECUTABLE}")

# The module links the host library (scenario reader, plugin loader, result
# writer) into a shared object.
set_property(TARGET vedo-host PROPERTY POSITION_INDEPENDENT_CODE ON)

set(VEDO_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python)
set(VEDO_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages CACHE STRING
  "Where `cmake --install` puts the vedo package (relative to the prefix)")

# NO_EXTRAS: no link-time optimisation of the bindings (a slow link for no gain).
pybind11_add_module(vedo-python MODULE NO_EXTRAS src/Module.cpp src/Session.cpp src/Arrays.cpp)
target_link_libraries(vedo-python PRIVATE vedo-host)
target_compile_options(vedo-python PRIVATE ${VEDO_WARNINGS} ${VEDO_OPT_FLAGS})
set_target_properties(vedo-python PROPERTIES OUTPUT_NAME _vedo
  LIBRARY_OUTPUT_DIRECTORY ${VEDO_PYTHON_BUILD_DIR}/vedo
  INSTALL_RPATH "$ORIGIN/../../..")

# The pure-Python parts beside the compiled one, so that PYTHONPATH=build/python works.
file(GLOB _py CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vedo/*.py)
set(_copied)
foreach(_f ${_py})
  get_filename_component(_n ${_f} NAME)
  add_custom_command(OUTPUT ${VEDO_PYTHON_BUILD_DIR}/vedo/${_n}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_f} ${VEDO_PYTHON_BUILD_DIR}/vedo/${_n}
    DEPENDS ${_f} VERBATIM)
  list(APPEND _copied ${VEDO_PYTHON_BUILD_DIR}/vedo/${_n})
endforeach()
add_custom_target(vedo-python-files ALL DEPENDS ${_copied})
add_dependencies(vedo-python vedo-python-files)

install(TARGETS vedo-python LIBRARY DESTINATION ${VEDO_PYTHON_INSTALL_DIR}/vedo)
install(FILES ${_py} DESTINATION ${VEDO_PYTHON_INSTALL_DIR}/vedo)

if(VEDO_BUILD_TESTS)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, h5py" RESULT_VARIABLE _pt
    OUTPUT_QUIET ERROR_QUIET)
  if(NOT _pt EQUAL 0)
    message(STATUS "vedo Python tests: not run, pytest or h5py missing for ${Python_EXECUTABLE} "
      "(python3-pytest, python3-h5py)")
    return()
  endif()
  # One ctest entry per test file, run from the build tree (files go to
  # pytest's temporary folders; no bytecode is written into the sources).
  file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(_t ${_tests})
    get_filename_component(_n ${_t} NAME_WE)
    add_test(NAME "python: ${_n}"
      COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${_t}
      WORKING_DIRECTORY ${VEDO_PYTHON_BUILD_DIR})
    set_tests_properties("python: ${_n}" PROPERTIES TIMEOUT 3600
      ENVIRONMENT "PYTHONPATH=${VEDO_PYTHON_BUILD_DIR};VEDO_SIM=$<TARGET_FILE:vedo-sim>;VEDO_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
