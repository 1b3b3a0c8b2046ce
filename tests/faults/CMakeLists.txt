# Deliberately broken plugins and the tests that the host refuses them. They
# are built into their own folder, never the plugin folder, so that
# `vedo-sim plugins` and scenario runs do not see them; they are not installed.
set(VEDO_FAULT_PLUGIN_DIR ${PROJECT_BINARY_DIR}/test-plugins)
set(_faults)
foreach(_pair bad-abi:AbiMismatch bad-fingerprint:Fingerprint throws:Throws no-entry:NoEntry
        duplicate:Duplicate marker:Marker interrupt:Interrupt)
  string(REPLACE ":" ";" _pair ${_pair})
  list(GET _pair 0 _name)
  list(GET _pair 1 _src)
  set(_t fault-plugin-${_name})
  add_library(${_t} MODULE plugins/${_src}.cpp)
  target_link_libraries(${_t} PRIVATE vedo-sdk)
  target_compile_options(${_t} PRIVATE ${VEDO_WARNINGS})
  set_target_properties(${_t} PROPERTIES PREFIX "" OUTPUT_NAME vedo-${_name}
    LIBRARY_OUTPUT_DIRECTORY ${VEDO_FAULT_PLUGIN_DIR}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  list(APPEND _faults ${_t})
endforeach()
# Not a shared library at all: dlopen itself must fail, politely.
file(WRITE ${VEDO_FAULT_PLUGIN_DIR}/vedo-garbage.so "this is not an ELF file\n")

file(GLOB _fault_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test-faults ${_fault_tests})
target_link_libraries(test-faults PRIVATE vedo-host vedo-catch-main)
target_include_directories(test-faults PRIVATE ${PROJECT_SOURCE_DIR}/tests/support
  ${PROJECT_SOURCE_DIR}/tests/cli)
target_compile_options(test-faults PRIVATE ${VEDO_WARNINGS})
target_compile_definitions(test-faults PRIVATE
  VEDO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VEDO_BINARY_DIR="${PROJECT_BINARY_DIR}"
  VEDO_FAULT_PLUGIN_DIR="${VEDO_FAULT_PLUGIN_DIR}" VEDO_SIM="$<TARGET_FILE:vedo-sim>")
add_dependencies(test-faults ${_faults} vedo-sim spheres walls contact-laws)
catch_discover_tests(test-faults TEST_PREFIX "faults: " PROPERTIES TIMEOUT 3600)

# A full disk under a run: a 200 KiB tmpfs (skipped where it cannot be mounted).
add_test(NAME faults-disk-full COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/disk_full.sh
  $<TARGET_FILE:vedo-sim> ${PROJECT_BINARY_DIR}/lib/vedo/plugins)
set_tests_properties(faults-disk-full PROPERTIES TIMEOUT 3600 SKIP_RETURN_CODE 77)
