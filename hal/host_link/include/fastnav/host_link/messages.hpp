#pragma once
// The host link's messages (protocol version 1): what each type's payload holds, and the codec
// for each. Lengths are exact: a payload of another length is malformed. Integers are
// little-endian; positions are millimetres and headings centidegrees in the map's frame (the
// frame of the known map the board holds: cell (0, 0)'s lower-left corner at the origin the
// map gives, x along columns, y along rows). Every function here allocates nothing.
//
//   host -> board                         board -> host
//   hello          (empty)                hello_reply
//   map_begin      MapHeader              ack | error
//   map_data       offset + cells         ack | error
//   map_end        CRC-16 of all cells    ack | error
//   set_start      Pose                   ack | error
//   set_goal       Point (starts a run)   ack | error
//   stop           (empty)                ack
//   status_request (empty)                status
//   subscribe      period in ms (0: off)  ack, then `telemetry` (a Status) at that period
//   health_request (empty)                health (the control cycle's times, RAM, boots)
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "fastnav/host_link/frame.hpp"

namespace fastnav::host_link {

enum class MessageType : std::uint8_t {
  hello = 0x01,
  map_begin = 0x02,
  map_data = 0x03,
  map_end = 0x04,
  set_start = 0x05,
  set_goal = 0x06,
  stop = 0x07,
  status_request = 0x08,
  subscribe = 0x09,
  health_request = 0x0A,
  ack = 0x80,
  hello_reply = 0x81,
  status = 0x88,
  telemetry = 0x89,
  health = 0x8A,
  error = 0x8F,
};
/// "hello", "map_begin", ...; "unknown" for a value that is not a type. O(1).
const char* to_string(MessageType t) noexcept;

/// Why the board refused a request (the `error` reply).
enum class ErrorCode : std::uint8_t {
  unknown_type = 1,     ///< no such request type
  malformed = 2,        ///< the payload's length or a field is wrong for its type
  version = 3,          ///< the frame's protocol version is not the board's
  busy = 4,             ///< a run is going: stop it before uploading a map or a start
  map_too_large = 5,    ///< wider or taller than the image's capacity
  map_out_of_order = 6, ///< a chunk not at the next expected offset, or no map_begin before it
  map_incomplete = 7,   ///< map_end before every cell arrived
  map_crc = 8,          ///< map_end's CRC does not match the cells received
  outside_map = 9,      ///< a start outside the map or in an obstacle, or a goal outside the map
  no_map = 10,          ///< no complete map yet
  no_start = 11,        ///< a goal before any start on this map
  no_robot = 12,        ///< a goal while the robot's link is not open (connecting, or lost)
};
/// "unknown_type", "malformed", ...; "unknown" otherwise. O(1).
const char* to_string(ErrorCode e) noexcept;

/// The controller's states on the wire, in the order and with the names of `fastnav mcu
/// status --json`'s `state` key.
enum class BoardState : std::uint8_t { idle, plan, follow, replan, recover, arrived, unreachable, fault };
/// "idle", "plan", ...; "unknown" for a value past fault. O(1).
const char* to_string(BoardState s) noexcept;

struct HelloReply {
  std::uint8_t protocol_version = kProtocolVersion;
  std::uint16_t firmware_version = 0;
  std::uint16_t max_map_side = 0;  ///< the image's map capacity (cells a side)
};

struct MapHeader {
  std::uint16_t width = 0;          ///< cells
  std::uint16_t height = 0;
  std::uint16_t resolution_mm = 0;  ///< a cell's side, > 0
  std::int32_t origin_x_mm = 0;     ///< the lower-left corner of cell (0, 0)
  std::int32_t origin_y_mm = 0;
};

/// A run of cells (core cost bytes, row-major from row 0) at a cell offset.
struct MapChunk {
  std::uint32_t offset = 0;
  std::span<const std::uint8_t> cells{};  ///< into the payload it was parsed from
};
inline constexpr std::size_t kMaxChunkCells = kMaxPayload - 4;

struct Point {
  std::int32_t x_mm = 0;
  std::int32_t y_mm = 0;
};
struct Pose {
  std::int32_t x_mm = 0;
  std::int32_t y_mm = 0;
  std::int16_t heading_cdeg = 0;  ///< -18000 .. 18000
};

inline constexpr std::size_t kMaxReason = 48;
/// The board's status: the `status` reply and each `telemetry` message.
struct Status {
  BoardState state = BoardState::idle;
  Pose pose{};                      ///< where the controller believes the robot is
  Point goal{};
  std::uint32_t path_length_mm = 0; ///< driven so far in this run
  std::uint32_t cycles = 0;
  std::uint16_t replans = 0;
  std::uint16_t recoveries = 0;
  std::uint32_t time_ms = 0;        ///< robot time since the run started
  std::uint8_t reason_length = 0;   ///< for unreachable and fault; at most kMaxReason
  std::array<char, kMaxReason> reason{};
  std::string_view reason_text() const noexcept { return {reason.data(), reason_length}; }
  /// Sets the reason, cut to kMaxReason characters. O(n).
  void set_reason(std::string_view text) noexcept;
};

/// How the board runs: its control cycle's compute time (sense, costmap, plan, follow, monitor)
/// over every cycle since boot, its memory and its resets. The `health` reply.
struct Health {
  std::uint32_t cycles = 0;          ///< control cycles measured since boot (every run)
  std::uint32_t cycle_p50_us = 0;    ///< upper bounds of the quantiles (a bin's upper edge)
  std::uint32_t cycle_p99_us = 0;
  std::uint32_t cycle_max_us = 0;    ///< exact
  std::uint32_t plan_max_us = 0;     ///< the longest plan call of the last run
  std::uint32_t ram_bytes = 0;       ///< data + bss + stack as linked (0: not a board)
  std::uint32_t stack_bytes = 0;     ///< reserved for the stack
  std::uint32_t stack_used_bytes = 0;///< its high-water mark since boot
  std::uint32_t boots = 0;           ///< since power-on (a watchdog or fault reset counts)
  std::uint8_t last_fault = 0;       ///< what reset the board last (hal/mcu FaultKind; 0: none)
};

struct ErrorReply {
  MessageType request = MessageType::hello;  ///< the type refused (its raw value, even if unknown)
  ErrorCode code = ErrorCode::malformed;
};

// --- Encoding: a whole frame each, with the sequence given. O(payload), allocates nothing.
Frame encode_hello(std::uint8_t seq) noexcept;
Frame encode_hello_reply(std::uint8_t seq, const HelloReply& m) noexcept;
Frame encode_map_begin(std::uint8_t seq, const MapHeader& m) noexcept;
/// Empty frame if more than kMaxChunkCells cells.
Frame encode_map_data(std::uint8_t seq, std::uint32_t offset, std::span<const std::uint8_t> cells) noexcept;
Frame encode_map_end(std::uint8_t seq, std::uint16_t cells_crc) noexcept;
Frame encode_set_start(std::uint8_t seq, const Pose& m) noexcept;
Frame encode_set_goal(std::uint8_t seq, const Point& m) noexcept;
Frame encode_stop(std::uint8_t seq) noexcept;
Frame encode_status_request(std::uint8_t seq) noexcept;
Frame encode_subscribe(std::uint8_t seq, std::uint16_t period_ms) noexcept;
Frame encode_ack(std::uint8_t seq, MessageType request) noexcept;
Frame encode_error(std::uint8_t seq, const ErrorReply& m) noexcept;
Frame encode_health_request(std::uint8_t seq) noexcept;
Frame encode_health(std::uint8_t seq, const Health& m) noexcept;
/// `telemetry` true: the unsolicited telemetry type, else the status reply.
Frame encode_status(std::uint8_t seq, const Status& m, bool telemetry = false) noexcept;

// --- Decoding a payload of the type it came with: nullopt when malformed (wrong length, a
// state or heading out of range, a reason longer than kMaxReason). O(payload).
std::optional<HelloReply> decode_hello_reply(std::span<const std::uint8_t> p) noexcept;
std::optional<MapHeader> decode_map_begin(std::span<const std::uint8_t> p) noexcept;
std::optional<MapChunk> decode_map_data(std::span<const std::uint8_t> p) noexcept;
std::optional<std::uint16_t> decode_map_end(std::span<const std::uint8_t> p) noexcept;
std::optional<Pose> decode_set_start(std::span<const std::uint8_t> p) noexcept;
std::optional<Point> decode_set_goal(std::span<const std::uint8_t> p) noexcept;
std::optional<std::uint16_t> decode_subscribe(std::span<const std::uint8_t> p) noexcept;
std::optional<MessageType> decode_ack(std::span<const std::uint8_t> p) noexcept;
std::optional<ErrorReply> decode_error(std::span<const std::uint8_t> p) noexcept;
std::optional<Status> decode_status(std::span<const std::uint8_t> p) noexcept;
std::optional<Health> decode_health(std::span<const std::uint8_t> p) noexcept;

}  // namespace fastnav::host_link
