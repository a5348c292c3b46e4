#pragma once
// Publishes the telemetry record (telemetry.hpp) every `period_us` from what a bridge sees:
// the SIPs in the relayed bytes give pose, motion and flags; the navigator state is unknown
// and no goal is set unless a producer that knows them sets them (set_navigator). Output: a
// CAN bus (the three frames), or a listener whose one client at a time gets the frames as
// 16-byte records (stream_can_bus.hpp). A thread of its own; stop() ends it.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <span>
#include <thread>

#include "fastnav/bridge/relay.hpp"
#include "fastnav/bridge/telemetry.hpp"
#include "fastnav/hal/can_bus.hpp"
#include "fastnav/hal/time.hpp"

namespace fastnav::bridge {

struct TelemetryOutput {
  std::unique_ptr<hal::CanBus> bus;                           ///< either this,
  std::function<OpenedStream(hal::Micros timeout_us)> accept;  ///< or a listener's next client
  std::uint32_t base_id = kDefaultTelemetryId;
  bool extended = false;
};

class TelemetryPublisher {
 public:
  TelemetryPublisher(TelemetryOutput output, const hal::Clock& clock, hal::Micros period_us = 100 * hal::kMicrosPerMilli);
  ~TelemetryPublisher();
  TelemetryPublisher(const TelemetryPublisher&) = delete;
  TelemetryPublisher& operator=(const TelemetryPublisher&) = delete;

  void start();
  void stop();
  /// Relayed bytes (a Relay tap): SIPs found in either direction update the record.
  void feed(std::span<const std::uint8_t> bytes, bool from_a) noexcept;
  /// The navigator's state and goal, for a producer that knows them.
  void set_navigator(NavigatorState state, bool has_goal, float goal_x_m, float goal_y_m) noexcept;

  std::uint64_t records() const noexcept { return records_.load(); }  ///< sent completely
  std::uint64_t errors() const noexcept { return errors_.load(); }    ///< records not sent
  std::uint64_t sips() const;

 private:
  void run();
  Telemetry snapshot();

  TelemetryOutput output_;
  const hal::Clock& clock_;
  hal::Micros period_us_;
  mutable std::mutex mutex_;
  SipWatcher from_a_, from_b_;
  NavigatorState state_ = NavigatorState::unknown;
  bool has_goal_ = false;
  float goal_x_ = 0, goal_y_ = 0;
  std::uint8_t sequence_ = 0;
  std::unique_ptr<hal::ByteStream> client_;
  std::atomic<std::uint64_t> records_{0}, errors_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace fastnav::bridge
