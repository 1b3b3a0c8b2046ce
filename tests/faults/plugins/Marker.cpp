// A library whose code runs the moment it is loaded: its constructor writes
// the file named by VEDO_TEST_MARKER. A test that finds no such file after a
// command knows the library was never loaded (dlopen runs constructors
// before the host can look at the library). It is no VEDO plugin.
#include <cstdio>
#include <cstdlib>

__attribute__((constructor)) static void markLoaded() {
  if (const char* path = std::getenv("VEDO_TEST_MARKER"))
    if (std::FILE* f = std::fopen(path, "w")) {
      std::fputs("loaded\n", f);
      std::fclose(f);
    }
}
