#include "fastnav/host_sim/robot_emulator.hpp"

#include "fastnav/pioneer/commands.hpp"
#include "fastnav/pioneer/robot_params.hpp"
#include "fastnav/pioneer/sip.hpp"
#include "sip_from_model.hpp"

namespace fastnav::host_sim {

namespace {
using pioneer::Command;
using Argument = pioneer::CommandPacket::Argument;

constexpr float kMillimetre = 0.001F;
constexpr int kReadsPerService = 16;  // bounds one pass under a flood of input

std::uint8_t to_u8(std::int64_t v) noexcept { return static_cast<std::uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : v)); }
std::uint16_t to_u16(float v) noexcept {
  const float r = v + 0.5F;
  return static_cast<std::uint16_t>(r <= 0.0F ? 0.0F : (r >= 65535.0F ? 65535.0F : r));
}
float rad_to_deg(float r) noexcept { return r * (180.0F / core::kPi); }
float deg(std::int32_t v) noexcept { return core::deg_to_rad(static_cast<float>(v)); }
float mm(std::int32_t v) noexcept { return static_cast<float>(v) * kMillimetre; }
}  // namespace

const char* to_string(LinkState s) noexcept {
  switch (s) {
    case LinkState::wait_sync0: return "waiting for SYNC0";
    case LinkState::wait_sync1: return "waiting for SYNC1";
    case LinkState::wait_sync2: return "waiting for SYNC2";
    case LinkState::ready: return "waiting for OPEN";
    case LinkState::open: return "open";
  }
  return "?";
}

RobotEmulator::RobotEmulator(PioneerModel& model, hal::ByteStream& stream, EmulatorOptions options)
    : model_(&model), stream_(&stream), options_(std::move(options)) {
  if (options_.sip_period_us <= 0) options_.sip_period_us = 100 * hal::kMicrosPerMilli;
}

void RobotEmulator::reset() noexcept {
  if (state_ == LinkState::open) model_->stop();
  state_ = LinkState::wait_sync0;
  watchdog_tripped_ = false;
  closed_ = false;
  reader_.reset();
}

hal::IoStatus RobotEmulator::service(hal::Micros now_us) noexcept {
  for (int i = 0; i < kReadsPerService && !closed_; ++i) {
    const hal::IoResult r = stream_->read(read_buffer_, 0);
    if (r.status == hal::IoStatus::closed) {
      closed_ = true;
      break;
    }
    if (!r.ok() || r.bytes == 0) break;
    std::span<const std::uint8_t> input{read_buffer_.data(), r.bytes};
    while (!input.empty()) {
      input = input.subspan(reader_.feed(input, now_us));
      for (pioneer::ReadEvent e = reader_.next(); e != pioneer::ReadEvent::none; e = reader_.next()) {
        if (e == pioneer::ReadEvent::packet) handle_packet(reader_.packet(), now_us);
      }
    }
  }
  if (reader_.expire(now_us) == pioneer::ReadEvent::abandoned) {
    for (pioneer::ReadEvent e = reader_.next(); e != pioneer::ReadEvent::none; e = reader_.next()) {
      if (e == pioneer::ReadEvent::packet) handle_packet(reader_.packet(), now_us);
    }
  }
  const pioneer::ReaderStats& stats = reader_.stats();
  counters_.bad_checksums = stats.bad_checksums;
  counters_.bad_lengths = stats.bad_lengths;
  counters_.abandoned = stats.abandoned;
  counters_.junk_bytes = stats.junk_bytes;

  run_watchdog(now_us);
  if (state_ == LinkState::open && now_us >= next_sip_us_) {
    send_sip();
    // One SIP per period; a caller that fell behind gets one now, not a burst.
    next_sip_us_ += options_.sip_period_us;
    if (next_sip_us_ <= now_us) next_sip_us_ = now_us + options_.sip_period_us;
  }
  return closed_ ? hal::IoStatus::closed : hal::IoStatus::ok;
}

void RobotEmulator::run_watchdog(hal::Micros now_us) noexcept {
  if (state_ != LinkState::open || watchdog_tripped_) return;
  if (now_us - last_packet_us_ < options_.watchdog_us) return;
  watchdog_tripped_ = true;
  ++counters_.watchdog_trips;
  model_->stop();
}

void RobotEmulator::handle_packet(std::span<const std::uint8_t> payload, hal::Micros now_us) noexcept {
  if (payload.empty()) return;
  ++counters_.packets;
  last_packet_us_ = now_us;
  watchdog_tripped_ = false;  // the client is back: motion commands count again
  if (state_ == LinkState::open) {
    handle_command(payload, now_us);
  } else {
    handle_handshake(payload[0], payload.size() == 1, now_us);
  }
}

void RobotEmulator::handle_handshake(std::uint8_t command, bool bare, hal::Micros now_us) noexcept {
  const auto sync = [&](pioneer::Sync s) { return bare && command == static_cast<std::uint8_t>(s); };
  if (sync(pioneer::Sync::sync0)) {  // at any point before OPEN a SYNC0 starts over
    send(pioneer::encode_command(static_cast<std::uint8_t>(pioneer::Sync::sync0)));
    state_ = LinkState::wait_sync1;
    return;
  }
  switch (state_) {
    case LinkState::wait_sync1:
      if (sync(pioneer::Sync::sync1)) {
        send(pioneer::encode_command(static_cast<std::uint8_t>(pioneer::Sync::sync1)));
        state_ = LinkState::wait_sync2;
        return;
      }
      break;
    case LinkState::wait_sync2:
      if (sync(pioneer::Sync::sync2)) {
        send(pioneer::encode_sync2_reply({options_.name, options_.robot.robot_class.view(), options_.robot.subclass.view()}));
        ++counters_.handshakes;
        state_ = LinkState::ready;
        return;
      }
      break;
    case LinkState::ready:
      if (command == static_cast<std::uint8_t>(Command::open)) {  // with or without argument
        open_link(now_us);
        return;
      }
      if (command == static_cast<std::uint8_t>(Command::close)) {
        state_ = LinkState::wait_sync0;
        return;
      }
      ++counters_.ignored_before_open;  // ARCOS ignores commands until OPEN
      return;
    case LinkState::wait_sync0:
    case LinkState::open:
      break;
  }
  // Out of sequence: ARCOS restarts the handshake.
  ++counters_.ignored_before_open;
  state_ = LinkState::wait_sync0;
}

void RobotEmulator::open_link(hal::Micros now_us) noexcept {
  state_ = LinkState::open;
  ++counters_.opens;
  watchdog_tripped_ = false;
  last_packet_us_ = now_us;
  // The first SIP goes out at once, so a CONFIG sent with OPEN is answered after it (as
  // AMRISim does in the recording).
  send_sip();
  next_sip_us_ = now_us + options_.sip_period_us;
}

void RobotEmulator::close_link() noexcept {
  model_->stop();
  state_ = LinkState::wait_sync0;
  ++counters_.closes;
}

void RobotEmulator::handle_command(std::span<const std::uint8_t> payload, hal::Micros /*now_us*/) noexcept {
  const pioneer::CommandPacket c = pioneer::parse_command(payload);
  const bool integer = c.argument == Argument::integer;
  const std::int32_t v = c.value;
  PioneerModel& m = *model_;
  const auto need_integer = [&]() {
    if (!integer) ++counters_.malformed_commands;
    return integer;
  };
  switch (static_cast<Command>(c.command)) {
    case Command::pulse: return;  // SYNC0's bytes: while open they only keep the link alive
    case Command::open: return;   // already open
    case Command::close: close_link(); return;
    case Command::enable: if (need_integer()) m.set_motors_enabled(v != 0); return;
    case Command::seta:
      if (need_integer()) (v >= 0 ? m.set_trans_accel(mm(v)) : m.set_trans_decel(mm(-v)));
      return;
    case Command::setv: if (need_integer()) m.set_max_speed(mm(v)); return;
    case Command::seto: m.reset_odometry(); return;
    case Command::setrv: if (need_integer()) m.set_max_turn_rate(deg(v)); return;
    case Command::vel:  // in the robot's velocity unit (VelConvFactor mm/s), as ARIA sends it
      if (need_integer()) m.command_velocity(static_cast<float>(pioneer::vel_to_mm_s(v, options_.robot)) * kMillimetre);
      return;
    case Command::head: if (need_integer()) m.command_heading(deg(v)); return;
    case Command::dhead: if (need_integer()) m.command_turn_by(deg(v)); return;
    case Command::config: send_config(); return;
    case Command::rvel: if (need_integer()) m.command_rot_velocity(deg(v)); return;
    case Command::setra:
      if (need_integer()) (v >= 0 ? m.set_rot_accel(deg(v)) : m.set_rot_decel(deg(-v)));
      return;
    case Command::sonar: if (need_integer()) m.set_sonar_enabled(v != 0); return;
    case Command::stop: m.stop(); return;
    case Command::vel2: {
      // Two signed bytes, low right, high left, in Vel2Divisor units; the sign byte is moot.
      if (!integer || payload.size() < 4) {
        ++counters_.malformed_commands;
        return;
      }
      const auto right = static_cast<std::int8_t>(payload[2]);
      const auto left = static_cast<std::int8_t>(payload[3]);
      m.command_wheels(static_cast<float>(pioneer::vel2_to_mm_s(left, options_.robot)) * kMillimetre,
                       static_cast<float>(pioneer::vel2_to_mm_s(right, options_.robot)) * kMillimetre);
      return;
    }
    case Command::bumpstall:
      if (need_integer() && v >= 0 && v <= 3) m.set_bump_stall(static_cast<BumpStall>(v));
      return;
    case Command::sonarcycle:
      if (need_integer() && v > 0) m.set_sonar_cycle_us(static_cast<hal::Micros>(v) * hal::kMicrosPerMilli);
      return;
    case Command::estop: m.emergency_stop(); return;
    case Command::batteryinfo: return;  // AMRISim answers nothing either; the SIP carries the voltage
    default: ++counters_.unknown_commands; return;
  }
}

void RobotEmulator::send(const pioneer::Frame& frame) noexcept {
  if (frame.empty() || closed_) return;
  const hal::IoResult r = stream_->write(frame.view(), options_.write_timeout_us);
  if (r.ok() && r.bytes == frame.size) return;
  ++counters_.write_failures;
  if (r.status == hal::IoStatus::closed) closed_ = true;
}

void RobotEmulator::send_sip() noexcept {
  std::array<SonarShot, kRingSonars> shots{};
  const std::size_t n = model_->take_sonar(shots);
  const pioneer::Sip sip = sip_from_model(*model_, std::span<const SonarShot>{shots.data(), n}, options_.robot);
  send(pioneer::encode_sip(sip));
  ++counters_.sips_sent;
}

void RobotEmulator::send_config() noexcept {
  const PioneerModel& m = *model_;
  const MotionLimits& top = m.params().limits;
  pioneer::ConfigReply c;
  c.name = options_.name;
  c.robot_type = options_.robot.robot_class.view();
  c.subtype = options_.robot.subclass.view();
  const core::SonarRing& ring = m.params().robot.sonars;
  c.front_sonar = ring.count > 0 ? 1 : 0;
  c.rear_sonar = ring.has_rear() ? 1 : 0;
  c.front_bumps = options_.robot.front_bumpers;
  c.rear_bumps = options_.robot.rear_bumpers;
  c.rot_veltop = to_u16(rad_to_deg(top.max_turn_rate_radps));
  c.trans_veltop = to_u16(top.max_speed_mps * 1000.0F);
  c.rot_accel_top = to_u16(rad_to_deg(top.max_rot_accel_radps2));
  c.trans_accel_top = to_u16(top.max_accel_mps2 * 1000.0F);
  c.sip_cycle = to_u8(options_.sip_period_us / hal::kMicrosPerMilli);
  c.watchdog = to_u16(static_cast<float>(options_.watchdog_us / hal::kMicrosPerMilli));
  c.rot_vel_max = to_u16(rad_to_deg(m.max_turn_rate_radps()));
  c.trans_vel_max = to_u16(m.max_speed_mps() * 1000.0F);
  c.rot_accel = to_u16(rad_to_deg(m.rot_accel_radps2()));
  c.rot_decel = to_u16(rad_to_deg(m.rot_decel_radps2()));
  c.trans_accel = to_u16(m.trans_accel_mps2() * 1000.0F);
  c.trans_decel = to_u16(m.trans_decel_mps2() * 1000.0F);
  c.sonar_cycle = to_u8(m.sonar_cycle_us() / hal::kMicrosPerMilli);
  send(pioneer::encode_config_reply(c));
}

}  // namespace fastnav::host_sim
