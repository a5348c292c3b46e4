// The SIP and the SYNC2 identity reply (PROTOCOL.md, "Standard SIP", "Handshake").
#include "fastnav/pioneer/sip.hpp"

#include <algorithm>

#include "byte_cursor.hpp"

namespace fastnav::pioneer {
namespace {

// Sizes of the tail fields after the sonar list, in wire order (SipTail's order).
constexpr std::array<std::uint8_t, kSipTailFieldCount> kTailFieldSizes{1, 1, 1, 1, 1, 2, 1, 2, 2};

void read_tail_field(detail::ByteReader& in, SipTail& t, std::size_t index) noexcept {
  switch (index) {
    case 0: t.grip_state = in.u8(); break;
    case 1: t.anport = in.u8(); break;
    case 2: t.analog = in.u8(); break;
    case 3: t.digin = in.u8(); break;
    case 4: t.digout = in.u8(); break;
    case 5: t.battery_x10 = in.u16(); break;
    case 6: t.charge_state = in.u8(); break;
    case 7: t.rot_vel = in.s16(); break;
    default: t.fault_flags = in.u16(); break;
  }
}

void write_tail_field(detail::ByteWriter& out, const SipTail& t, std::size_t index) noexcept {
  switch (index) {
    case 0: out.u8(t.grip_state); break;
    case 1: out.u8(t.anport); break;
    case 2: out.u8(t.analog); break;
    case 3: out.u8(t.digin); break;
    case 4: out.u8(t.digout); break;
    case 5: out.u16(t.battery_x10); break;
    case 6: out.u8(t.charge_state); break;
    case 7: out.s16(t.rot_vel); break;
    default: out.u16(t.fault_flags); break;
  }
}

}  // namespace

SipError decode_sip(std::span<const std::uint8_t> payload, Sip& out) noexcept {
  if (payload.empty() || !is_standard_sip(payload[0])) return SipError::not_a_sip;
  detail::ByteReader in(payload);
  Sip s;
  s.moving = in.u8() == kSipMoving;
  s.xpos = in.u16();
  s.ypos = in.u16();
  s.thpos = in.s16();
  s.left_vel = in.s16();
  s.right_vel = in.s16();
  s.battery = in.u8();
  s.stall_bumpers = in.u16();
  s.control = in.s16();
  s.flags = in.u16();
  s.compass = in.u8();
  s.sonar_count = in.u8();
  if (!in.ok()) return SipError::truncated;
  if (s.sonar_count > kMaxSipSonars) return SipError::too_many_sonars;
  for (std::size_t i = 0; i < s.sonar_count; ++i) {
    s.sonars[i].number = in.u8();
    s.sonars[i].range = in.u16();
  }
  if (!in.ok()) return SipError::truncated;

  while (s.tail_fields < kSipTailFieldCount && in.remaining() > 0) {
    if (in.remaining() < kTailFieldSizes[s.tail_fields]) return SipError::truncated;
    read_tail_field(in, s.tail, s.tail_fields);
    ++s.tail_fields;
  }
  const auto extra = in.bytes(in.remaining());  // at most kMaxSipTailExtra by the sizes above
  std::copy(extra.begin(), extra.end(), s.tail_extra.begin());
  s.tail_extra_size = static_cast<std::uint8_t>(extra.size());
  out = s;
  return SipError::ok;
}

Frame encode_sip(const Sip& sip) noexcept {
  if (sip.sonar_count > kMaxSipSonars || sip.tail_fields > kSipTailFieldCount ||
      sip.tail_extra_size > kMaxSipTailExtra || (sip.tail_extra_size > 0 && sip.tail_fields < kSipTailFieldCount)) {
    return {};
  }
  std::array<std::uint8_t, kMaxPayload> buffer{};
  detail::ByteWriter out(buffer);
  out.u8(sip.moving ? kSipMoving : kSipStopped);
  out.u16(sip.xpos);
  out.u16(sip.ypos);
  out.s16(sip.thpos);
  out.s16(sip.left_vel);
  out.s16(sip.right_vel);
  out.u8(sip.battery);
  out.u16(sip.stall_bumpers);
  out.s16(sip.control);
  out.u16(sip.flags);
  out.u8(sip.compass);
  out.u8(sip.sonar_count);
  for (std::size_t i = 0; i < sip.sonar_count; ++i) {
    out.u8(sip.sonars[i].number);
    out.u16(sip.sonars[i].range);
  }
  for (std::size_t i = 0; i < sip.tail_fields; ++i) write_tail_field(out, sip.tail, i);
  out.bytes(std::span<const std::uint8_t>(sip.tail_extra.data(), sip.tail_extra_size));
  if (!out.ok()) return {};
  return encode(out.written());
}

Frame encode_sync2_reply(const Identity& id) noexcept {
  std::array<std::uint8_t, kMaxPayload> buffer{};
  detail::ByteWriter out(buffer);
  out.u8(kSync2Reply);
  out.cstring(id.name);
  out.cstring(id.robot_class);
  out.cstring(id.subclass);
  if (!out.ok()) return {};
  return encode(out.written());
}

bool decode_sync2_reply(std::span<const std::uint8_t> payload, Identity& out) noexcept {
  detail::ByteReader in(payload);
  if (in.u8() != kSync2Reply) return false;
  Identity id;
  id.name = in.cstring();
  id.robot_class = in.cstring();
  id.subclass = in.cstring();
  if (!in.ok()) return false;
  out = id;
  return true;
}

}  // namespace fastnav::pioneer
