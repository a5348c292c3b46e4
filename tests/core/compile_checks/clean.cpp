// Control for the compile checks: the core's public headers compile with the core's flags, so the
// expected failures of the other files are caused by their throw / typeid / dynamic_cast alone.
#include "fastnav/core/cost.hpp"
#include "fastnav/core/grid.hpp"
#include "fastnav/core/planner.hpp"

int checked(int v) { return v < 0 ? 0 : v; }
