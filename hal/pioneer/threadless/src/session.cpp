#include "fastnav/pioneer/session.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "fastnav/pioneer/commands.hpp"
#include "fastnav/pioneer/param_file.hpp"
#include "fastnav/pioneer/robot_table.hpp"
#include "fastnav/pioneer/sip.hpp"
#include "fixed_text.hpp"

namespace fastnav::pioneer {
namespace {

void copy_text(std::string_view from, std::array<char, 32>& to) noexcept {
  to.fill('\0');
  std::memcpy(to.data(), from.data(), std::min(from.size(), to.size() - 1));
}

std::int32_t clamp_round(double value, double limit) noexcept {
  const double v = std::clamp(value, -limit, limit);
  return static_cast<std::int32_t>(std::lround(v));
}

}  // namespace

PioneerSession::PioneerSession(hal::ByteStream& link, const hal::Clock& clock, const SessionConfig& config) noexcept
    : link_(link), clock_(clock), config_(config) {
  if (config_.params != nullptr) params_ = *config_.params;
  interpreter_.set_params(params_);
  update_description();
}

bool PioneerSession::choose_params() noexcept {
  const std::string_view file = config_.params_file;
  const RobotParams* base = config_.params;
  if (base == nullptr && !file.empty()) base = find_model(param_file_subclass(file).view());
  if (base == nullptr) base = find_robot(identity_.robot_class.data(), identity_.subclass.data());
  if (base == nullptr && file.empty()) {
    FixedText(refusal_) << "the robot says class '" << std::string_view(identity_.robot_class.data()) << "', subclass '"
                        << std::string_view(identity_.subclass.data()) << "': no built-in parameters for it";
    fault_reason_ = refusal_.data();
    return false;
  }
  RobotParams chosen = base != nullptr ? *base : RobotParams{};
  if (!file.empty()) {
    const ParamFileResult r = apply_param_file(file, chosen);
    if (r.status != ParamFileStatus::ok) {
      FixedText(refusal_) << "the parameter file: line " << r.line << ", " << std::string_view(r.key.view().data()) << ": "
                          << std::string_view(to_string(r.status));
      fault_reason_ = refusal_.data();
      return false;
    }
  }
  params_ = chosen;
  interpreter_.set_params(params_);
  update_description();
  return true;
}

bool PioneerSession::config(ConfigReply& out) const noexcept {
  if (config_size_ == 0) return false;
  return decode_config_reply({config_payload_.data(), config_size_}, out) == ConfigError::ok;
}

void PioneerSession::update_description() noexcept {
  core::RobotDescription& d = description_;
  d = params_.robot;
  ConfigReply c;
  if (!config(c)) return;
  core::MotionLimits& l = d.limits;
  // The robot's own settings bound the model's ceilings; 0 means the robot did not say.
  const auto bound = [](float& limit, float robot) {
    if (robot > 0.0F && (limit <= 0.0F || robot < limit)) limit = robot;
  };
  bound(l.max_speed_mps, static_cast<float>(c.trans_vel_max) / 1000.0F);
  bound(l.max_turn_rate_deg_s, static_cast<float>(c.rot_vel_max));
  if (c.trans_accel > 0) l.trans_accel_mps2 = static_cast<float>(c.trans_accel) / 1000.0F;
  if (c.trans_decel > 0) l.trans_decel_mps2 = static_cast<float>(c.trans_decel) / 1000.0F;
  if (c.rot_accel > 0) l.rot_accel_deg_s2 = static_cast<float>(c.rot_accel);
  if (c.rot_decel > 0) l.rot_decel_deg_s2 = static_cast<float>(c.rot_decel);
}

hal::BaseStatus PioneerSession::send(const Frame& frame) noexcept {
  const hal::IoResult r = link_.write(frame.view(), config_.write_timeout_us);
  if (r.ok()) {
    last_tx_us_ = clock_.now_us();
    return hal::BaseStatus::ok;
  }
  if (r.status == hal::IoStatus::timeout) return hal::BaseStatus::timeout;
  fault("the link closed while writing");
  return hal::BaseStatus::io_error;
}

PioneerSession::Reply PioneerSession::pump(hal::Micros wait_us) noexcept {
  std::array<std::uint8_t, 256> buffer{};
  const hal::IoResult r = link_.read(buffer, std::max<hal::Micros>(wait_us, 0));
  if (r.status == hal::IoStatus::timeout) return Reply::none;
  if (!r.ok()) return Reply::io_error;
  std::span<const std::uint8_t> rest{buffer.data(), r.bytes};
  const hal::Micros now = clock_.now_us();
  // The reader takes what fits; the events of the taken bytes are drained by the caller, so
  // feed only as much as it takes now and keep the rest for the next pump (rare: 256 bytes
  // always fit after a drain).
  const std::size_t taken = reader_.feed(rest, now);
  if (taken < rest.size()) {
    // Drain and feed the remainder; packets found meanwhile are handled at once.
    rest = rest.subspan(taken);
    while (!rest.empty()) {
      for (ReadEvent e = reader_.next(); e != ReadEvent::none; e = reader_.next())
        if (e == ReadEvent::packet) handle_packet(reader_.packet());
      rest = rest.subspan(reader_.feed(rest, now));
    }
  }
  return Reply::packet;  // bytes arrived (events may be pending in the reader)
}

void PioneerSession::continue_from(const PioneerSession& earlier) noexcept {
  interpreter_ = earlier.interpreter_;
  continue_odometry_ = true;
  // The same robot's CONFIG: a reconnect over a bad link need not wait for it again (a newer
  // reply still replaces it).
  config_payload_ = earlier.config_payload_;
  config_size_ = earlier.config_size_;
}

hal::BaseStatus PioneerSession::open(hal::Micros timeout_us) noexcept {
  begin_open(timeout_us);
  for (;;) {
    const OpenProgress p = advance_open(std::max<hal::Micros>(open_deadline_us_ - clock_.now_us(), 0));
    if (!p.pending) return p.status;
  }
}

void PioneerSession::begin_open(hal::Micros timeout_us) noexcept {
  open_deadline_us_ = clock_.now_us() + timeout_us;
  open_ = false;
  state_ = hal::RobotState{};
  identity_ = hal::RobotIdentity{};
  if (!continue_odometry_) interpreter_.reset();
  stage_ = OpenStage::sync;
  open_status_ = hal::BaseStatus::timeout;
  attempt_ = 0;
  attempt_started_ = false;
  answered_wrongly_ = false;
}

OpenProgress PioneerSession::finish_open(hal::BaseStatus status) noexcept {
  stage_ = OpenStage::finished;
  open_status_ = status;
  open_ = status == hal::BaseStatus::ok;
  if (!open_) motion_commanded_ = false;
  return {false, status};
}

hal::BaseStatus PioneerSession::start_attempt() noexcept {
  link_.discard_input();
  reader_.reset();
  if (config_.send_modem_preamble) {
    static constexpr std::uint8_t kPreamble[] = {'W', 'M', 'S', '2', '\r'};
    if (!link_.write(kPreamble, config_.write_timeout_us).ok()) return hal::BaseStatus::io_error;
  }
  sent_close_ = false;
  sync_step_ = 0;
  sent_step_ = 0xFF;
  return hal::BaseStatus::ok;
}

hal::BaseStatus PioneerSession::send_open_commands() noexcept {
  // As ARIA: OPEN with argument 1 (the manuals list none; robots accept both), sonar, and a
  // CONFIG request: the reply carries the robot's own speed and acceleration settings.
  for (const Frame& f : {encode_command(Command::open, 1), encode_command(Command::sonar, config_.sonar_on ? 1 : 0),
                         encode_command(Command::config)}) {
    const hal::BaseStatus s = send(f);
    if (s != hal::BaseStatus::ok) return s;
  }
  return hal::BaseStatus::ok;
}

bool PioneerSession::sync_step(hal::Micros now, OpenProgress& done) noexcept {
  const hal::BaseStatus gave_up = answered_wrongly_ ? hal::BaseStatus::handshake_failed : hal::BaseStatus::timeout;
  if (!attempt_started_) {
    if (attempt_ >= config_.handshake_attempts) {
      done = finish_open(gave_up);
      return true;
    }
    if (attempt_ > 0) ++stats_.handshake_restarts;
    if (now >= open_deadline_us_) {
      done = finish_open(gave_up);
      return true;
    }
    if (start_attempt() != hal::BaseStatus::ok) {
      done = finish_open(hal::BaseStatus::io_error);
      return true;
    }
    attempt_started_ = true;
  }
  if (sync_step_ != sent_step_) {
    if (send(encode_command(sync_step_)) == hal::BaseStatus::io_error) {
      done = finish_open(hal::BaseStatus::io_error);
      return true;
    }
    sent_step_ = sync_step_;
    step_until_us_ = std::min(open_deadline_us_, clock_.now_us() + config_.sync_step_timeout_us);
  }
  bool got_packet = false;
  for (ReadEvent e = reader_.next(); e != ReadEvent::none && !got_packet; e = reader_.next())
    got_packet = e == ReadEvent::packet;
  if (!got_packet) {
    const hal::Micros t = clock_.now_us();
    reader_.expire(t);
    if (t < step_until_us_) return false;
    ++attempt_;  // no reply within the step's time-out: the next attempt starts over
    attempt_started_ = false;
    return true;
  }
  const auto p = reader_.packet();
  if (sync_step_ < 2 && p.size() == 1 && p[0] == sync_step_) {
    ++sync_step_;
    return true;
  }
  Identity id{};
  if (sync_step_ == 2 && decode_sync2_reply(p, id)) {
    copy_text(id.name, identity_.name);
    copy_text(id.robot_class, identity_.robot_class);
    copy_text(id.subclass, identity_.subclass);
    if (!choose_params()) {
      done = finish_open(hal::BaseStatus::refused);
      return true;
    }
    if (!continue_odometry_) config_size_ = 0;
    update_description();
    const hal::BaseStatus s = send_open_commands();
    if (s != hal::BaseStatus::ok) {
      done = finish_open(s == hal::BaseStatus::timeout ? hal::BaseStatus::io_error : s);
      return true;
    }
    motion_commanded_ = false;
    last_command_us_ = clock_.now_us();
    stage_ = OpenStage::first_sip;
    return true;
  }
  if (!p.empty() && is_standard_sip(p[0])) {
    // The robot is still open from an earlier client: close it once, then start over;
    // SIPs already on their way after that are skipped, not taken as wrong answers.
    if (sent_close_) return true;
    if (send(encode_command(Command::close, 1)) == hal::BaseStatus::io_error) {
      done = finish_open(hal::BaseStatus::io_error);
      return true;
    }
    sent_close_ = true;
    sync_step_ = 0;
    sent_step_ = 0xFF;  // SYNC0 again, with a fresh step time-out
    return true;
  }
  answered_wrongly_ = true;
  ++attempt_;
  attempt_started_ = false;
  return true;
}

OpenProgress PioneerSession::advance_open(hal::Micros wait_us) noexcept {
  if (stage_ == OpenStage::finished) return {false, open_status_};
  if (stage_ == OpenStage::idle) return {false, hal::BaseStatus::not_connected};
  const hal::Micros wait_until = clock_.now_us() + std::max<hal::Micros>(wait_us, 0);
  bool pumped = false;
  for (;;) {
    const hal::Micros now = clock_.now_us();
    hal::Micros stage_until = 0;  // when the stage's own time-out falls
    if (stage_ == OpenStage::sync) {
      OpenProgress done{};
      if (sync_step(now, done)) {
        if (!done.pending) return done;
        continue;
      }
      stage_until = step_until_us_;
    } else {
      for (ReadEvent e = reader_.next(); e != ReadEvent::none; e = reader_.next())
        if (e == ReadEvent::packet) handle_packet(reader_.packet());
      if (stage_ == OpenStage::first_sip && state_.sequence != 0) {
        stage_ = OpenStage::config_reply;
        config_until_us_ = std::min(open_deadline_us_, now + config_.config_timeout_us);
      }
      if (stage_ == OpenStage::config_reply && (config_size_ != 0 || now >= config_until_us_)) {
        last_sip_us_ = now;
        return finish_open(hal::BaseStatus::ok);
      }
      if (stage_ == OpenStage::first_sip && now >= open_deadline_us_) return finish_open(hal::BaseStatus::timeout);
      stage_until = stage_ == OpenStage::first_sip ? open_deadline_us_ : config_until_us_;
    }
    if (pumped && now >= wait_until) return {true, hal::BaseStatus::ok};
    const Reply r = pump(std::min(stage_until, wait_until) - now);
    pumped = true;
    if (r == Reply::io_error) return finish_open(hal::BaseStatus::io_error);
  }
}

void PioneerSession::handle_packet(std::span<const std::uint8_t> payload) noexcept {
  // SIPs count from OPEN on: during the handshake's last stages too.
  const bool opening = stage_ == OpenStage::first_sip || stage_ == OpenStage::config_reply;
  if ((!open_ && !opening) || payload.empty()) return;
  if (payload[0] == kConfigReply) {
    ConfigReply c;
    if (decode_config_reply(payload, c) == ConfigError::ok && payload.size() <= config_payload_.size()) {
      std::copy(payload.begin(), payload.end(), config_payload_.begin());
      config_size_ = payload.size();
      ++stats_.configs;
      update_description();
    } else {
      ++stats_.bad_configs;
    }
    return;
  }
  if (!is_standard_sip(payload[0])) {
    ++stats_.other_packets;
    return;
  }
  Sip sip{};
  if (decode_sip(payload, sip) != SipError::ok) {
    ++stats_.bad_sips;
    return;
  }
  ++stats_.sips;
  const hal::Micros now = clock_.now_us();
  interpreter_.apply(sip, now, state_);
  last_sip_us_ = now;
  new_state_ = true;
}

void PioneerSession::fault(const char* reason) noexcept {
  open_ = false;
  motion_commanded_ = false;
  fault_reason_ = reason;
}

ServiceEvent PioneerSession::service(hal::Micros wait_us) noexcept {
  if (!open_) return ServiceEvent::fault;
  new_state_ = false;
  const hal::Micros deadline = clock_.now_us() + std::max<hal::Micros>(wait_us, 0);
  for (;;) {
    for (ReadEvent e = reader_.next(); e != ReadEvent::none; e = reader_.next())
      if (e == ReadEvent::packet) handle_packet(reader_.packet());
    const hal::Micros now = clock_.now_us();
    reader_.expire(now);
    if (new_state_) break;
    const Reply r = pump(now >= deadline ? 0 : deadline - now);
    if (r == Reply::io_error) {
      fault("the link closed (device gone or peer hung up)");
      return ServiceEvent::fault;
    }
    if (r == Reply::none && clock_.now_us() >= deadline) break;
  }
  const hal::Micros now = clock_.now_us();
  if (now - last_sip_us_ > config_.sip_timeout_us) {
    (void)send(encode_command(Command::stop));  // best effort: its receive side may still work
    fault("the robot sent no SIP within the SIP time-out");
    return ServiceEvent::fault;
  }
  if (motion_commanded_ && now - last_command_us_ > config_.command_timeout_us) {
    // The controller went quiet while the robot moves: stop it here, not 2 s later in firmware.
    if (send(encode_command(Command::stop)) == hal::BaseStatus::ok) {
      motion_commanded_ = false;
      ++stats_.watchdog_stops;
    }
  }
  if (open_ && now - last_tx_us_ >= config_.pulse_interval_us) {
    if (send(encode_command(Command::pulse)) == hal::BaseStatus::ok) ++stats_.pulses_sent;
  }
  if (!open_) return ServiceEvent::fault;
  return new_state_ ? ServiceEvent::new_state : ServiceEvent::idle;
}

hal::BaseStatus PioneerSession::enable_motors(bool on) noexcept {
  if (!open_) return hal::BaseStatus::not_connected;
  return send(encode_command(Command::enable, on ? 1 : 0));
}

hal::BaseStatus PioneerSession::set_velocity(float v_mps, float w_radps) noexcept {
  if (!open_) return hal::BaseStatus::not_connected;
  if (!std::isfinite(v_mps) || !std::isfinite(w_radps)) return stop();
  // Clamped to the robot's limits (its model's, bounded by CONFIG); VEL goes in the robot's
  // velocity unit (VelConvFactor mm/s), RVEL in deg/s, as ARIA sends them.
  // A limit of 0 is unknown (a parameter file that gives none): the wire's range bounds it.
  const core::MotionLimits& limits = description_.limits;
  const auto or_wire = [](float limit, double wire) { return limit > 0.0F ? static_cast<double>(limit) : wire; };
  const double v_max_mm_s = or_wire(limits.max_speed_mps, 32.767) * 1000.0;
  const double v_mm_s = std::clamp(static_cast<double>(v_mps) * 1000.0, -v_max_mm_s, v_max_mm_s);
  const std::int32_t v_units = mm_s_to_vel(v_mm_s, params_);
  const std::int32_t w_deg = clamp_round(static_cast<double>(w_radps) * 180.0 / 3.14159265358979323846,
                                         or_wire(limits.max_turn_rate_deg_s, 32767.0));
  hal::BaseStatus s = send(encode_command(Command::vel, v_units));
  if (s == hal::BaseStatus::ok) s = send(encode_command(Command::rvel, w_deg));
  if (s != hal::BaseStatus::ok) return s;
  last_command_us_ = clock_.now_us();
  motion_commanded_ = v_units != 0 || w_deg != 0;
  return s;
}

hal::BaseStatus PioneerSession::stop() noexcept {
  if (!open_) return hal::BaseStatus::not_connected;
  const hal::BaseStatus s = send(encode_command(Command::stop));
  last_command_us_ = clock_.now_us();
  if (s == hal::BaseStatus::ok) motion_commanded_ = false;
  return s;
}

hal::BaseStatus PioneerSession::emergency_stop() noexcept {
  if (!open_) return hal::BaseStatus::not_connected;
  hal::BaseStatus s = send(encode_command(Command::estop));
  if (s == hal::BaseStatus::ok) s = send(encode_command(Command::enable, 0));
  last_command_us_ = clock_.now_us();
  if (s == hal::BaseStatus::ok) motion_commanded_ = false;
  return s;
}

void PioneerSession::close() noexcept {
  if (open_) {
    (void)send(encode_command(Command::stop));
    (void)send(encode_command(Command::enable, 0));
    (void)send(encode_command(Command::close, 1));
  }
  open_ = false;
  motion_commanded_ = false;
}

}  // namespace fastnav::pioneer
