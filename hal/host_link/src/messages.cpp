#include "fastnav/host_link/messages.hpp"

#include <algorithm>
#include <initializer_list>

namespace fastnav::host_link {
namespace {

// A little-endian writer into a fixed payload buffer.
class Writer {
 public:
  void u8(std::uint8_t v) noexcept { bytes_[size_++] = v; }
  void u16(std::uint16_t v) noexcept {
    u8(static_cast<std::uint8_t>(v & 0xFFU));
    u8(static_cast<std::uint8_t>(v >> 8U));
  }
  void u32(std::uint32_t v) noexcept {
    u16(static_cast<std::uint16_t>(v & 0xFFFFU));
    u16(static_cast<std::uint16_t>(v >> 16U));
  }
  void i16(std::int16_t v) noexcept { u16(static_cast<std::uint16_t>(v)); }
  void i32(std::int32_t v) noexcept { u32(static_cast<std::uint32_t>(v)); }
  void bytes(std::span<const std::uint8_t> b) noexcept {
    std::copy(b.begin(), b.end(), bytes_.begin() + static_cast<std::ptrdiff_t>(size_));
    size_ += b.size();
  }
  std::span<const std::uint8_t> view() const noexcept { return {bytes_.data(), size_}; }

 private:
  std::array<std::uint8_t, kMaxPayload> bytes_{};
  std::size_t size_ = 0;
};

// A little-endian reader over a payload whose length the caller has checked.
class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> p) noexcept : p_(p) {}
  std::uint8_t u8() noexcept { return p_[at_++]; }
  std::uint16_t u16() noexcept {
    const std::uint16_t lo = u8();
    return static_cast<std::uint16_t>(lo | static_cast<std::uint16_t>(u8() << 8U));
  }
  std::uint32_t u32() noexcept {
    const std::uint32_t lo = u16();
    return lo | (static_cast<std::uint32_t>(u16()) << 16U);
  }
  std::int16_t i16() noexcept { return static_cast<std::int16_t>(u16()); }
  std::int32_t i32() noexcept { return static_cast<std::int32_t>(u32()); }
  std::span<const std::uint8_t> rest() const noexcept { return p_.subspan(at_); }

 private:
  std::span<const std::uint8_t> p_;
  std::size_t at_ = 0;
};

constexpr std::size_t kPoseSize = 10;
constexpr std::size_t kStatusFixedSize = 1 + kPoseSize + 8 + 4 + 4 + 2 + 2 + 4 + 1;

Frame frame(MessageType t, std::uint8_t seq, const Writer& w) noexcept {
  return encode_frame(static_cast<std::uint8_t>(t), seq, w.view());
}
Frame empty_message(MessageType t, std::uint8_t seq) noexcept {
  return encode_frame(static_cast<std::uint8_t>(t), seq, {});
}
void write_pose(Writer& w, const Pose& p) noexcept {
  w.i32(p.x_mm);
  w.i32(p.y_mm);
  w.i16(p.heading_cdeg);
}
std::optional<Pose> read_pose(Reader& r) noexcept {
  Pose p;
  p.x_mm = r.i32();
  p.y_mm = r.i32();
  p.heading_cdeg = r.i16();
  if (p.heading_cdeg < -18000 || p.heading_cdeg > 18000) return std::nullopt;
  return p;
}

}  // namespace

const char* to_string(MessageType t) noexcept {
  switch (t) {
    case MessageType::hello: return "hello";
    case MessageType::map_begin: return "map_begin";
    case MessageType::map_data: return "map_data";
    case MessageType::map_end: return "map_end";
    case MessageType::set_start: return "set_start";
    case MessageType::set_goal: return "set_goal";
    case MessageType::stop: return "stop";
    case MessageType::status_request: return "status_request";
    case MessageType::subscribe: return "subscribe";
    case MessageType::health_request: return "health_request";
    case MessageType::health: return "health";
    case MessageType::ack: return "ack";
    case MessageType::hello_reply: return "hello_reply";
    case MessageType::status: return "status";
    case MessageType::telemetry: return "telemetry";
    case MessageType::error: return "error";
  }
  return "unknown";
}

const char* to_string(ErrorCode e) noexcept {
  switch (e) {
    case ErrorCode::unknown_type: return "unknown_type";
    case ErrorCode::malformed: return "malformed";
    case ErrorCode::version: return "version";
    case ErrorCode::busy: return "busy";
    case ErrorCode::map_too_large: return "map_too_large";
    case ErrorCode::map_out_of_order: return "map_out_of_order";
    case ErrorCode::map_incomplete: return "map_incomplete";
    case ErrorCode::map_crc: return "map_crc";
    case ErrorCode::outside_map: return "outside_map";
    case ErrorCode::no_map: return "no_map";
    case ErrorCode::no_start: return "no_start";
    case ErrorCode::no_robot: return "no_robot";
  }
  return "unknown";
}

const char* to_string(BoardState s) noexcept {
  switch (s) {
    case BoardState::idle: return "idle";
    case BoardState::plan: return "plan";
    case BoardState::follow: return "follow";
    case BoardState::replan: return "replan";
    case BoardState::recover: return "recover";
    case BoardState::arrived: return "arrived";
    case BoardState::unreachable: return "unreachable";
    case BoardState::fault: return "fault";
  }
  return "unknown";
}

void Status::set_reason(std::string_view text) noexcept {
  reason_length = static_cast<std::uint8_t>(std::min(text.size(), kMaxReason));
  std::copy_n(text.begin(), reason_length, reason.begin());
}

Frame encode_hello(std::uint8_t seq) noexcept { return empty_message(MessageType::hello, seq); }
Frame encode_stop(std::uint8_t seq) noexcept { return empty_message(MessageType::stop, seq); }
Frame encode_status_request(std::uint8_t seq) noexcept { return empty_message(MessageType::status_request, seq); }
Frame encode_health_request(std::uint8_t seq) noexcept { return empty_message(MessageType::health_request, seq); }

Frame encode_health(std::uint8_t seq, const Health& m) noexcept {
  Writer w;
  for (const std::uint32_t v : {m.cycles, m.cycle_p50_us, m.cycle_p99_us, m.cycle_max_us, m.plan_max_us, m.ram_bytes,
                                m.stack_bytes, m.stack_used_bytes, m.boots})
    w.u32(v);
  w.u8(m.last_fault);
  return frame(MessageType::health, seq, w);
}

Frame encode_hello_reply(std::uint8_t seq, const HelloReply& m) noexcept {
  Writer w;
  w.u8(m.protocol_version);
  w.u16(m.firmware_version);
  w.u16(m.max_map_side);
  return frame(MessageType::hello_reply, seq, w);
}

Frame encode_map_begin(std::uint8_t seq, const MapHeader& m) noexcept {
  Writer w;
  w.u16(m.width);
  w.u16(m.height);
  w.u16(m.resolution_mm);
  w.i32(m.origin_x_mm);
  w.i32(m.origin_y_mm);
  return frame(MessageType::map_begin, seq, w);
}

Frame encode_map_data(std::uint8_t seq, std::uint32_t offset, std::span<const std::uint8_t> cells) noexcept {
  if (cells.size() > kMaxChunkCells) return Frame{};
  Writer w;
  w.u32(offset);
  w.bytes(cells);
  return frame(MessageType::map_data, seq, w);
}

Frame encode_map_end(std::uint8_t seq, std::uint16_t cells_crc) noexcept {
  Writer w;
  w.u16(cells_crc);
  return frame(MessageType::map_end, seq, w);
}

Frame encode_set_start(std::uint8_t seq, const Pose& m) noexcept {
  Writer w;
  write_pose(w, m);
  return frame(MessageType::set_start, seq, w);
}

Frame encode_set_goal(std::uint8_t seq, const Point& m) noexcept {
  Writer w;
  w.i32(m.x_mm);
  w.i32(m.y_mm);
  return frame(MessageType::set_goal, seq, w);
}

Frame encode_subscribe(std::uint8_t seq, std::uint16_t period_ms) noexcept {
  Writer w;
  w.u16(period_ms);
  return frame(MessageType::subscribe, seq, w);
}

Frame encode_ack(std::uint8_t seq, MessageType request) noexcept {
  Writer w;
  w.u8(static_cast<std::uint8_t>(request));
  return frame(MessageType::ack, seq, w);
}

Frame encode_error(std::uint8_t seq, const ErrorReply& m) noexcept {
  Writer w;
  w.u8(static_cast<std::uint8_t>(m.request));
  w.u8(static_cast<std::uint8_t>(m.code));
  return frame(MessageType::error, seq, w);
}

Frame encode_status(std::uint8_t seq, const Status& m, bool telemetry) noexcept {
  Writer w;
  w.u8(static_cast<std::uint8_t>(m.state));
  write_pose(w, m.pose);
  w.i32(m.goal.x_mm);
  w.i32(m.goal.y_mm);
  w.u32(m.path_length_mm);
  w.u32(m.cycles);
  w.u16(m.replans);
  w.u16(m.recoveries);
  w.u32(m.time_ms);
  const std::size_t n = std::min<std::size_t>(m.reason_length, kMaxReason);
  w.u8(static_cast<std::uint8_t>(n));
  w.bytes(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(m.reason.data()), n));
  return frame(telemetry ? MessageType::telemetry : MessageType::status, seq, w);
}

std::optional<Health> decode_health(std::span<const std::uint8_t> p) noexcept {
  if (p.size() != 37) return std::nullopt;
  Reader r(p);
  Health m;
  for (std::uint32_t* v : {&m.cycles, &m.cycle_p50_us, &m.cycle_p99_us, &m.cycle_max_us, &m.plan_max_us, &m.ram_bytes,
                           &m.stack_bytes, &m.stack_used_bytes, &m.boots})
    *v = r.u32();
  m.last_fault = r.u8();
  return m;
}

std::optional<HelloReply> decode_hello_reply(std::span<const std::uint8_t> p) noexcept {
  if (p.size() != 5) return std::nullopt;
  Reader r(p);
  HelloReply m;
  m.protocol_version = r.u8();
  m.firmware_version = r.u16();
  m.max_map_side = r.u16();
  return m;
}

std::optional<MapHeader> decode_map_begin(std::span<const std::uint8_t> p) noexcept {
  if (p.size() != 14) return std::nullopt;
  Reader r(p);
  MapHeader m;
  m.width = r.u16();
  m.height = r.u16();
  m.resolution_mm = r.u16();
  m.origin_x_mm = r.i32();
  m.origin_y_mm = r.i32();
  if (m.width == 0 || m.height == 0 || m.resolution_mm == 0) return std::nullopt;
  return m;
}

std::optional<MapChunk> decode_map_data(std::span<const std::uint8_t> p) noexcept {
  if (p.size() < 5) return std::nullopt;  // an offset and at least one cell
  Reader r(p);
  MapChunk m;
  m.offset = r.u32();
  m.cells = r.rest();
  return m;
}

std::optional<std::uint16_t> decode_map_end(std::span<const std::uint8_t> p) noexcept {
  if (p.size() != 2) return std::nullopt;
  return Reader(p).u16();
}

std::optional<Pose> decode_set_start(std::span<const std::uint8_t> p) noexcept {
  if (p.size() != kPoseSize) return std::nullopt;
  Reader r(p);
  return read_pose(r);
}

std::optional<Point> decode_set_goal(std::span<const std::uint8_t> p) noexcept {
  if (p.size() != 8) return std::nullopt;
  Reader r(p);
  Point m;
  m.x_mm = r.i32();
  m.y_mm = r.i32();
  return m;
}

std::optional<std::uint16_t> decode_subscribe(std::span<const std::uint8_t> p) noexcept {
  if (p.size() != 2) return std::nullopt;
  return Reader(p).u16();
}

std::optional<MessageType> decode_ack(std::span<const std::uint8_t> p) noexcept {
  if (p.size() != 1) return std::nullopt;
  return static_cast<MessageType>(p[0]);
}

std::optional<ErrorReply> decode_error(std::span<const std::uint8_t> p) noexcept {
  if (p.size() != 2) return std::nullopt;
  return ErrorReply{static_cast<MessageType>(p[0]), static_cast<ErrorCode>(p[1])};
}

std::optional<Status> decode_status(std::span<const std::uint8_t> p) noexcept {
  if (p.size() < kStatusFixedSize) return std::nullopt;
  Reader r(p);
  Status m;
  const std::uint8_t state = r.u8();
  if (state > static_cast<std::uint8_t>(BoardState::fault)) return std::nullopt;
  m.state = static_cast<BoardState>(state);
  const std::optional<Pose> pose = read_pose(r);
  if (!pose) return std::nullopt;
  m.pose = *pose;
  m.goal.x_mm = r.i32();
  m.goal.y_mm = r.i32();
  m.path_length_mm = r.u32();
  m.cycles = r.u32();
  m.replans = r.u16();
  m.recoveries = r.u16();
  m.time_ms = r.u32();
  const std::uint8_t n = r.u8();
  if (n > kMaxReason || p.size() != kStatusFixedSize + n) return std::nullopt;
  const std::span<const std::uint8_t> text = r.rest();
  m.reason_length = n;
  std::copy(text.begin(), text.end(), m.reason.begin());
  return m;
}

}  // namespace fastnav::host_link
