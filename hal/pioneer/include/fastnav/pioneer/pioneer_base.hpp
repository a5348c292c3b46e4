#pragma once
// hal::RobotBase over the Pioneer protocol: a PioneerSession run by a service thread that
// reads SIPs, sends the keep-alive, enforces the command watchdog even when the controller
// thread is stuck, and reconnects after a link fault. Host-side backend: it uses a thread and
// the heap, so it is not part of the bare-metal image.
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "fastnav/hal/byte_stream.hpp"
#include "fastnav/hal/result.hpp"
#include "fastnav/hal/robot_base.hpp"
#include "fastnav/pioneer/session.hpp"

namespace fastnav::pioneer {

/// Opens (or reopens) the transport: a stream, or a one-line reason why not (LinkOpener::result_type).
using LinkOpener = std::function<hal::Result<std::unique_ptr<hal::ByteStream>>()>;

struct BaseConfig {
  /// The session's settings; its params and params_file are set from the two below.
  SessionConfig session{};
  std::optional<RobotParams> model;  ///< a named model instead of what the robot reports
  std::string params_file_text;      ///< an ARIA parameter file's text, or empty
  hal::Micros reconnect_interval_us = 500 * hal::kMicrosPerMilli;
  hal::Micros reconnect_timeout_us = 5 * hal::kMicrosPerSecond;  ///< per reconnect attempt
  /// connect(): the pause between attempts while the link cannot be opened or does not answer.
  hal::Micros connect_retry_interval_us = 250 * hal::kMicrosPerMilli;
};

struct BaseHealth {
  std::uint32_t faults = 0;       ///< link faults seen (each starts a reconnect)
  std::uint32_t reconnects = 0;   ///< successful reconnects
  std::string last_error;         ///< the newest fault or open failure, for the operator
  SessionStats session{};
  ReaderStats reader{};
};

class PioneerBase final : public hal::RobotBase {
 public:
  PioneerBase(LinkOpener opener, const hal::Clock& clock, BaseConfig config = {});
  ~PioneerBase() override;
  PioneerBase(const PioneerBase&) = delete;
  PioneerBase& operator=(const PioneerBase&) = delete;

  hal::BaseStatus connect(hal::Micros timeout_us) override;
  hal::BaseStatus enable_motors(bool on) override;
  hal::BaseStatus set_velocity(float v_mps, float w_radps) override;
  hal::BaseStatus stop() override;
  hal::BaseStatus emergency_stop() override;
  hal::BaseStatus poll(hal::RobotState& state, hal::Micros wait_us) override;
  hal::RobotIdentity identity() const override;
  core::RobotDescription description() const override;
  /// The parameters the link is decoded with (the session's; the configured ones before it).
  RobotParams params() const;
  /// The robot's CONFIG reply payload, for decode_config_reply (empty if it sent none).
  std::vector<std::uint8_t> config_packet() const;
  void disconnect() override;

  /// Counters and the newest error, for probes and logs.
  BaseHealth health() const;

 private:
  void run();
  hal::BaseStatus open_session(hal::Micros timeout_us, std::unique_lock<std::mutex>& lock);
  template <class F>
  hal::BaseStatus with_session(F&& f);

  LinkOpener opener_;
  const hal::Clock& clock_;
  BaseConfig config_;

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::unique_ptr<hal::ByteStream> link_;
  std::unique_ptr<PioneerSession> session_;
  hal::RobotState state_{};
  hal::RobotIdentity identity_{};
  std::uint32_t returned_sequence_ = 0;
  std::uint32_t sequence_offset_ = 0;  ///< keeps state.sequence rising across reconnects
  bool want_motors_ = false;
  bool faulted_ = false;
  bool stopping_ = false;
  BaseHealth health_{};
  std::thread thread_;
};

}  // namespace fastnav::pioneer
