#pragma once
// libnetpbm keeps its error handler and jmp_buf in globals: every use goes through this lock,
// which also installs the handler that catches the library's message instead of printing it.
// Internal to app/maps.
#include <mutex>
#include <string>

namespace fastnav::maps::detail {

/// Locks libnetpbm for this thread, initialising it once and clearing the last message.
std::unique_lock<std::mutex> lock_netpbm();

/// "libnetpbm: <its last error message>". Call with the lock held.
std::string netpbm_error();

}  // namespace fastnav::maps::detail
