#pragma once
// A two-node CAN "bus" over UDP on the loopback interface: each datagram is one classic CAN
// frame in SocketCAN's own 16-byte `struct can_frame` layout (can_id with the EFF/RTR flags,
// DLC, three zero bytes, eight data bytes), sent from 127.0.0.1:LOCAL to 127.0.0.1:PEER.
// Receive filters are applied in software with CAN_RAW_FILTER's meaning (hal::CanFilter).
// It stands in for vcan only where vcan cannot exist (a kernel without AF_CAN, as on the
// build machines), so two processes (two `fastnav bridge`s) can talk CAN in host tests; the
// real proof runs on vcan in a VM (scripts/vm-can-test). No error frames: UDP has no
// controller. Frames from any other sender than the peer's port are ignored and counted.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "fastnav/hal/can_bus.hpp"
#include "fastnav/hal/result.hpp"

namespace fastnav::posix {

class UdpCanBus final : public hal::CanBus {
 public:
  /// Binds 127.0.0.1:`local_port` (0: a free port, see local_port()) and sends to
  /// 127.0.0.1:`peer_port`. Never blocks. Errors: "udpcan LOCAL:PEER: REASON".
  static hal::Result<std::unique_ptr<UdpCanBus>> open(std::uint16_t local_port, std::uint16_t peer_port,
                                                 std::optional<std::vector<hal::CanFilter>> filters = std::nullopt) noexcept;

  UdpCanBus(int fd, std::uint16_t local_port, std::uint16_t peer_port,
            std::optional<std::vector<hal::CanFilter>> filters) noexcept;
  ~UdpCanBus() override;
  UdpCanBus(const UdpCanBus&) = delete;
  UdpCanBus& operator=(const UdpCanBus&) = delete;

  /// One datagram. A peer that is not listening loses the frame, as a bus nobody reads.
  hal::IoResult send(const hal::CanFrame& frame, hal::Micros timeout_us) noexcept override;
  /// The next frame that passes the filters, waiting at most `timeout_us`. Malformed datagrams
  /// (not 16 bytes, DLC > 8, non-zero reserved bytes, the error flag) are dropped and counted.
  hal::IoResult receive(hal::CanFrame& frame, hal::Micros timeout_us) noexcept override;

  std::uint16_t local_port() const noexcept { return local_port_; }
  std::uint64_t malformed() const noexcept { return malformed_; }

 private:
  int fd_ = -1;
  std::uint16_t local_port_, peer_port_;
  std::optional<std::vector<hal::CanFilter>> filters_;
  std::uint64_t malformed_ = 0;
};

}  // namespace fastnav::posix
