// Framing, the checksum and command arguments (PROTOCOL.md, "Framing", "Command arguments").
#include "fastnav/pioneer/packet.hpp"

#include <algorithm>

#include "byte_cursor.hpp"

namespace fastnav::pioneer {

std::uint16_t checksum(std::span<const std::uint8_t> payload) noexcept {
  std::uint32_t sum = 0;
  std::size_t i = 0;
  for (; i + 1 < payload.size(); i += 2) {
    sum = (sum + (static_cast<std::uint32_t>(payload[i]) << 8U) + payload[i + 1]) & 0xFFFFU;
  }
  if (i < payload.size()) sum ^= payload[i];
  return static_cast<std::uint16_t>(sum);
}

Frame encode(std::span<const std::uint8_t> payload) noexcept {
  Frame f;
  if (payload.empty() || payload.size() > kMaxPayload) return f;
  f.bytes[0] = kHeader0;
  f.bytes[1] = kHeader1;
  f.bytes[2] = static_cast<std::uint8_t>(payload.size() + 2);
  std::copy(payload.begin(), payload.end(), f.bytes.begin() + 3);
  const std::uint16_t chk = checksum(payload);
  f.bytes[3 + payload.size()] = static_cast<std::uint8_t>(chk >> 8U);
  f.bytes[4 + payload.size()] = static_cast<std::uint8_t>(chk & 0xFFU);
  f.size = payload.size() + 5;
  return f;
}

Frame encode_command(std::uint8_t command) noexcept {
  const std::array<std::uint8_t, 1> payload{command};
  return encode(payload);
}

Frame encode_command(std::uint8_t command, std::int32_t value) noexcept {
  // In 64 bits, so that negating INT32_MIN is defined.
  const std::int64_t magnitude = std::min<std::int64_t>(value < 0 ? -std::int64_t{value} : value, kMaxArgMagnitude);
  const auto m = static_cast<std::uint16_t>(magnitude);
  const std::array<std::uint8_t, 4> payload{command, value < 0 ? kArgNegative : kArgPositive,
                                            static_cast<std::uint8_t>(m & 0xFFU), static_cast<std::uint8_t>(m >> 8U)};
  return encode(payload);
}

Frame encode_command(Command c, std::int32_t value) noexcept {
  return encode_command(static_cast<std::uint8_t>(c), value);
}

Frame encode_command(std::uint8_t command, std::string_view text) noexcept {
  const std::string_view cut = text.substr(0, std::min(text.size(), kMaxArgString));
  std::array<std::uint8_t, kMaxPayload> payload{};
  std::size_t n = 0;
  payload[n++] = command;
  payload[n++] = kArgString;
  payload[n++] = static_cast<std::uint8_t>(cut.size());
  for (const char ch : cut) payload[n++] = static_cast<std::uint8_t>(ch);
  payload[n++] = 0;  // ARIA's trailing NUL
  return encode(std::span<const std::uint8_t>(payload.data(), n));
}

Frame encode_command(Command c, std::string_view text) noexcept {
  return encode_command(static_cast<std::uint8_t>(c), text);
}

CommandPacket parse_command(std::span<const std::uint8_t> payload) noexcept {
  CommandPacket out;
  if (payload.empty()) {
    out.argument = CommandPacket::Argument::malformed;
    return out;
  }
  out.command = payload[0];
  if (payload.size() == 1) return out;

  detail::ByteReader in(payload.subspan(1));
  const std::uint8_t type = in.u8();
  if (type == kArgPositive || type == kArgNegative) {
    const std::uint16_t magnitude = in.u16();
    if (!in.ok() || in.remaining() != 0) {
      out.argument = CommandPacket::Argument::malformed;
      return out;
    }
    out.argument = CommandPacket::Argument::integer;
    out.value = type == kArgNegative ? -std::int32_t{magnitude} : std::int32_t{magnitude};
    return out;
  }
  if (type == kArgString) {
    const std::uint8_t length = in.u8();
    const auto chars = in.bytes(length);
    const bool nul_only_after = in.remaining() == 0 || (in.remaining() == 1 && in.u8() == 0);
    if (!in.ok() || !nul_only_after) {
      out.argument = CommandPacket::Argument::malformed;
      return out;
    }
    out.argument = CommandPacket::Argument::string;
    out.text = std::string_view(reinterpret_cast<const char*>(chars.data()), chars.size());
    return out;
  }
  out.argument = CommandPacket::Argument::malformed;
  return out;
}

}  // namespace fastnav::pioneer
