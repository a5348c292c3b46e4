// Catch2's main, compiled once for every test executable, without fastnav's warning set: it is
// all third-party code (GCC 12 with -fsanitize warns falsely inside <functional> here).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
