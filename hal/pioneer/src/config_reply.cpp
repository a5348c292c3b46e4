// The CONFIG reply (type 0x20). The wire order is ARIA's ArRobotConfigPacketReader's, checked
// byte for byte against AMRISim's packet in the recorded session. One field list drives both
// directions, so the encoder and decoder cannot drift apart.
#include "fastnav/pioneer/sip.hpp"

#include "byte_cursor.hpp"

namespace fastnav::pioneer {
namespace {

// Hands every field, in wire order, to `io` (a FieldWriter or FieldReader). The call to
// optional_from_here() marks where the fields that older firmware may leave out begin.
template <typename Io, typename Config>
void visit_config_fields(Io& io, Config& c) noexcept {
  io.str(c.robot_type);
  io.str(c.subtype);
  io.str(c.serial);
  io.u8(c.four_mots);
  io.u16(c.rot_veltop);
  io.u16(c.trans_veltop);
  io.u16(c.rot_accel_top);
  io.u16(c.trans_accel_top);
  io.u16(c.pwm_max);
  io.str(c.name);
  io.u8(c.sip_cycle);
  io.u8(c.host_baud);
  io.u8(c.aux_baud);
  io.u16(c.gripper);
  io.u16(c.front_sonar);
  io.u8(c.rear_sonar);
  io.u16(c.low_battery);
  io.u16(c.rev_count);
  io.u16(c.watchdog);
  io.u8(c.normal_mpacs);
  io.u16(c.stall_val);
  io.u16(c.stall_count);
  io.u16(c.joy_vel);
  io.u16(c.joy_rot_vel);
  io.u16(c.rot_vel_max);
  io.u16(c.trans_vel_max);
  io.u16(c.rot_accel);
  io.u16(c.rot_decel);
  io.u16(c.rot_kp);
  io.u16(c.rot_kv);
  io.u16(c.rot_ki);
  io.u16(c.trans_accel);
  io.u16(c.trans_decel);
  io.u16(c.trans_kp);
  io.u16(c.trans_kv);
  io.u16(c.trans_ki);
  io.u8(c.front_bumps);
  io.u8(c.rear_bumps);
  io.u8(c.charger);
  io.u8(c.sonar_cycle);
  io.u8(c.reset_baud);
  io.u8(c.gyro_type);
  io.s16(c.drift_factor);
  io.u8(c.aux2_baud);
  io.u8(c.aux3_baud);
  io.u16(c.ticks_mm);
  io.u16(c.shutdown_voltage);
  io.str(c.firmware_version);
  io.optional_from_here();
  io.u16(c.gyro_cw);
  io.u16(c.gyro_ccw);
  io.u8(c.kinematics_delay);
  io.u16(c.lat_vel_top);
  io.u16(c.lat_accel_top);
  io.u16(c.lat_vel_max);
  io.u16(c.lat_accel);
  io.u16(c.lat_decel);
  io.u16(c.powerbot_charge_threshold);
}

struct FieldWriter {
  detail::ByteWriter& out;
  void u8(const std::uint8_t& v) noexcept { out.u8(v); }
  void u16(const std::uint16_t& v) noexcept { out.u16(v); }
  void s16(const std::int16_t& v) noexcept { out.s16(v); }
  void str(const std::string_view& v) noexcept { out.cstring(v); }
  void optional_from_here() noexcept {}
};

// Required fields must be there; an optional field is read only if bytes remain (ARIA reads
// zeros past the end). A field cut in half fails the cursor either way.
struct FieldReader {
  detail::ByteReader& in;
  bool optional = false;
  bool present() const noexcept { return !optional || in.remaining() > 0; }
  void u8(std::uint8_t& v) noexcept {
    if (present()) v = in.u8();
  }
  void u16(std::uint16_t& v) noexcept {
    if (present()) v = in.u16();
  }
  void s16(std::int16_t& v) noexcept {
    if (present()) v = in.s16();
  }
  void str(std::string_view& v) noexcept { v = in.cstring(); }
  void optional_from_here() noexcept { optional = true; }
};

}  // namespace

Frame encode_config_reply(const ConfigReply& config) noexcept {
  std::array<std::uint8_t, kMaxPayload> buffer{};
  detail::ByteWriter out(buffer);
  out.u8(kConfigReply);
  FieldWriter writer{out};
  visit_config_fields(writer, config);
  if (!out.ok()) return {};
  return encode(out.written());
}

ConfigError decode_config_reply(std::span<const std::uint8_t> payload, ConfigReply& out) noexcept {
  if (payload.empty() || payload[0] != kConfigReply) return ConfigError::not_a_config;
  detail::ByteReader in(payload.subspan(1));
  ConfigReply c;  // the optional fields' defaults are 0, what ARIA reads when they are absent
  FieldReader reader{in};
  visit_config_fields(reader, c);
  if (!in.ok()) return ConfigError::truncated;
  out = c;
  return ConfigError::ok;
}

}  // namespace fastnav::pioneer
