#pragma once
// A classic CAN bus through SocketCAN: a raw CAN socket (PF_CAN, SOCK_RAW, CAN_RAW) bound to
// one interface by name (can0, vcan0, slcan0, ...), with the kernel's receive filters
// (CAN_RAW_FILTER), error frames on request (CAN_RAW_ERR_FILTER, reported as frames with
// `error` set, decoded by hal::decode_can_error), and poll()-based time-outs.
// On a kernel without AF_CAN, opening fails with a message that says so.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fastnav/hal/can_bus.hpp"
#include "fastnav/hal/result.hpp"

namespace fastnav::posix {

struct SocketCanOptions {
  /// Receive filters (CAN_RAW_FILTER); none given: every data frame; an empty list: none.
  std::optional<std::vector<hal::CanFilter>> filters;
  /// Report error frames of these classes (hal::CanErrorClass bits; CAN_RAW_ERR_FILTER).
  std::uint32_t error_classes = 0;
  /// Also receive the frames this socket sent (CAN_RAW_RECV_OWN_MSGS).
  bool receive_own = false;
};

/// Every error class, for SocketCanOptions::error_classes.
inline constexpr std::uint32_t kAllCanErrors = 0x1FFFFFFFU;

class SocketCanBus final : public hal::CanBus {
 public:
  /// Opens a raw CAN socket on `interface`. Never blocks. Errors, as "can IFACE: REASON":
  /// "SocketCAN is not available on this kernel (AF_CAN: Address family not supported by
  /// protocol)", "no such network interface", "not a CAN interface", "interface is down",
  /// and the OS reason for anything else.
  static hal::Result<std::unique_ptr<SocketCanBus>> open(const std::string& interface, const SocketCanOptions& options = {}) noexcept;

  /// Takes ownership of a bound, non-blocking raw CAN socket (use open). Never blocks.
  SocketCanBus(int fd, std::string interface) noexcept;
  ~SocketCanBus() override;
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;

  /// See hal::CanBus::send. Waits at most `timeout_us` while the transmit queue is full
  /// (ENOBUFS). Refuses an invalid frame or an error frame (error, EINVAL). closed once the
  /// interface is gone (ENODEV); error with ENETDOWN while it is down.
  hal::IoResult send(const hal::CanFrame& frame, hal::Micros timeout_us) noexcept override;
  /// See hal::CanBus::receive. closed once the interface is gone; error (ENETDOWN) when it
  /// went down (reported once by the kernel); CAN FD frames never arrive (not enabled).
  hal::IoResult receive(hal::CanFrame& frame, hal::Micros timeout_us) noexcept override;

  const std::string& interface() const noexcept { return interface_; }
  int native_handle() const noexcept { return fd_; }

 private:
  int fd_ = -1;
  std::string interface_;
  bool closed_ = false;
};

/// Whether this kernel has SocketCAN raw sockets (socket(PF_CAN, SOCK_RAW, CAN_RAW) works),
/// and if not, why, in the words open() would use. Never blocks.
hal::Result<bool> socketcan_available() noexcept;

}  // namespace fastnav::posix
