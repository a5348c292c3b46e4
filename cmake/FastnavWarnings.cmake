# Warnings as errors for fastnav's own code only; third-party headers come in as SYSTEM.
add_library(fastnav_warnings INTERFACE)
target_compile_options(fastnav_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
  -Wnull-dereference -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough
  -Werror)
