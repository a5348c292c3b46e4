#pragma once
// A TCP proxy that sits between the Pioneer client and a robot and damages the traffic on
// demand: random bytes inserted, bits flipped, chunks cut short, or the link cut outright.
// Test support only: a real socket pair on loopback, one client at a time.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>

#include "fastnav/posix/tcp_listener.hpp"

namespace fastnav::test {

struct Damage {
  double junk_per_kib = 0.0;      ///< random bytes inserted per KiB forwarded (expected)
  double flips_per_kib = 0.0;     ///< single-bit flips per KiB forwarded
  double truncate_chance = 0.0;   ///< chance that a chunk loses a random tail
  bool cut = false;               ///< drop everything, both ways (the link is dead but open)
};

class FaultProxy {
 public:
  /// Listens on 127.0.0.1 (a free port) and forwards each client to upstream_port.
  FaultProxy(std::uint16_t upstream_port, std::uint64_t seed);
  ~FaultProxy();
  std::uint16_t port() const { return listener_->port(); }
  void set_damage(const Damage& d);
  /// Counters: bytes forwarded, bytes of junk inserted, bits flipped, bytes dropped.
  std::uint64_t forwarded() const { return forwarded_; }
  std::uint64_t damaged() const { return damaged_; }
  std::uint32_t sessions() const { return sessions_; }

 private:
  void run(std::uint64_t seed);

  std::uint16_t upstream_port_;
  std::unique_ptr<posix::TcpListener> listener_;
  std::atomic<bool> stop_{false};
  std::atomic<double> junk_{0}, flips_{0}, truncate_{0};
  std::atomic<bool> cut_{false};
  std::atomic<std::uint64_t> forwarded_{0}, damaged_{0};
  std::atomic<std::uint32_t> sessions_{0};
  std::thread thread_;
};

}  // namespace fastnav::test
