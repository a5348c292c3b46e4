// The CONFIG reply (type 0x20). The wire order is ARIA's ArRobotConfigPacketReader's, checked
// byte for byte against AMRISim's packet in the recorded session. One field list drives both
// directions (and names the fields for reports), so the encoder and decoder cannot drift apart.
#include "fastnav/pioneer/sip.hpp"

#include "byte_cursor.hpp"

namespace fastnav::pioneer {
namespace {

// Hands every field, in wire order, to `io` (a FieldWriter or FieldReader). The call to
// optional_from_here() marks where the fields that older firmware may leave out begin.
template <typename Io, typename Config>
void visit_config_fields(Io& io, Config& c) noexcept {
  io.str("robot_type", c.robot_type);
  io.str("subtype", c.subtype);
  io.str("serial", c.serial);
  io.u8("four_mots", c.four_mots);
  io.u16("rot_veltop", c.rot_veltop);
  io.u16("trans_veltop", c.trans_veltop);
  io.u16("rot_accel_top", c.rot_accel_top);
  io.u16("trans_accel_top", c.trans_accel_top);
  io.u16("pwm_max", c.pwm_max);
  io.str("name", c.name);
  io.u8("sip_cycle", c.sip_cycle);
  io.u8("host_baud", c.host_baud);
  io.u8("aux_baud", c.aux_baud);
  io.u16("gripper", c.gripper);
  io.u16("front_sonar", c.front_sonar);
  io.u8("rear_sonar", c.rear_sonar);
  io.u16("low_battery", c.low_battery);
  io.u16("rev_count", c.rev_count);
  io.u16("watchdog", c.watchdog);
  io.u8("normal_mpacs", c.normal_mpacs);
  io.u16("stall_val", c.stall_val);
  io.u16("stall_count", c.stall_count);
  io.u16("joy_vel", c.joy_vel);
  io.u16("joy_rot_vel", c.joy_rot_vel);
  io.u16("rot_vel_max", c.rot_vel_max);
  io.u16("trans_vel_max", c.trans_vel_max);
  io.u16("rot_accel", c.rot_accel);
  io.u16("rot_decel", c.rot_decel);
  io.u16("rot_kp", c.rot_kp);
  io.u16("rot_kv", c.rot_kv);
  io.u16("rot_ki", c.rot_ki);
  io.u16("trans_accel", c.trans_accel);
  io.u16("trans_decel", c.trans_decel);
  io.u16("trans_kp", c.trans_kp);
  io.u16("trans_kv", c.trans_kv);
  io.u16("trans_ki", c.trans_ki);
  io.u8("front_bumps", c.front_bumps);
  io.u8("rear_bumps", c.rear_bumps);
  io.u8("charger", c.charger);
  io.u8("sonar_cycle", c.sonar_cycle);
  io.u8("reset_baud", c.reset_baud);
  io.u8("gyro_type", c.gyro_type);
  io.s16("drift_factor", c.drift_factor);
  io.u8("aux2_baud", c.aux2_baud);
  io.u8("aux3_baud", c.aux3_baud);
  io.u16("ticks_mm", c.ticks_mm);
  io.u16("shutdown_voltage", c.shutdown_voltage);
  io.str("firmware_version", c.firmware_version);
  io.optional_from_here();
  io.u16("gyro_cw", c.gyro_cw);
  io.u16("gyro_ccw", c.gyro_ccw);
  io.u8("kinematics_delay", c.kinematics_delay);
  io.u16("lat_vel_top", c.lat_vel_top);
  io.u16("lat_accel_top", c.lat_accel_top);
  io.u16("lat_vel_max", c.lat_vel_max);
  io.u16("lat_accel", c.lat_accel);
  io.u16("lat_decel", c.lat_decel);
  io.u16("powerbot_charge_threshold", c.powerbot_charge_threshold);
}

struct FieldWriter {
  detail::ByteWriter& out;
  void u8(const char*, const std::uint8_t& v) noexcept { out.u8(v); }
  void u16(const char*, const std::uint16_t& v) noexcept { out.u16(v); }
  void s16(const char*, const std::int16_t& v) noexcept { out.s16(v); }
  void str(const char*, const std::string_view& v) noexcept { out.cstring(v); }
  void optional_from_here() noexcept {}
};

struct FieldNamer {
  ConfigFieldSink sink;
  void* context;
  void u8(const char* name, const std::uint8_t& v) noexcept { sink(context, name, v, {}, false); }
  void u16(const char* name, const std::uint16_t& v) noexcept { sink(context, name, v, {}, false); }
  void s16(const char* name, const std::int16_t& v) noexcept { sink(context, name, v, {}, false); }
  void str(const char* name, const std::string_view& v) noexcept { sink(context, name, 0, v, true); }
  void optional_from_here() noexcept {}
};

// Required fields must be there; an optional field is read only if bytes remain (ARIA reads
// zeros past the end). A field cut in half fails the cursor either way.
struct FieldReader {
  detail::ByteReader& in;
  bool optional = false;
  bool present() const noexcept { return !optional || in.remaining() > 0; }
  void u8(const char*, std::uint8_t& v) noexcept {
    if (present()) v = in.u8();
  }
  void u16(const char*, std::uint16_t& v) noexcept {
    if (present()) v = in.u16();
  }
  void s16(const char*, std::int16_t& v) noexcept {
    if (present()) v = in.s16();
  }
  void str(const char*, std::string_view& v) noexcept { v = in.cstring(); }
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

void visit_config_reply(const ConfigReply& config, ConfigFieldSink sink, void* context) noexcept {
  FieldNamer namer{sink, context};
  visit_config_fields(namer, config);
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
