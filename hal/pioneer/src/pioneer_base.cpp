#include "fastnav/pioneer/pioneer_base.hpp"

#include <algorithm>
#include <chrono>
#include <utility>

namespace fastnav::pioneer {
namespace {
// How often the service thread looks at the link. SIPs come every 100 ms; 5 ms keeps their
// latency small without holding the lock while waiting.
constexpr auto kServicePeriod = std::chrono::milliseconds(5);

/// The opener's stream, or null with `error` saying why (an opener that succeeds with no stream
/// is a failure too).
std::unique_ptr<hal::ByteStream> take_stream(LinkOpener::result_type opened, std::string& error) {
  if (opened && *opened.value) return std::move(*opened.value);
  error = opened ? "the link opener gave no stream" : opened.error;
  return nullptr;
}
}  // namespace

PioneerBase::PioneerBase(LinkOpener opener, const hal::Clock& clock, BaseConfig config)
    : opener_(std::move(opener)), clock_(clock), config_(std::move(config)) {
  config_.session.params = config_.model ? &*config_.model : nullptr;
  config_.session.params_file = config_.params_file_text;
}

PioneerBase::~PioneerBase() { disconnect(); }

hal::BaseStatus PioneerBase::connect(hal::Micros timeout_us) {
  if (thread_.joinable()) return hal::BaseStatus::ok;
  // The link and the handshake are retried until the time-out: a robot, a bridge or a serial
  // adapter that comes up after the controller is waited for. A robot of an unknown model is
  // refused at once (retrying cannot change what it is).
  const hal::Micros deadline = clock_.now_us() + std::max<hal::Micros>(timeout_us, 0);
  hal::BaseStatus last = hal::BaseStatus::io_error;
  for (bool first = true;; first = false) {
    if (!first) {
      const hal::Micros left = deadline - clock_.now_us();
      if (left <= 0) return last;
      std::this_thread::sleep_for(std::chrono::microseconds(std::min(left, config_.connect_retry_interval_us)));
    }
    std::string open_error;
    std::unique_ptr<hal::ByteStream> stream = take_stream(opener_(), open_error);
    std::lock_guard lock(mutex_);
    if (!stream) {
      health_.last_error = open_error;
      last = hal::BaseStatus::io_error;
      continue;
    }
    auto session = std::make_unique<PioneerSession>(*stream, clock_, config_.session);
    const hal::BaseStatus s = session->open(std::max<hal::Micros>(deadline - clock_.now_us(), 0));
    if (s == hal::BaseStatus::refused) {
      health_.last_error = std::string(session->fault_reason());
      return s;
    }
    if (s != hal::BaseStatus::ok) {
      health_.last_error = std::string("handshake: ") + hal::to_string(s);
      last = s;
      continue;
    }
    link_ = std::move(stream);
    session_ = std::move(session);
    break;
  }
  std::lock_guard lock(mutex_);
  identity_ = session_->identity();
  state_ = session_->state();
  returned_sequence_ = 0;
  sequence_offset_ = 0;
  faulted_ = false;
  stopping_ = false;
  thread_ = std::thread([this] { run(); });
  return hal::BaseStatus::ok;
}

void PioneerBase::run() {
  // The last session that was open, kept across failed reconnect attempts for its odometry.
  std::unique_ptr<PioneerSession> previous;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      if (stopping_) return;
      if (session_ && !faulted_) {
        const ServiceEvent e = session_->service(0);
        if (e == ServiceEvent::new_state) {
          const std::uint32_t seq = sequence_offset_ + session_->state().sequence;
          state_ = session_->state();
          state_.sequence = seq;
          changed_.notify_all();
        } else if (e == ServiceEvent::fault) {
          faulted_ = true;
          ++health_.faults;
          health_.last_error = session_->fault_reason();
          health_.session = session_->stats();
          health_.reader = session_->reader_stats();
          changed_.notify_all();
        }
      }
    }
    bool reconnect = false;
    {
      std::lock_guard lock(mutex_);
      reconnect = faulted_ && !stopping_;
    }
    if (!reconnect) {
      std::this_thread::sleep_for(kServicePeriod);
      continue;
    }
    // Reconnect outside the lock: the controller's calls answer link_fault meanwhile.
    {
      std::lock_guard lock(mutex_);
      if (session_) previous = std::move(session_);  // its link is closed next: odometry only
      link_.reset();
    }
    std::this_thread::sleep_for(std::chrono::microseconds(config_.reconnect_interval_us));
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;
    }
    std::string open_error;
    std::unique_ptr<hal::ByteStream> stream = take_stream(opener_(), open_error);
    if (!stream) {
      std::lock_guard lock(mutex_);
      health_.last_error = open_error;
      continue;
    }
    auto session = std::make_unique<PioneerSession>(*stream, clock_, config_.session);
    if (previous) session->continue_from(*previous);
    const hal::BaseStatus s = session->open(config_.reconnect_timeout_us);
    std::lock_guard lock(mutex_);
    if (s != hal::BaseStatus::ok) {
      health_.last_error = std::string("reconnect handshake: ") + hal::to_string(s);
      continue;
    }
    link_ = std::move(stream);
    session_ = std::move(session);
    identity_ = session_->identity();
    // The robot stays stopped after a reconnect; only the motors' state is restored, so the
    // controller's next velocity command moves it again.
    if (want_motors_) (void)session_->enable_motors(true);
    sequence_offset_ = state_.sequence;
    faulted_ = false;
    ++health_.reconnects;
  }
}

template <class F>
hal::BaseStatus PioneerBase::with_session(F&& f) {
  std::lock_guard lock(mutex_);
  if (faulted_) return hal::BaseStatus::link_fault;
  if (!session_) return hal::BaseStatus::not_connected;
  return f(*session_);
}

hal::BaseStatus PioneerBase::enable_motors(bool on) {
  return with_session([&](PioneerSession& s) {
    want_motors_ = on;
    return s.enable_motors(on);
  });
}

hal::BaseStatus PioneerBase::set_velocity(float v_mps, float w_radps) {
  return with_session([&](PioneerSession& s) { return s.set_velocity(v_mps, w_radps); });
}

hal::BaseStatus PioneerBase::stop() {
  return with_session([](PioneerSession& s) { return s.stop(); });
}

hal::BaseStatus PioneerBase::emergency_stop() {
  return with_session([&](PioneerSession& s) {
    want_motors_ = false;
    return s.emergency_stop();
  });
}

hal::BaseStatus PioneerBase::poll(hal::RobotState& state, hal::Micros wait_us) {
  std::unique_lock lock(mutex_);
  const bool fresh = changed_.wait_for(lock, std::chrono::microseconds(wait_us > 0 ? wait_us : 0), [&] {
    return stopping_ || faulted_ || state_.sequence != returned_sequence_;
  });
  state = state_;
  if (faulted_) return hal::BaseStatus::link_fault;
  if (!session_) return hal::BaseStatus::not_connected;
  if (!fresh || state_.sequence == returned_sequence_) return hal::BaseStatus::timeout;
  returned_sequence_ = state_.sequence;
  return hal::BaseStatus::ok;
}

hal::RobotIdentity PioneerBase::identity() const {
  std::lock_guard lock(mutex_);
  return identity_;
}

core::RobotDescription PioneerBase::description() const {
  std::lock_guard lock(mutex_);
  if (session_) return session_->description();
  return config_.session.params != nullptr ? config_.session.params->robot : core::RobotDescription{};
}

RobotParams PioneerBase::params() const {
  std::lock_guard lock(mutex_);
  if (session_) return session_->params();
  return config_.session.params != nullptr ? *config_.session.params : RobotParams{};
}

std::vector<std::uint8_t> PioneerBase::config_packet() const {
  std::lock_guard lock(mutex_);
  if (!session_) return {};
  const auto p = session_->config_packet();
  return {p.begin(), p.end()};
}

BaseHealth PioneerBase::health() const {
  std::lock_guard lock(mutex_);
  BaseHealth h = health_;
  if (session_) {
    h.session = session_->stats();
    h.reader = session_->reader_stats();
  }
  return h;
}

void PioneerBase::disconnect() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    changed_.notify_all();
  }
  if (thread_.joinable()) thread_.join();
  std::lock_guard lock(mutex_);
  if (session_) session_->close();
  session_.reset();
  link_.reset();
}

}  // namespace fastnav::pioneer
