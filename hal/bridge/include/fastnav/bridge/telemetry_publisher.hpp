#pragma once
// Publishes the telemetry record (telemetry.hpp) every `period_us` from what a bridge sees:
// the SIPs in the relayed bytes give pose, motion and flags; the navigator state is unknown
// and no goal is set unless a producer that knows them sets them (set_navigator). Output: a
// CAN bus (the three frames), or a listener whose one client at a time gets the frames as
// 16-byte records (stream_can_bus.hpp). A thread of its own; stop() ends it.
// As a hal::TelemetrySink it carries a producer's own records instead (the controller's pose,
// robot state, navigator state and goal): once publish() was called, those are sent rather
// than what the SIPs say; with period 0 each published record is sent once, as it comes.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <span>
#include <thread>

#include "fastnav/bridge/relay.hpp"
#include "fastnav/bridge/telemetry.hpp"
#include "fastnav/hal/can_bus.hpp"
#include "fastnav/hal/telemetry_sink.hpp"
#include "fastnav/hal/time.hpp"

namespace fastnav::bridge {

struct TelemetryOutput {
  std::unique_ptr<hal::CanBus> bus;                           ///< either this,
  std::function<StreamResult(hal::Micros timeout_us)> accept;  ///< or a listener's next client
  std::uint32_t base_id = kDefaultTelemetryId;
  bool extended = false;
  /// Send only the records given to publish() (a controller's), none before the first.
  bool producer_only = false;
};

class TelemetryPublisher final : public hal::TelemetrySink {
 public:
  /// `period_us` 0: one record per publish() (a producer's own pace), else one per period
  /// (at least 1 ms).
  TelemetryPublisher(TelemetryOutput output, const hal::Clock& clock, hal::Micros period_us = 100 * hal::kMicrosPerMilli);
  ~TelemetryPublisher() override;
  TelemetryPublisher(const TelemetryPublisher&) = delete;
  TelemetryPublisher& operator=(const TelemetryPublisher&) = delete;

  void start();
  void stop();
  /// Relayed bytes (a Relay tap): SIPs found in either direction update the record.
  void feed(std::span<const std::uint8_t> bytes, bool from_a) noexcept;
  /// The navigator's state and goal, for a producer that knows them.
  void set_navigator(NavigatorState state, bool has_goal, float goal_x_m, float goal_y_m) noexcept;

  /// The producer's own record (hal::TelemetrySink); never waits on the output.
  void publish(const hal::TelemetryRecord& record) noexcept override;
  /// stop(), for a sink's owner: a record published but not sent yet is sent first.
  void close() noexcept override;

  std::uint64_t records() const noexcept override { return records_.load(); }  ///< sent completely
  std::uint64_t errors() const noexcept override { return errors_.load(); }    ///< records not sent
  std::uint64_t sips() const;

 private:
  void run();
  Telemetry snapshot();
  void send(const Telemetry& t);

  TelemetryOutput output_;
  const hal::Clock& clock_;
  hal::Micros period_us_;
  mutable std::mutex mutex_;
  SipWatcher from_a_, from_b_;
  NavigatorState state_ = NavigatorState::unknown;
  bool has_goal_ = false;
  float goal_x_ = 0, goal_y_ = 0;
  std::uint8_t sequence_ = 0;
  bool own_ = false;              ///< publish() was called: send its records
  hal::TelemetryRecord record_{};
  bool pending_ = false;          ///< a record not sent yet (period 0)
  std::condition_variable wake_;
  std::unique_ptr<hal::ByteStream> client_;
  std::atomic<std::uint64_t> records_{0}, errors_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace fastnav::bridge
