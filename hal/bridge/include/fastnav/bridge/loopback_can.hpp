#pragma once
// An in-process CAN bus: every frame a node sends reaches every other node attached (not the
// sender, as a SocketCAN socket without CAN_RAW_RECV_OWN_MSGS), through that node's receive
// filters, into a bounded queue (a full queue drops and counts, like a socket's receive
// buffer). It stands in for vcan only where vcan cannot exist: in host tests, on a kernel
// without AF_CAN. The real proof runs on vcan in a VM (scripts/vm-can-test).
// Thread-safe: any node may send or receive from any thread. Test hooks can drop or
// duplicate frames on the wire.
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "fastnav/hal/can_bus.hpp"

namespace fastnav::bridge {

class LoopbackCanNetwork;

class LoopbackCanNode final : public hal::CanBus {
 public:
  ~LoopbackCanNode() override;
  hal::IoResult send(const hal::CanFrame& frame, hal::Micros timeout_us) noexcept override;
  hal::IoResult receive(hal::CanFrame& frame, hal::Micros timeout_us) noexcept override;

  /// Receive filters (none set: every frame passes; an empty list: none does). Thread-safe.
  void set_filters(std::vector<hal::CanFilter> filters);
  /// Frames this node's full queue dropped.
  std::uint64_t dropped() const;
  /// Ends this node: its receive() reports closed from now on, and it gets no more frames.
  void close();

 private:
  friend class LoopbackCanNetwork;
  LoopbackCanNode(std::shared_ptr<LoopbackCanNetwork> network, std::size_t capacity);
  void deliver(const hal::CanFrame& frame);  // network's mutex held

  std::shared_ptr<LoopbackCanNetwork> network_;
  std::size_t capacity_;
  std::deque<hal::CanFrame> queue_;
  bool filtered_ = false;
  std::vector<hal::CanFilter> filters_;
  std::uint64_t dropped_ = 0;
  bool closed_ = false;
  std::condition_variable arrived_;
};

/// What the wire does with one frame (a test hook).
enum class WireFate : std::uint8_t { deliver, drop, duplicate };

class LoopbackCanNetwork : public std::enable_shared_from_this<LoopbackCanNetwork> {
 public:
  static std::shared_ptr<LoopbackCanNetwork> create();
  /// A new node, whose queue holds `capacity` frames.
  std::unique_ptr<LoopbackCanNode> attach(std::size_t capacity = 1024);
  /// Decides each frame's fate (called under the network's lock; keep it short).
  void set_fate(std::function<WireFate(const hal::CanFrame&)> fate);
  /// Frames sent on the network so far.
  std::uint64_t frames() const;

 private:
  friend class LoopbackCanNode;
  LoopbackCanNetwork() = default;

  mutable std::mutex mutex_;
  std::vector<LoopbackCanNode*> nodes_;
  std::function<WireFate(const hal::CanFrame&)> fate_;
  std::uint64_t frames_ = 0;
};

}  // namespace fastnav::bridge
