#pragma once
// The outcome of one transfer on a HAL device: errors are values, never exceptions.
#include <cstddef>
#include <cstdint>

namespace fastnav::hal {

enum class IoStatus : std::uint8_t {
  ok,       ///< `bytes` were transferred (at least one for a read)
  timeout,  ///< nothing could be transferred within the time-out; the device is still usable
  closed,   ///< the peer hung up or the device vanished (unplugged USB adapter, closed pty)
  error,    ///< any other failure; `sys_errno` says which
};

struct IoResult {
  IoStatus status = IoStatus::ok;
  std::size_t bytes = 0;
  int sys_errno = 0;  ///< the OS error behind `closed`/`error`, 0 if none
  constexpr bool ok() const noexcept { return status == IoStatus::ok; }
};

constexpr const char* to_string(IoStatus s) noexcept {
  switch (s) {
    case IoStatus::ok: return "ok";
    case IoStatus::timeout: return "timeout";
    case IoStatus::closed: return "closed";
    case IoStatus::error: return "error";
  }
  return "?";
}

}  // namespace fastnav::hal
