// fastnav_test_pch (CMakeLists.txt) precompiles Catch2's header for every test executable; a
// CMake target needs a source of its own that uses it, and this one is it.
#include <catch2/catch.hpp>
