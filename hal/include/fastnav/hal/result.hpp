#pragma once
// Host code's one "value or error": opening a device, loading or parsing a file, reading an
// address. The value, or a one-line message saying why not ("serial /dev/ttyUSB7: No such file
// or directory", "map.pgm: line 3: ..."), and what kind of failure it is. Errors are values:
// nothing that returns one throws. Host code only (it holds a std::string): the controller and
// the core report with enums.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

namespace fastnav::hal {

enum class Failure : std::uint8_t {
  failed,     ///< it did not work now (a device absent, a file unreadable): trying again may help
  bad_input,  ///< what was asked is malformed (an address, a file's text): a usage error
  permanent,  ///< it cannot work here (no AF_CAN, a baud rate the OS lacks): retrying cannot help
  timed_out,  ///< nothing came within the time-out (a listener without a client): no error, ask again
};

template <class T>
struct [[nodiscard]] Result {
  std::optional<T> value;  ///< present on success
  std::string error;       ///< why not, one line; empty on success
  Failure kind = Failure::failed;  ///< what kind of failure (meaningful when not ok())

  static Result success(T v) { return Result{std::move(v), {}, Failure::failed}; }
  static Result failure(std::string message, Failure why = Failure::failed) {
    return Result{std::nullopt, std::move(message), why};
  }
  bool ok() const noexcept { return value.has_value(); }
  explicit operator bool() const noexcept { return ok(); }
};

}  // namespace fastnav::hal
