#include "mcu_client.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <string>

namespace fastnav::cli {
namespace {

namespace hl = host_link;

std::string refusal(hl::MessageType request, const std::vector<std::uint8_t>& payload) {
  const auto e = hl::decode_error(payload);
  if (!e) return std::string("the board sent a malformed error reply to ") + hl::to_string(request);
  return std::string("the board refused ") + hl::to_string(request) + ": " + hl::to_string(e->code);
}

bool is_reply(std::uint8_t type) { return (type & 0x80U) != 0 && type != static_cast<std::uint8_t>(hl::MessageType::telemetry); }

}  // namespace

std::optional<std::int32_t> to_mm(double metres) {
  const double mm = std::round(metres * 1000.0);
  if (!std::isfinite(mm) || mm < std::numeric_limits<std::int32_t>::min() || mm > std::numeric_limits<std::int32_t>::max()) {
    return std::nullopt;
  }
  return static_cast<std::int32_t>(mm);
}

McuClient::McuClient(hal::ByteStream& link, const hal::Clock& clock, std::uint8_t first_sequence, McuTiming timing)
    : link_(link), clock_(clock), sequence_(first_sequence), timing_(timing) {}

hal::Result<McuClient::Reply> McuClient::receive(hal::Micros deadline_us, std::uint8_t sequence, bool want_telemetry) {
  std::array<std::uint8_t, 256> buffer{};
  for (;;) {
    for (hl::ReadEvent e = reader_.next(); e != hl::ReadEvent::none; e = reader_.next()) {
      if (e != hl::ReadEvent::frame) continue;
      const hl::Received& f = reader_.frame();
      if (f.version != hl::kProtocolVersion) {
        return hal::Result<Reply>::failure("the board speaks host link version " + std::to_string(f.version) + ", not " +
                                               std::to_string(hl::kProtocolVersion),
                                           hal::Failure::permanent);
      }
      const bool telemetry = f.type == static_cast<std::uint8_t>(hl::MessageType::telemetry);
      if ((want_telemetry && telemetry) || (!want_telemetry && is_reply(f.type) && f.sequence == sequence)) {
        return hal::Result<Reply>::success(Reply{f.type, std::vector<std::uint8_t>(f.payload.begin(), f.payload.end())});
      }
      // Anything else (telemetry while waiting for a reply, a late reply to an earlier try) is skipped.
    }
    const hal::Micros now = clock_.now_us();
    if (now >= deadline_us) return hal::Result<Reply>::failure("no message in time", hal::Failure::timed_out);
    const hal::IoResult r = link_.read(buffer, deadline_us - now);
    if (r.status == hal::IoStatus::closed || r.status == hal::IoStatus::error) {
      return hal::Result<Reply>::failure(std::string("the link ") + hal::to_string(r.status), hal::Failure::failed);
    }
    if (r.ok()) reader_.feed(std::span<const std::uint8_t>(buffer.data(), r.bytes), clock_.now_us());
    reader_.expire(clock_.now_us());
  }
}

template <class Encode>
hal::Result<McuClient::Reply> McuClient::transact(hl::MessageType request, Encode&& encode) {
  const std::uint8_t seq = sequence_++;
  const hl::Frame frame = encode(seq);
  if (frame.empty()) return hal::Result<Reply>::failure(std::string("cannot encode ") + hl::to_string(request), hal::Failure::bad_input);
  for (int attempt = 0; attempt < timing_.attempts; ++attempt) {
    const hal::IoResult w = link_.write(frame.view(), timing_.reply_timeout_us);
    if (w.status == hal::IoStatus::closed || w.status == hal::IoStatus::error) {
      return hal::Result<Reply>::failure(std::string("the link ") + hal::to_string(w.status) + " while sending " +
                                         hl::to_string(request));
    }
    hal::Result<Reply> reply = receive(clock_.now_us() + timing_.reply_timeout_us, seq, false);
    if (reply.kind != hal::Failure::timed_out || reply) return reply;
  }
  return hal::Result<Reply>::failure(std::string("no reply from the board to ") + hl::to_string(request) + " after " +
                                     std::to_string(timing_.attempts) + " tries of " +
                                     std::to_string(timing_.reply_timeout_us / hal::kMicrosPerMilli) + " ms");
}

template <class Encode>
hal::Result<bool> McuClient::command(hl::MessageType request, Encode&& encode) {
  hal::Result<Reply> reply = transact(request, encode);
  if (!reply) return hal::Result<bool>::failure(reply.error, reply.kind);
  if (reply.value->type == static_cast<std::uint8_t>(hl::MessageType::error)) {
    return hal::Result<bool>::failure(refusal(request, reply.value->payload), hal::Failure::bad_input);
  }
  if (reply.value->type != static_cast<std::uint8_t>(hl::MessageType::ack) || hl::decode_ack(reply.value->payload) != request) {
    return hal::Result<bool>::failure(std::string("the board answered ") + hl::to_string(request) + " with " +
                                      hl::to_string(static_cast<hl::MessageType>(reply.value->type)));
  }
  return hal::Result<bool>::success(true);
}

template <class T, class Encode, class Decode>
hal::Result<T> McuClient::query(hl::MessageType request, hl::MessageType answer, Encode&& encode, Decode&& decode,
                                const char* what) {
  hal::Result<Reply> reply = transact(request, std::forward<Encode>(encode));
  if (!reply) return hal::Result<T>::failure(reply.error, reply.kind);
  const std::optional<T> m = reply.value->type == static_cast<std::uint8_t>(answer) ? decode(reply.value->payload) : std::nullopt;
  if (!m) {
    return hal::Result<T>::failure(std::string("the board's answer to ") + hl::to_string(request) + " is not " + what);
  }
  return hal::Result<T>::success(*m);
}

hal::Result<hl::HelloReply> McuClient::hello() {
  return query<hl::HelloReply>(
      hl::MessageType::hello, hl::MessageType::hello_reply, [](std::uint8_t s) { return hl::encode_hello(s); },
      [](std::span<const std::uint8_t> p) { return hl::decode_hello_reply(p); }, "a hello reply");
}

hal::Result<hl::Status> McuClient::status() {
  return query<hl::Status>(
      hl::MessageType::status_request, hl::MessageType::status, [](std::uint8_t s) { return hl::encode_status_request(s); },
      [](std::span<const std::uint8_t> p) { return hl::decode_status(p); }, "a status");
}

hal::Result<hl::Health> McuClient::health() {
  return query<hl::Health>(
      hl::MessageType::health_request, hl::MessageType::health, [](std::uint8_t s) { return hl::encode_health_request(s); },
      [](std::span<const std::uint8_t> p) { return hl::decode_health(p); }, "a health reply");
}

hal::Result<std::size_t> McuClient::upload(const core::GridView& map, const core::GridFrame& frame) {
  using R = hal::Result<std::size_t>;
  const double resolution_mm = std::round(static_cast<double>(frame.resolution_m) * 1000.0);
  const auto origin_x = to_mm(frame.origin_m.x());
  const auto origin_y = to_mm(frame.origin_m.y());
  if (!(resolution_mm >= 1.0 && resolution_mm <= 65535.0) || !origin_x || !origin_y) {
    return R::failure("the map's cell size or origin does not fit the host link (whole millimetres)", hal::Failure::bad_input);
  }
  if (map.width <= 0 || map.height <= 0 || map.width > 65535 || map.height > 65535) {
    return R::failure("the map's size does not fit the host link", hal::Failure::bad_input);
  }
  const hl::MapHeader header{static_cast<std::uint16_t>(map.width), static_cast<std::uint16_t>(map.height),
                             static_cast<std::uint16_t>(resolution_mm), *origin_x, *origin_y};
  if (auto r = command(hl::MessageType::map_begin, [&](std::uint8_t s) { return hl::encode_map_begin(s, header); }); !r) {
    return R::failure(r.error, r.kind);
  }
  std::vector<std::uint8_t> cells;
  cells.reserve(static_cast<std::size_t>(map.width) * static_cast<std::size_t>(map.height));
  for (std::int32_t y = 0; y < map.height; ++y) {
    for (std::int32_t x = 0; x < map.width; ++x) cells.push_back(map.at({x, y}));
  }
  std::size_t chunks = 0;
  for (std::size_t at = 0; at < cells.size(); at += hl::kMaxChunkCells) {
    const std::span<const std::uint8_t> chunk(cells.data() + at, std::min(hl::kMaxChunkCells, cells.size() - at));
    if (auto r = command(hl::MessageType::map_data,
                         [&](std::uint8_t s) { return hl::encode_map_data(s, static_cast<std::uint32_t>(at), chunk); });
        !r) {
      return R::failure(r.error + " (at cell " + std::to_string(at) + ")", r.kind);
    }
    ++chunks;
  }
  const std::uint16_t crc = hl::crc16(cells);
  if (auto r = command(hl::MessageType::map_end, [&](std::uint8_t s) { return hl::encode_map_end(s, crc); }); !r) {
    return R::failure(r.error, r.kind);
  }
  return R::success(chunks);
}

hal::Result<bool> McuClient::set_start(const core::Pose2& start) {
  const auto x = to_mm(start.position.x());
  const auto y = to_mm(start.position.y());
  const double cdeg = std::remainder(static_cast<double>(start.heading), 2.0 * M_PI) * 18000.0 / M_PI;
  if (!x || !y || !std::isfinite(cdeg)) return hal::Result<bool>::failure("the start does not fit the host link", hal::Failure::bad_input);
  const hl::Pose pose{*x, *y, static_cast<std::int16_t>(std::lround(std::clamp(cdeg, -18000.0, 18000.0)))};
  return command(hl::MessageType::set_start, [&](std::uint8_t s) { return hl::encode_set_start(s, pose); });
}

hal::Result<bool> McuClient::set_goal(const core::Vec2& goal) {
  const auto x = to_mm(goal.x());
  const auto y = to_mm(goal.y());
  if (!x || !y) return hal::Result<bool>::failure("the goal does not fit the host link", hal::Failure::bad_input);
  return command(hl::MessageType::set_goal, [&](std::uint8_t s) { return hl::encode_set_goal(s, {*x, *y}); });
}

hal::Result<bool> McuClient::stop() {
  return command(hl::MessageType::stop, [](std::uint8_t s) { return hl::encode_stop(s); });
}

hal::Result<bool> McuClient::subscribe(std::uint16_t period_ms) {
  return command(hl::MessageType::subscribe, [&](std::uint8_t s) { return hl::encode_subscribe(s, period_ms); });
}

hal::Result<hl::Status> McuClient::next_telemetry(hal::Micros timeout_us) {
  hal::Result<Reply> r = receive(clock_.now_us() + timeout_us, 0, true);
  if (!r) return hal::Result<hl::Status>::failure(r.error, r.kind);
  const auto m = hl::decode_status(r.value->payload);
  if (!m) return hal::Result<hl::Status>::failure("a malformed telemetry message");
  return hal::Result<hl::Status>::success(*m);
}

}  // namespace fastnav::cli
