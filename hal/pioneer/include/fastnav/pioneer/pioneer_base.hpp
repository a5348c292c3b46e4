#pragma once
// hal::RobotBase over the Pioneer protocol for a host: the firmware's TickedPioneerBase (the
// handshake, keep-alive, command watchdog, fault detection and reconnect, one implementation)
// ticked by a service thread, so the watchdog holds even when the controller thread is stuck,
// with links opened by a std::function. Host-side backend: it uses a thread and the heap, so it
// is not part of the bare-metal image.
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
#include "fastnav/pioneer/ticked_base.hpp"

namespace fastnav::pioneer {

/// Opens (or reopens) the transport: a stream, or a one-line reason why not (LinkOpener::result_type).
using LinkOpener = std::function<hal::Result<std::unique_ptr<hal::ByteStream>>()>;

/// The link's timing (LinkTiming: the session's settings, whose params and params_file are
/// set from the two below, and the reconnect intervals) and the robot's parameters.
struct BaseConfig : LinkTiming {
  std::optional<RobotParams> model;  ///< a named model instead of what the robot reports
  std::string params_file_text;      ///< an ARIA parameter file's text, or empty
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
  class OpenerSource;
  void run();
  /// One tick of the base under `lock`, which the opener may let go while it opens a link.
  void tick_locked(std::unique_lock<std::mutex>& lock);

  LinkOpener opener_;
  BaseConfig config_;

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::unique_ptr<OpenerSource> source_;  ///< before base_: the base refers to it
  std::optional<TickedPioneerBase> base_;
  std::uint32_t returned_sequence_ = 0;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace fastnav::pioneer
