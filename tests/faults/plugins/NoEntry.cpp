// A shared library that is not a VEDO plugin: it exports no vedo_plugin.
extern "C" __attribute__((visibility("default"))) int vedo_fault_no_entry() {
  return 42;
}
