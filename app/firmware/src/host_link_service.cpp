#include "fastnav/firmware/host_link_service.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace fastnav::firmware {
namespace {

namespace hl = host_link;

constexpr float kMetresPerMm = 0.001F;
constexpr float kRadiansPerCentidegree = std::numbers::pi_v<float> / 18000.0F;

core::Vec2 metres(std::int32_t x_mm, std::int32_t y_mm) noexcept {
  return {static_cast<float>(x_mm) * kMetresPerMm, static_cast<float>(y_mm) * kMetresPerMm};
}

}  // namespace

HostLinkService::HostLinkService(hal::ByteStream& link, MapStore& map, BoardControl& control,
                                 std::uint16_t firmware_version, const BoardHealth* health) noexcept
    : link_(link), map_(map), control_(control), firmware_version_(firmware_version), health_(health) {}

bool HostLinkService::load_map(const core::GridView& map, const core::GridFrame& frame,
                               const core::Pose2& start) noexcept {
  if (map_.resize(map.width, map.height, core::cost::unknown) != core::GridStatus::ok) return false;
  for (std::int32_t y = 0; y < map.height; ++y) {
    for (std::int32_t x = 0; x < map.width; ++x) map_.set({x, y}, map.at({x, y}));
  }
  uploading_ = false;
  map_complete_ = true;
  frame_ = frame;
  start_ = start;
  fresh_start_ = true;
  ran_on_map_ = false;
  return true;
}

void HostLinkService::poll(hal::Micros now_us) noexcept {
  std::array<std::uint8_t, 128> buffer{};
  std::size_t read_total = 0;
  while (read_total < kMaxBytesPerPoll) {
    const hal::IoResult r = link_.read(buffer, 0);
    if (!r.ok() || r.bytes == 0) break;
    read_total += r.bytes;
    std::size_t fed = 0;
    while (fed < r.bytes) {
      fed += reader_.feed(std::span<const std::uint8_t>(buffer.data() + fed, r.bytes - fed), now_us);
      for (hl::ReadEvent e = reader_.next(); e != hl::ReadEvent::none; e = reader_.next()) {
        if (e == hl::ReadEvent::frame) handle(reader_.frame(), now_us);
      }
    }
  }
  if (reader_.expire(now_us)) {
    while (reader_.next() != hl::ReadEvent::none) {
    }
  }
  if (telemetry_period_us_ > 0 && now_us >= next_telemetry_us_) {
    send(hl::encode_status(telemetry_sequence_++, control_.status(), true));
    ++stats_.telemetry_sent;
    next_telemetry_us_ = now_us + telemetry_period_us_;
  }
}

// The CRC a request's frame carried: it tells a retry from a new request with the same number.
static std::uint16_t request_crc(const hl::Received& r) noexcept {
  const std::array<std::uint8_t, 5> header{r.version, r.type, r.sequence, static_cast<std::uint8_t>(r.payload.size() & 0xFFU),
                                           static_cast<std::uint8_t>(r.payload.size() >> 8U)};
  return hl::crc16(r.payload, hl::crc16(header));
}

void HostLinkService::handle(const hl::Received& request, hal::Micros now_us) noexcept {
  ++stats_.requests;
  const auto type = static_cast<hl::MessageType>(request.type);
  if (has_last_ && request.type == last_type_ && request.sequence == last_sequence_ &&
      now_us - last_at_us_ <= kRetryWindowUs && request_crc(request) == last_crc_) {
    ++stats_.retries;
    send(last_reply_);
    return;
  }
  std::optional<hl::ErrorCode> error;
  if (request.version != hl::kProtocolVersion) {
    error = hl::ErrorCode::version;
  } else if (type == hl::MessageType::hello) {
    if (!request.payload.empty()) {
      error = hl::ErrorCode::malformed;
    } else {
      send(hl::encode_hello_reply(request.sequence,
                                  {hl::kProtocolVersion, firmware_version_, static_cast<std::uint16_t>(map_.max_side())}));
      return;
    }
  } else if (type == hl::MessageType::health_request && health_ != nullptr) {
    if (!request.payload.empty()) {
      error = hl::ErrorCode::malformed;
    } else {
      send(hl::encode_health(request.sequence, health_->health()));
      return;
    }
  } else if (type == hl::MessageType::status_request) {
    if (!request.payload.empty()) {
      error = hl::ErrorCode::malformed;
    } else {
      send(hl::encode_status(request.sequence, control_.status()));
      return;
    }
  } else {
    error = apply(type, request.payload, now_us);
  }
  if (error) {
    ++stats_.errors_sent;
    answer(request, hl::encode_error(request.sequence, {type, *error}), now_us);
  } else {
    answer(request, hl::encode_ack(request.sequence, type), now_us);
  }
}

void HostLinkService::answer(const hl::Received& request, const hl::Frame& reply, hal::Micros now_us) noexcept {
  has_last_ = true;
  last_type_ = request.type;
  last_sequence_ = request.sequence;
  last_crc_ = request_crc(request);
  last_at_us_ = now_us;
  last_reply_ = reply;
  send(reply);
}

std::optional<hl::ErrorCode> HostLinkService::apply(hl::MessageType type, std::span<const std::uint8_t> payload,
                                                    hal::Micros now_us) noexcept {
  switch (type) {
    case hl::MessageType::map_begin:
    case hl::MessageType::map_data:
    case hl::MessageType::map_end:
    case hl::MessageType::set_start:
    case hl::MessageType::set_goal:
    case hl::MessageType::stop: ++stats_.commands; break;
    default: break;
  }
  switch (type) {
    case hl::MessageType::map_begin: return map_begin(payload);
    case hl::MessageType::map_data: return map_data(payload);
    case hl::MessageType::map_end: return map_end(payload);
    case hl::MessageType::set_start: return set_start(payload);
    case hl::MessageType::set_goal: return set_goal(payload);
    case hl::MessageType::stop:
      if (!payload.empty()) return hl::ErrorCode::malformed;
      control_.stop();
      return std::nullopt;
    case hl::MessageType::subscribe: {
      const std::optional<std::uint16_t> period_ms = hl::decode_subscribe(payload);
      if (!period_ms) return hl::ErrorCode::malformed;
      telemetry_period_us_ = static_cast<hal::Micros>(*period_ms) * hal::kMicrosPerMilli;
      next_telemetry_us_ = now_us + telemetry_period_us_;
      return std::nullopt;
    }
    default: return hl::ErrorCode::unknown_type;  // replies, or no type at all
  }
}

std::optional<hl::ErrorCode> HostLinkService::map_begin(std::span<const std::uint8_t> payload) noexcept {
  const std::optional<hl::MapHeader> header = hl::decode_map_begin(payload);
  if (!header) return hl::ErrorCode::malformed;
  if (control_.running()) return hl::ErrorCode::busy;
  if (header->width > map_.max_side() || header->height > map_.max_side()) return hl::ErrorCode::map_too_large;
  if (map_.resize(header->width, header->height, core::cost::unknown) != core::GridStatus::ok) {
    return hl::ErrorCode::map_too_large;
  }
  // The old map is gone from here on, and with it the start placed on it.
  map_complete_ = false;
  fresh_start_ = false;
  ran_on_map_ = false;
  uploading_ = true;
  cells_expected_ = static_cast<std::uint32_t>(header->width) * header->height;
  cells_received_ = 0;
  cells_crc_ = 0xFFFF;
  frame_.resolution_m = static_cast<float>(header->resolution_mm) * kMetresPerMm;
  frame_.origin_m = metres(header->origin_x_mm, header->origin_y_mm);
  return std::nullopt;
}

std::optional<hl::ErrorCode> HostLinkService::map_data(std::span<const std::uint8_t> payload) noexcept {
  const std::optional<hl::MapChunk> chunk = hl::decode_map_data(payload);
  if (!chunk) return hl::ErrorCode::malformed;
  if (uploading_ && chunk->offset < cells_received_ && chunk->cells.size() <= cells_received_ - chunk->offset &&
      holds(chunk->offset, chunk->cells)) {
    return std::nullopt;  // a chunk sent again (its ack was lost): already in place
  }
  if (!uploading_ || chunk->offset != cells_received_) return hl::ErrorCode::map_out_of_order;
  if (chunk->cells.size() > cells_expected_ - cells_received_) return hl::ErrorCode::malformed;
  const core::GridView v = map_.view();
  std::uint32_t i = cells_received_;
  for (const std::uint8_t c : chunk->cells) {
    map_.set({static_cast<std::int32_t>(i % static_cast<std::uint32_t>(v.width)),
              static_cast<std::int32_t>(i / static_cast<std::uint32_t>(v.width))},
             c);
    ++i;
  }
  cells_crc_ = hl::crc16(chunk->cells, cells_crc_);
  cells_received_ = i;
  return std::nullopt;
}

bool HostLinkService::holds(std::uint32_t offset, std::span<const std::uint8_t> cells) const noexcept {
  const core::GridView v = map_.view();
  const auto width = static_cast<std::uint32_t>(v.width);
  for (const std::uint8_t c : cells) {
    if (v.at({static_cast<std::int32_t>(offset % width), static_cast<std::int32_t>(offset / width)}) != c) return false;
    ++offset;
  }
  return true;
}

std::optional<hl::ErrorCode> HostLinkService::map_end(std::span<const std::uint8_t> payload) noexcept {
  const std::optional<std::uint16_t> crc = hl::decode_map_end(payload);
  if (!crc) return hl::ErrorCode::malformed;
  if (!uploading_) return hl::ErrorCode::map_out_of_order;
  if (cells_received_ != cells_expected_) return hl::ErrorCode::map_incomplete;
  uploading_ = false;
  if (*crc != cells_crc_) return hl::ErrorCode::map_crc;  // the upload must start again
  map_complete_ = true;
  return std::nullopt;
}

std::optional<hl::ErrorCode> HostLinkService::set_start(std::span<const std::uint8_t> payload) noexcept {
  const std::optional<hl::Pose> pose = hl::decode_set_start(payload);
  if (!pose) return hl::ErrorCode::malformed;
  if (control_.running()) return hl::ErrorCode::busy;
  if (!map_complete_) return hl::ErrorCode::no_map;
  const core::Vec2 at = metres(pose->x_mm, pose->y_mm);
  const core::GridView v = map_.view();
  const core::CellXY cell = frame_.cell_of(at);
  if (!v.contains(cell) || v.at(cell) == core::cost::lethal) return hl::ErrorCode::outside_map;
  start_ = {at, static_cast<float>(pose->heading_cdeg) * kRadiansPerCentidegree};
  fresh_start_ = true;
  return std::nullopt;
}

std::optional<hl::ErrorCode> HostLinkService::set_goal(std::span<const std::uint8_t> payload) noexcept {
  const std::optional<hl::Point> goal = hl::decode_set_goal(payload);
  if (!goal) return hl::ErrorCode::malformed;
  return start_run(metres(goal->x_mm, goal->y_mm));
}

std::optional<hl::ErrorCode> HostLinkService::start_run(const core::Vec2& goal) noexcept {
  if (control_.running()) return hl::ErrorCode::busy;
  if (!map_complete_) return hl::ErrorCode::no_map;
  if (!fresh_start_ && !ran_on_map_) return hl::ErrorCode::no_start;
  if (!map_.view().contains(frame_.cell_of(goal))) return hl::ErrorCode::outside_map;
  const std::optional<core::Pose2> start = fresh_start_ ? std::optional<core::Pose2>(start_) : std::nullopt;
  const std::optional<hl::ErrorCode> refused = control_.start_run(map_.view(), frame_, start, goal);
  if (!refused) {
    fresh_start_ = false;
    ran_on_map_ = true;
  }
  return refused;
}

void HostLinkService::send(const hl::Frame& frame) noexcept {
  const hal::IoResult r = link_.write(frame.view(), kSendTimeoutUs);
  if (!r.ok() || r.bytes != frame.size) ++stats_.send_failures;
}

}  // namespace fastnav::firmware
