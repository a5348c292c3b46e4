#include "fastnav/bridge/telemetry.hpp"

#include <algorithm>
#include <cmath>

#include "fastnav/pioneer/sip.hpp"

namespace fastnav::bridge {
namespace {

constexpr std::int32_t kInt24Min = -(1 << 23);
constexpr std::int32_t kInt24Max = (1 << 23) - 1;
constexpr double kPi = 3.14159265358979323846;

std::int32_t saturate(double v, std::int32_t lo, std::int32_t hi) noexcept {
  if (!std::isfinite(v)) return 0;
  return static_cast<std::int32_t>(std::clamp(std::lround(v), static_cast<long>(lo), static_cast<long>(hi)));
}

void put24(std::uint8_t* p, std::int32_t v) noexcept {
  const auto u = static_cast<std::uint32_t>(v);
  p[0] = static_cast<std::uint8_t>(u & 0xFFU);
  p[1] = static_cast<std::uint8_t>((u >> 8U) & 0xFFU);
  p[2] = static_cast<std::uint8_t>((u >> 16U) & 0xFFU);
}
void put16(std::uint8_t* p, std::int32_t v) noexcept {
  const auto u = static_cast<std::uint32_t>(v);
  p[0] = static_cast<std::uint8_t>(u & 0xFFU);
  p[1] = static_cast<std::uint8_t>((u >> 8U) & 0xFFU);
}
std::int32_t get24(const std::uint8_t* p) noexcept {
  std::uint32_t u = p[0] | (static_cast<std::uint32_t>(p[1]) << 8U) | (static_cast<std::uint32_t>(p[2]) << 16U);
  if ((u & 0x800000U) != 0) u |= 0xFF000000U;
  return static_cast<std::int32_t>(u);
}
std::int32_t get16(const std::uint8_t* p) noexcept {
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(p[0] | (p[1] << 8U)));
}

hal::CanFrame frame(std::uint32_t id, bool extended) noexcept {
  hal::CanFrame f;
  f.id = id;
  f.extended = extended;
  f.length = 8;
  return f;
}

}  // namespace

const char* to_string(NavigatorState s) noexcept {
  switch (s) {
    case NavigatorState::idle: return "idle";
    case NavigatorState::plan: return "plan";
    case NavigatorState::follow: return "follow";
    case NavigatorState::replan: return "replan";
    case NavigatorState::recover: return "recover";
    case NavigatorState::arrived: return "arrived";
    case NavigatorState::unreachable: return "unreachable";
    case NavigatorState::fault: return "fault";
    case NavigatorState::unknown: return "unknown";
  }
  return "unknown";
}

TelemetryFrames encode_telemetry(const Telemetry& t, std::uint32_t base_id, bool extended) noexcept {
  TelemetryFrames f{frame(base_id, extended), frame(base_id + 1, extended), frame(base_id + 2, extended)};
  put24(&f[0].data[0], saturate(static_cast<double>(t.x_m) * 1000.0, kInt24Min + 1, kInt24Max));
  put24(&f[0].data[3], saturate(static_cast<double>(t.y_m) * 1000.0, kInt24Min + 1, kInt24Max));
  put16(&f[0].data[6], saturate(static_cast<double>(t.heading_rad) / kPi * 32768.0, -32768, 32767));
  put16(&f[1].data[0], saturate(static_cast<double>(t.v_mps) * 1000.0, -32768, 32767));
  put16(&f[1].data[2], saturate(static_cast<double>(t.w_radps) * 1000.0, -32768, 32767));
  f[1].data[4] = t.flags;
  f[1].data[5] = static_cast<std::uint8_t>(saturate(static_cast<double>(t.battery_v) * 10.0, 0, 255));
  f[1].data[6] = t.sequence;
  f[1].data[7] = t.sip_age_us < 0 ? 255 : static_cast<std::uint8_t>(saturate(static_cast<double>(t.sip_age_us) / 10000.0, 0, 255));
  f[2].data[0] = static_cast<std::uint8_t>(t.state);
  f[2].data[1] = t.sequence;
  put24(&f[2].data[2], t.has_goal ? saturate(static_cast<double>(t.goal_x_m) * 1000.0, kInt24Min + 1, kInt24Max) : kInt24Min);
  put24(&f[2].data[5], t.has_goal ? saturate(static_cast<double>(t.goal_y_m) * 1000.0, kInt24Min + 1, kInt24Max) : kInt24Min);
  return f;
}

bool TelemetryDecoder::on_frame(const hal::CanFrame& f, Telemetry& out) noexcept {
  if (f.error || f.remote || f.extended != extended_ || f.id < base_ || f.id > base_ + 2) return false;
  ++stats_.frames;
  if (f.length != 8) {
    ++stats_.malformed;
    return false;
  }
  const std::uint32_t which = f.id - base_;
  const std::uint8_t* d = f.data.data();
  if (which == 0) {
    if (have_ != Have::nothing) ++stats_.broken;
    partial_ = Telemetry{};
    partial_.x_m = static_cast<float>(get24(d)) / 1000.0F;
    partial_.y_m = static_cast<float>(get24(d + 3)) / 1000.0F;
    partial_.heading_rad = static_cast<float>(get16(d + 6) * kPi / 32768.0);
    have_ = Have::pose;
    return false;
  }
  if (which == 1) {
    if (have_ != Have::pose) {
      ++stats_.broken;
      have_ = Have::nothing;
      return false;
    }
    partial_.v_mps = static_cast<float>(get16(d)) / 1000.0F;
    partial_.w_radps = static_cast<float>(get16(d + 2)) / 1000.0F;
    partial_.flags = d[4];
    partial_.battery_v = static_cast<float>(d[5]) / 10.0F;
    partial_.sequence = d[6];
    partial_.sip_age_us = d[7] == 255 ? -1 : static_cast<hal::Micros>(d[7]) * 10000;
    have_ = Have::motion;
    return false;
  }
  if (have_ != Have::motion || d[1] != partial_.sequence) {
    ++stats_.broken;
    have_ = Have::nothing;
    return false;
  }
  partial_.state = static_cast<NavigatorState>(d[0]);
  if (d[0] > static_cast<std::uint8_t>(NavigatorState::fault)) partial_.state = NavigatorState::unknown;
  const std::int32_t gx = get24(d + 2), gy = get24(d + 5);
  partial_.has_goal = !(gx == kInt24Min && gy == kInt24Min);
  partial_.goal_x_m = partial_.has_goal ? static_cast<float>(gx) / 1000.0F : 0.0F;
  partial_.goal_y_m = partial_.has_goal ? static_cast<float>(gy) / 1000.0F : 0.0F;
  have_ = Have::nothing;
  ++stats_.records;
  out = partial_;
  return true;
}

void SipWatcher::feed(std::span<const std::uint8_t> bytes, hal::Micros now_us) noexcept {
  while (!bytes.empty()) {
    const std::size_t took = reader_.feed(bytes, now_us);
    bytes = bytes.subspan(took);
    for (;;) {
      const pioneer::ReadEvent e = reader_.next();
      if (e == pioneer::ReadEvent::none) break;
      if (e != pioneer::ReadEvent::packet) continue;
      pioneer::Identity id;
      if (!fixed_ && pioneer::decode_sync2_reply(reader_.packet(), id)) {
        // The robot names itself: its own factors from now on (none for a robot the table lacks).
        const pioneer::RobotParams* p = pioneer::find_robot(id.robot_class, id.subclass);
        known_ = p != nullptr;
        if (known_) interpreter_.set_params(*p);
        interpreter_.reset();
        continue;
      }
      pioneer::Sip sip;
      if (!known_ || pioneer::decode_sip(reader_.packet(), sip) != pioneer::SipError::ok) continue;
      interpreter_.apply(sip, now_us, state_);
      ++sips_;
    }
    if (took == 0) break;  // cannot happen after next() drained it; never spin
  }
}

Telemetry telemetry_from_state(const hal::RobotState& s, hal::Micros now_us) noexcept {
  Telemetry t;
  t.x_m = s.odometry.position.x();
  t.y_m = s.odometry.position.y();
  t.heading_rad = s.odometry.heading;
  t.v_mps = 0.5F * (s.left_wheel_mps + s.right_wheel_mps);
  t.w_radps = s.turn_rate_radps;  // from the wheels with the robot's own DiffConvFactor
  t.flags = static_cast<std::uint8_t>((s.motors_enabled ? kMotorsEnabled : 0) | (s.emergency_stopped ? kEmergencyStopped : 0) |
                                      (s.left_stall ? kLeftStall : 0) | (s.right_stall ? kRightStall : 0) |
                                      (s.moving ? kMoving : 0) |
                                      ((s.front_bumpers | s.rear_bumpers) != 0 ? kBumped : 0));
  t.sip_age_us = s.stamp_us < 0 ? -1 : now_us - s.stamp_us;
  if (t.sip_age_us >= 0 && t.sip_age_us < hal::kMicrosPerSecond) t.flags |= kLinkUp;
  t.battery_v = s.battery_v;
  return t;
}

}  // namespace fastnav::bridge
