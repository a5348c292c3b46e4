// fastnav mcu: the host's side of the firmware's host link (hal/host_link): hello, status,
// upload a known map (with a start), set a goal, stop, watch the telemetry, over a serial
// port, a TCP socket or a CAN link through `fastnav bridge`.
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "fastnav/maps/core_grid.hpp"
#include "fastnav/navigator/capacity.hpp"
#include "known_map.hpp"
#include "mcu_client.hpp"
#include "text_numbers.hpp"

namespace fastnav::cli {
namespace {

namespace hl = host_link;
constexpr double kDegreesPerRadian = 57.29577951308232;

nlohmann::json status_json(const hl::Status& s) {
  return {{"state", hl::to_string(s.state)},
          {"x_m", s.pose.x_mm / 1000.0},
          {"y_m", s.pose.y_mm / 1000.0},
          {"heading_deg", s.pose.heading_cdeg / 100.0},
          {"goal_x_m", s.goal.x_mm / 1000.0},
          {"goal_y_m", s.goal.y_mm / 1000.0},
          {"reason", std::string(s.reason_text())},
          {"path_length_m", s.path_length_mm / 1000.0},
          {"cycles", s.cycles},
          {"replans", s.replans},
          {"recoveries", s.recoveries},
          {"time_s", s.time_ms / 1000.0}};
}

void print_status(const hl::Status& s, bool json) {
  if (json) {
    std::printf("%s\n", status_json(s).dump().c_str());
  } else {
    std::printf("%s  pose %.3f %.3f %.1f deg  goal %.3f %.3f  driven %.2f m  cycles %u  replans %u  recoveries %u  %.1f s%s%s\n",
                hl::to_string(s.state), s.pose.x_mm / 1000.0, s.pose.y_mm / 1000.0, s.pose.heading_cdeg / 100.0,
                s.goal.x_mm / 1000.0, s.goal.y_mm / 1000.0, s.path_length_mm / 1000.0, s.cycles, s.replans, s.recoveries,
                s.time_ms / 1000.0, s.reason_length > 0 ? "  reason " : "", std::string(s.reason_text()).c_str());
  }
  std::fflush(stdout);
}

// The exit code of a failure: 2 for what the user asked (a refusal, a malformed request), 1 otherwise.
template <class T>
int fail(const McuArgs& a, const hal::Result<T>& r) {
  std::fprintf(stderr, "fastnav mcu %s: %s: %s\n", a.action.c_str(), a.link.c_str(), r.error.c_str());
  return r.kind == hal::Failure::bad_input ? 2 : 1;
}

std::optional<core::Pose2> parse_start(const std::string& text) {
  std::array<double, 3> p{};
  if (!parse_fields(text, ',', p) || !std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) return std::nullopt;
  return core::Pose2{core::Vec2{static_cast<float>(p[0]), static_cast<float>(p[1])},
                     static_cast<float>(p[2] / kDegreesPerRadian)};
}

std::optional<core::Vec2> parse_goal(const std::string& text) {
  std::array<double, 2> p{};
  if (!parse_fields(text, ',', p) || !std::isfinite(p[0]) || !std::isfinite(p[1])) return std::nullopt;
  return core::Vec2{static_cast<float>(p[0]), static_cast<float>(p[1])};
}

}  // namespace

int mcu_command(const McuArgs& a, const Platform& p) {
  // Every argument is checked before the link is opened.
  std::optional<core::Pose2> start;
  if (!a.start.empty() && !(start = parse_start(a.start))) {
    std::fprintf(stderr, "fastnav mcu %s: --start expects x,y,heading (metres, metres, degrees), got '%s'\n", a.action.c_str(),
                 a.start.c_str());
    return 2;
  }
  std::optional<core::Vec2> goal;
  if (a.action == "goal" && !(goal = parse_goal(a.goal))) {
    std::fprintf(stderr, "fastnav mcu goal: --goal expects x,y (metres), got '%s'\n", a.goal.c_str());
    return 2;
  }
  std::unique_ptr<core::Grid<nav::kMaxMapSide, nav::kMaxMapSide>> grid;
  core::GridFrame frame;
  if (a.action == "upload") {
    maps::LoadOptions options;
    options.resolution_m = a.resolution_m;
    const auto loaded = load_known_map(a.map, options);
    if (!loaded) {
      std::fprintf(stderr, "fastnav mcu upload: --map %s\n", loaded.error.c_str());
      return 2;
    }
    grid = std::make_unique<core::Grid<nav::kMaxMapSide, nav::kMaxMapSide>>();
    if (const std::string error = maps::to_core_grid(*loaded.value, *grid, frame); !error.empty()) {
      std::fprintf(stderr, "fastnav mcu upload: --map %s: %s\n", a.map.c_str(), error.c_str());
      return 2;
    }
  }
  if (!p.open_link) {
    std::fprintf(stderr, "fastnav mcu: not available on this platform\n");
    return 1;
  }
  auto opened = p.open_link(a.link, static_cast<hal::Micros>(a.connect_timeout_s * 1e6));
  if (!opened) {
    std::fprintf(stderr, "fastnav mcu %s: %s\n", a.action.c_str(), opened.error.c_str());
    return opened.kind == hal::Failure::bad_input ? 2 : 1;
  }
  std::signal(SIGPIPE, SIG_IGN);  // a board that went away is a closed link, not a death
  hal::ByteStream& link = **opened.value;
  // A number that differs from one run of the tool to the next (see McuClient).
  const auto first_sequence = static_cast<std::uint8_t>(std::chrono::steady_clock::now().time_since_epoch().count() >> 10U);
  McuClient board(link, *p.clock, first_sequence,
                  McuTiming{static_cast<hal::Micros>(a.reply_timeout_s * 1e6), a.attempts});

  if (a.action == "hello") {
    const auto r = board.hello();
    if (!r) return fail(a, r);
    if (a.json) {
      std::printf("%s\n", nlohmann::json{{"protocol_version", r.value->protocol_version},
                                         {"firmware_version", r.value->firmware_version},
                                         {"max_map_side", r.value->max_map_side}}
                              .dump()
                              .c_str());
    } else {
      std::printf("host link version %u, firmware %u, maps up to %u x %u cells\n", r.value->protocol_version,
                  r.value->firmware_version, r.value->max_map_side, r.value->max_map_side);
    }
    return 0;
  }
  if (a.action == "health") {
    const auto r = board.health();
    if (!r) return fail(a, r);
    const hl::Health& h = *r.value;
    if (a.json) {
      std::printf("%s\n", nlohmann::json{{"cycles", h.cycles},
                                         {"cycle_p50_us", h.cycle_p50_us},
                                         {"cycle_p99_us", h.cycle_p99_us},
                                         {"cycle_max_us", h.cycle_max_us},
                                         {"plan_max_us", h.plan_max_us},
                                         {"ram_bytes", h.ram_bytes},
                                         {"stack_bytes", h.stack_bytes},
                                         {"stack_used_bytes", h.stack_used_bytes},
                                         {"boots", h.boots},
                                         {"last_fault", h.last_fault}}
                              .dump()
                              .c_str());
    } else {
      std::printf("%u control cycles: compute p50 <= %u us, p99 <= %u us, max %u us; longest plan %u us; RAM %u bytes, "
                  "stack %u of %u bytes used; boot %u, last fault %u\n",
                  h.cycles, h.cycle_p50_us, h.cycle_p99_us, h.cycle_max_us, h.plan_max_us, h.ram_bytes, h.stack_used_bytes,
                  h.stack_bytes, h.boots, h.last_fault);
    }
    std::fflush(stdout);
    return 0;
  }
  if (a.action == "status") {
    const auto r = board.status();
    if (!r) return fail(a, r);
    print_status(*r.value, a.json);
    return 0;
  }
  if (a.action == "upload") {
    const auto r = board.upload(grid->view(), frame);
    if (!r) return fail(a, r);
    if (start) {
      const auto s = board.set_start(*start);
      if (!s) return fail(a, s);
    }
    if (a.json) {
      std::printf("%s\n", nlohmann::json{{"width", grid->width()}, {"height", grid->height()},
                                         {"resolution_m", frame.resolution_m}, {"chunks", *r.value},
                                         {"start_set", start.has_value()}}
                              .dump()
                              .c_str());
    } else {
      std::printf("uploaded %d x %d cells of %.3f m in %zu chunks%s\n", grid->width(), grid->height(), static_cast<double>(frame.resolution_m),
                  *r.value, start ? ", start set" : "");
    }
    return 0;
  }
  if (a.action == "goal") {
    if (start) {
      const auto s = board.set_start(*start);
      if (!s) return fail(a, s);
    }
    const auto r = board.set_goal(*goal);
    if (!r) return fail(a, r);
    if (!a.json) std::printf("run started to %.3f %.3f\n", static_cast<double>(goal->x()), static_cast<double>(goal->y()));
    if (a.json) std::printf("%s\n", nlohmann::json{{"started", true}, {"goal_x_m", goal->x()}, {"goal_y_m", goal->y()}}.dump().c_str());
    return 0;
  }
  if (a.action == "stop") {
    const auto r = board.stop();
    if (!r) return fail(a, r);
    if (!a.json) std::printf("stopped\n");
    if (a.json) std::printf("%s\n", nlohmann::json{{"stopped", true}}.dump().c_str());
    return 0;
  }
  // watch: the telemetry at --hz until --count messages, --seconds, or a terminal state with --until-done.
  const auto period_ms = static_cast<std::uint16_t>(std::lround(1000.0 / a.watch_hz));
  if (const auto r = board.subscribe(period_ms); !r) return fail(a, r);
  const hal::Micros end = a.seconds > 0 ? p.clock->now_us() + static_cast<hal::Micros>(a.seconds * 1e6) : -1;
  std::uint64_t received = 0;
  int rc = 0;
  while (a.count == 0 || received < a.count) {
    const hal::Micros now = p.clock->now_us();
    if (end >= 0 && now >= end) break;
    const hal::Micros wait = end >= 0 ? end - now : 4 * static_cast<hal::Micros>(period_ms) * hal::kMicrosPerMilli;
    const auto t = board.next_telemetry(wait);
    if (!t) {
      if (t.kind == hal::Failure::timed_out && end >= 0) break;
      rc = fail(a, t);
      break;
    }
    ++received;
    print_status(*t.value, a.json);
    const hl::BoardState s = t.value->state;
    if (a.until_done && (s == hl::BoardState::arrived || s == hl::BoardState::unreachable || s == hl::BoardState::fault)) break;
  }
  (void)board.subscribe(0);
  if (rc == 0 && received == 0) {
    std::fprintf(stderr, "fastnav mcu watch: %s: no telemetry came\n", a.link.c_str());
    return 1;
  }
  return rc;
}

}  // namespace fastnav::cli
