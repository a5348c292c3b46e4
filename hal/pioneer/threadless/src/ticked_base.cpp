#include "fastnav/pioneer/ticked_base.hpp"

#include <algorithm>
#include <utility>

#include "fixed_text.hpp"

namespace fastnav::pioneer {

TickedPioneerBase::TickedPioneerBase(hal::ByteStream& link, const hal::Clock& clock, const LinkTiming& timing) noexcept
    : same_stream_(std::in_place, link), source_(*same_stream_), clock_(clock), timing_(timing) {}

TickedPioneerBase::TickedPioneerBase(StreamSource& source, const hal::Clock& clock, const LinkTiming& timing) noexcept
    : source_(source), clock_(clock), timing_(timing) {}

TickedPioneerBase::~TickedPioneerBase() { disconnect(); }

void TickedPioneerBase::set_error(const char* prefix, const char* what) noexcept {
  FixedText(last_error_) << std::string_view(prefix) << std::string_view(what);
}

void TickedPioneerBase::begin_connect(hal::Micros timeout_us) noexcept {
  disconnect();
  state_ = hal::RobotState{};
  identity_ = hal::RobotIdentity{};
  returned_sequence_ = 0;
  sequence_offset_ = 0;
  want_motors_ = false;
  const hal::Micros now = clock_.now_us();
  connect_deadline_us_ = now + std::max<hal::Micros>(timeout_us, 0);
  next_attempt_us_ = now;  // the first attempt starts at the next tick
  connect_status_ = hal::BaseStatus::timeout;
  phase_ = LinkPhase::connecting;
}

hal::BaseStatus TickedPioneerBase::connect(hal::Micros timeout_us) noexcept {
  if (phase_ == LinkPhase::open) return hal::BaseStatus::ok;
  begin_connect(timeout_us);
  while (phase_ == LinkPhase::connecting) tick(std::max<hal::Micros>(connect_deadline_us_ - clock_.now_us(), 0));
  return connect_status_;
}

void TickedPioneerBase::drop_stream() noexcept {
  if (stream_ == nullptr) return;
  hal::ByteStream& stream = *stream_;
  stream_ = nullptr;
  source_.release(stream);
}

void TickedPioneerBase::start_attempt(hal::Micros now) noexcept {
  hal::ByteStream* stream = source_.acquire();
  if (stream == nullptr) {
    set_error("", source_.acquire_error());
    attempt_failed(hal::BaseStatus::io_error, clock_.now_us());
    return;
  }
  stream_ = stream;
  const int slot = live_ == 0 ? 1 : 0;
  PioneerSession& session = sessions_[static_cast<std::size_t>(slot)].emplace(*stream, clock_, timing_.session);
  // A reconnect to the same robot: its odometry goes on from the pose before the fault.
  if (const PioneerSession* earlier = live()) session.continue_from(*earlier);
  const hal::Micros timeout = phase_ == LinkPhase::connecting ? std::max<hal::Micros>(connect_deadline_us_ - now, 0)
                                                               : timing_.reconnect_timeout_us;
  session.begin_open(timeout);
  trying_ = slot;
}

void TickedPioneerBase::attempt_failed(hal::BaseStatus status, hal::Micros now) noexcept {
  if (trying_ >= 0) sessions_[static_cast<std::size_t>(trying_)].reset();
  trying_ = -1;
  drop_stream();
  if (phase_ == LinkPhase::reconnecting) {
    next_attempt_us_ = now + timing_.reconnect_interval_us;
    return;
  }
  connect_status_ = status;
  if (status == hal::BaseStatus::refused) {
    phase_ = LinkPhase::refused;  // retrying cannot change what the robot is
    return;
  }
  if (now >= connect_deadline_us_) {
    phase_ = LinkPhase::disconnected;
    return;
  }
  next_attempt_us_ = now + timing_.connect_retry_interval_us;
}

void TickedPioneerBase::opened() noexcept {
  if (live_ >= 0 && live_ != trying_) sessions_[static_cast<std::size_t>(live_)].reset();
  live_ = trying_;
  trying_ = -1;
  PioneerSession& session = open_session();
  identity_ = session.identity();
  if (phase_ == LinkPhase::reconnecting) {
    // The robot stays stopped after a reconnect; only the motors' state is restored, so the
    // controller's next velocity command moves it again.
    if (want_motors_) (void)session.enable_motors(true);
    sequence_offset_ = state_.sequence;
    ++reconnects_;
  } else {
    state_ = session.state();  // the first SIP: poll() returns it
    connect_status_ = hal::BaseStatus::ok;
  }
  phase_ = LinkPhase::open;
}

void TickedPioneerBase::service_open(hal::Micros wait_us) noexcept {
  PioneerSession& session = open_session();
  const ServiceEvent e = session.service(wait_us);
  if (e == ServiceEvent::new_state) {
    const std::uint32_t sequence = sequence_offset_ + session.state().sequence;
    state_ = session.state();
    state_.sequence = sequence;
  } else if (e == ServiceEvent::fault) {
    ++faults_;
    set_error("", session.fault_reason());
    drop_stream();  // the session is closed: it never touches its stream again
    phase_ = LinkPhase::reconnecting;
    next_attempt_us_ = clock_.now_us() + timing_.reconnect_interval_us;
  }
}

void TickedPioneerBase::wait_between_attempts(hal::Micros now, hal::Micros wait_us) noexcept {
  if (phase_ == LinkPhase::connecting && now >= connect_deadline_us_) {
    phase_ = LinkPhase::disconnected;
    return;
  }
  if (!same_stream_) return;  // no stream to wait on until the source gives one
  // The one stream: wait on it (what arrives is stale; the next attempt discards it anyway).
  std::array<std::uint8_t, 64> discard{};
  (void)same_stream_->acquire()->read(discard, std::min(std::max<hal::Micros>(wait_us, 0), next_attempt_us_ - now));
}

void TickedPioneerBase::tick(hal::Micros wait_us) noexcept {
  const hal::Micros now = clock_.now_us();
  switch (phase_) {
    case LinkPhase::disconnected:
    case LinkPhase::refused:
      return;
    case LinkPhase::open:
      service_open(wait_us);
      return;
    case LinkPhase::connecting:
    case LinkPhase::reconnecting:
      break;
  }
  if (trying_ < 0) {
    if (now < next_attempt_us_) {
      wait_between_attempts(now, wait_us);
      return;
    }
    start_attempt(now);
    if (trying_ < 0) return;
  }
  PioneerSession& session = *sessions_[static_cast<std::size_t>(trying_)];
  const OpenProgress p = session.advance_open(wait_us);
  if (p.pending) return;
  if (p.status == hal::BaseStatus::ok) {
    opened();
    return;
  }
  const char* prefix = phase_ == LinkPhase::reconnecting ? "reconnect handshake: " : "handshake: ";
  if (p.status == hal::BaseStatus::refused) set_error("", session.fault_reason());
  else set_error(prefix, hal::to_string(p.status));
  attempt_failed(p.status, clock_.now_us());
}

hal::BaseStatus TickedPioneerBase::command_gate() const noexcept {
  if (phase_ == LinkPhase::open) return hal::BaseStatus::ok;
  return phase_ == LinkPhase::reconnecting ? hal::BaseStatus::link_fault : hal::BaseStatus::not_connected;
}

hal::BaseStatus TickedPioneerBase::enable_motors(bool on) noexcept {
  if (const hal::BaseStatus g = command_gate(); g != hal::BaseStatus::ok) return g;
  want_motors_ = on;
  return open_session().enable_motors(on);
}

hal::BaseStatus TickedPioneerBase::set_velocity(float v_mps, float w_radps) noexcept {
  if (const hal::BaseStatus g = command_gate(); g != hal::BaseStatus::ok) return g;
  return open_session().set_velocity(v_mps, w_radps);
}

hal::BaseStatus TickedPioneerBase::stop() noexcept {
  if (const hal::BaseStatus g = command_gate(); g != hal::BaseStatus::ok) return g;
  return open_session().stop();
}

hal::BaseStatus TickedPioneerBase::emergency_stop() noexcept {
  if (const hal::BaseStatus g = command_gate(); g != hal::BaseStatus::ok) return g;
  want_motors_ = false;
  return open_session().emergency_stop();
}

hal::BaseStatus TickedPioneerBase::poll(hal::RobotState& state, hal::Micros wait_us) noexcept {
  const hal::Micros deadline = clock_.now_us() + std::max<hal::Micros>(wait_us, 0);
  for (;;) {
    tick(std::max<hal::Micros>(deadline - clock_.now_us(), 0));
    state = state_;
    if (phase_ != LinkPhase::open) return command_gate();
    if (state_.sequence != returned_sequence_) {
      returned_sequence_ = state_.sequence;
      return hal::BaseStatus::ok;
    }
    if (clock_.now_us() >= deadline) return hal::BaseStatus::timeout;
  }
}

core::RobotDescription TickedPioneerBase::description() const noexcept {
  if (const PioneerSession* s = live()) return s->description();
  return timing_.session.params != nullptr ? timing_.session.params->robot : core::RobotDescription{};
}

RobotParams TickedPioneerBase::params() const noexcept {
  if (const PioneerSession* s = live()) return s->params();
  return timing_.session.params != nullptr ? *timing_.session.params : RobotParams{};
}

std::span<const std::uint8_t> TickedPioneerBase::config_packet() const noexcept {
  if (const PioneerSession* s = live()) return s->config_packet();
  return {};
}

LinkHealth TickedPioneerBase::health() const noexcept {
  LinkHealth h;
  h.faults = faults_;
  h.reconnects = reconnects_;
  h.last_error = last_error_.data();
  if (const PioneerSession* s = live()) {
    h.session = s->stats();
    h.reader = s->reader_stats();
  }
  return h;
}

void TickedPioneerBase::disconnect() noexcept {
  if (phase_ == LinkPhase::open) open_session().close();
  drop_stream();
  for (auto& s : sessions_) s.reset();
  live_ = -1;
  trying_ = -1;
  phase_ = LinkPhase::disconnected;
}

}  // namespace fastnav::pioneer
