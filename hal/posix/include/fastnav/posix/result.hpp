#pragma once
// The outcome of opening a device: the object, or a one-line message naming the device and
// the OS reason ("serial /dev/ttyUSB7: No such file or directory"). Errors are values here
// too: no opening function throws.
#include <optional>
#include <string>
#include <utility>

namespace fastnav::posix {

template <typename T>
class [[nodiscard]] Result {
 public:
  /// A success holding `value`.
  static Result success(T value) { return Result(std::move(value), std::string{}); }
  /// A failure with a one-line, human-readable `message`.
  static Result failure(std::string message) { return Result(std::nullopt, std::move(message)); }

  /// True when the value is present.
  bool ok() const noexcept { return value_.has_value(); }
  explicit operator bool() const noexcept { return ok(); }

  /// The value; only valid when ok().
  T& value() & noexcept { return *value_; }
  const T& value() const& noexcept { return *value_; }
  T&& value() && noexcept { return std::move(*value_); }

  /// The failure message; empty when ok().
  const std::string& error() const noexcept { return error_; }

 private:
  Result(std::optional<T> value, std::string error)
      : value_(std::move(value)), error_(std::move(error)) {}

  std::optional<T> value_;
  std::string error_;
};

}  // namespace fastnav::posix
