# A plugin built outside the VEDO tree, against the installed SDK only: what a
# third party does. Configure with -DCMAKE_PREFIX_PATH=<vedo prefix>.
cmake_minimum_required(VERSION 3.20)
project(vedo-linear-viscous LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(vedo-sdk REQUIRED)

# -> vedo-linear-viscous.so in this build folder (no VEDO_PLUGIN_OUTPUT_DIR here).
vedo_add_plugin(linear-viscous ENTRY src/Plugin.cpp SOURCES src/LinearViscous.cpp)
target_compile_options(linear-viscous-impl PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror)
target_compile_options(linear-viscous PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror)
