// fastnav probe: connect to a robot, report what it says of itself, its SIP rate and sonars,
// and with --drive move it a little and report the odometry change.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <optional>
#include <set>
#include <string>

#include "commands.hpp"
#include "fastnav/core/geometry.hpp"

namespace fastnav::cli {
namespace {

constexpr hal::Micros kCycle = 100 * hal::kMicrosPerMilli;  // the SIP period

struct ProbeReport {
  bool connected = false;
  std::string error;
  hal::RobotIdentity identity{};
  std::uint32_t sips = 0;
  double sip_seconds = 0.0;
  std::set<int> sonars;
  bool drove = false;
  double dx_mm = 0.0, dy_mm = 0.0, dtheta_deg = 0.0;
  std::string diagnostics;
  std::optional<RobotModelReport> model;

  double sip_hz() const { return sip_seconds > 0.0 && sips > 1 ? (sips - 1) / sip_seconds : 0.0; }
};

std::string text(const std::array<char, 32>& a) { return std::string(a.data()); }

/// Polls for `seconds`, counting SIPs and sonars; feeds `command` every cycle when given.
template <class Command>
hal::BaseStatus watch(hal::RobotBase& robot, const Platform& p, double seconds, ProbeReport& r,
                      hal::RobotState& state, Command&& command, hal::Micros& first, hal::Micros& last) {
  const hal::Micros end = p.clock->now_us() + static_cast<hal::Micros>(seconds * 1e6);
  while (p.clock->now_us() < end) {
    command();
    const hal::BaseStatus s = robot.poll(state, kCycle * 2);
    if (s == hal::BaseStatus::ok) {
      if (first < 0) first = state.stamp_us;
      last = state.stamp_us;
      ++r.sips;
      for (std::size_t i = 0; i < state.sonar_count; ++i)
        if (state.sonars[i].fresh) r.sonars.insert(static_cast<int>(i));
    } else if (s != hal::BaseStatus::timeout) {
      return s;
    }
  }
  return hal::BaseStatus::ok;
}

void print(const ProbeReport& r, const ProbeArgs& a) {
  if (a.json) {
    nlohmann::json j{{"connected", r.connected},
                     {"robot", a.robot},
                     {"name", text(r.identity.name)},
                     {"class", text(r.identity.robot_class)},
                     {"subclass", text(r.identity.subclass)},
                     {"sips", r.sips},
                     {"sip_hz", r.sip_hz()},
                     {"sonars", r.sonars}};
    if (!r.error.empty()) j["error"] = r.error;
    if (r.drove) {
      j["drive_dx_mm"] = r.dx_mm;
      j["drive_dy_mm"] = r.dy_mm;
      j["drive_dtheta_deg"] = r.dtheta_deg;
    } else {
      j["drive_dx_mm"] = nullptr;
      j["drive_dtheta_deg"] = nullptr;
    }
    if (!r.diagnostics.empty()) j["link"] = r.diagnostics;
    if (r.model) {
      const RobotModelReport& m = *r.model;
      j["model"] = m.model;
      j["params_source"] = m.params_source;
      j["dist_conv"] = m.dist_conv;
      j["angle_conv"] = m.angle_conv;
      j["vel_conv"] = m.vel_conv;
      j["range_conv"] = m.range_conv;
      j["diff_conv"] = m.diff_conv;
      j["vel2_divisor"] = m.vel2_divisor;
      j["sonar_count"] = m.sonar_count;
      nlohmann::json config = nlohmann::json::object();
      for (std::size_t i = 0; i < m.config.size(); ++i) {
        const auto& [key, value] = m.config[i];
        if (m.config_is_number(i)) config[key] = std::stoll(value);
        else config[key] = value.substr(1, value.size() - 2);
      }
      j["config"] = m.has_config ? config : nlohmann::json(nullptr);
    }
    std::printf("%s\n", j.dump().c_str());
    return;
  }
  if (!r.connected) {
    std::printf("probe %s: not connected: %s\n", a.robot.c_str(), r.error.c_str());
    return;
  }
  std::printf("probe %s: connected\n", a.robot.c_str());
  std::printf("  robot     name '%s', class '%s', subclass '%s'\n", r.identity.name.data(),
              r.identity.robot_class.data(), r.identity.subclass.data());
  if (r.model) {
    const RobotModelReport& m = *r.model;
    std::printf("  model     %s (%s): DistConv %g, AngleConv %g, VelConv %g, RangeConv %g, DiffConv %g, Vel2Div %d, %d sonars\n",
                m.model.c_str(), m.params_source.c_str(), m.dist_conv, m.angle_conv, m.vel_conv, m.range_conv, m.diff_conv,
                m.vel2_divisor, m.sonar_count);
    if (!m.has_config) std::printf("  CONFIG    none (the robot did not answer CONFIG)\n");
    else {
      std::printf("  CONFIG   ");
      for (const auto& [key, value] : m.config) std::printf(" %s=%s", key.c_str(), value.c_str());
      std::printf("\n");
    }
  }
  std::printf("  SIPs      %u in %.2f s: %.2f Hz\n", r.sips, r.sip_seconds, r.sip_hz());
  std::printf("  sonars   ");
  for (int n : r.sonars) std::printf(" %d", n);
  std::printf("%s\n", r.sonars.empty() ? " none" : "");
  if (r.drove)
    std::printf("  drive     200 mm/s for 2 s, 20 deg/s for 2 s, stop: dx %.0f mm, dy %.0f mm, dtheta %.1f deg\n",
                r.dx_mm, r.dy_mm, r.dtheta_deg);
  if (!r.diagnostics.empty()) std::printf("  link      %s\n", r.diagnostics.c_str());
  if (!r.error.empty()) std::printf("  error     %s\n", r.error.c_str());
}

}  // namespace

int probe_command(const ProbeArgs& a, const Platform& p) {
  auto handle = p.open_robot(a.robot, a.robot_choice);
  if (!handle) {
    std::fprintf(stderr, "fastnav probe: %s\n", handle.error.c_str());
    return exit_status(handle.kind);
  }
  RobotHandle& opened = *handle.value;
  hal::RobotBase& robot = *opened.base;
  ProbeReport r;
  const hal::BaseStatus c = robot.connect(static_cast<hal::Micros>(a.robot_choice.connect_timeout_s * 1e6));
  if (c != hal::BaseStatus::ok) {
    r.error = std::string(hal::to_string(c)) + (opened.diagnostics ? ": " + opened.diagnostics() : "");
    if (c == hal::BaseStatus::refused)
      std::fprintf(stderr,
                   "fastnav probe: %s; pass --robot-params FILE (an ARIA .p file) or --robot-model NAME to say what it is\n",
                   opened.last_error ? opened.last_error().c_str() : "the robot was refused");
    print(r, a);
    return 1;
  }
  r.connected = true;
  r.identity = robot.identity();
  if (opened.model_report) r.model = opened.model_report();

  hal::RobotState state{};
  hal::Micros first = -1, last = -1;
  hal::BaseStatus s = watch(robot, p, a.seconds, r, state, [] {}, first, last);
  if (s == hal::BaseStatus::ok && a.drive) {
    const core::Pose2 start = state.odometry;
    float heading_change = 0.0F, previous = start.heading;
    auto track = [&] {
      heading_change += core::wrap_angle(state.odometry.heading - previous);
      previous = state.odometry.heading;
    };
    s = robot.enable_motors(true);
    const float w = core::deg_to_rad(20.0F);
    if (s == hal::BaseStatus::ok)
      s = watch(robot, p, 2.0, r, state, [&] { (void)robot.set_velocity(0.2F, 0.0F); track(); }, first, last);
    if (s == hal::BaseStatus::ok)
      s = watch(robot, p, 2.0, r, state, [&] { (void)robot.set_velocity(0.0F, w); track(); }, first, last);
    (void)robot.stop();
    if (s == hal::BaseStatus::ok)  // let it come to rest before reading the change
      s = watch(robot, p, 1.0, r, state, [&] { track(); }, first, last);
    track();
    r.drove = s == hal::BaseStatus::ok;
    r.dx_mm = static_cast<double>(state.odometry.position.x() - start.position.x()) * 1000.0;
    r.dy_mm = static_cast<double>(state.odometry.position.y() - start.position.y()) * 1000.0;
    r.dtheta_deg = static_cast<double>(heading_change) * 180.0 / static_cast<double>(core::kPi);
    (void)robot.enable_motors(false);
  }
  r.sip_seconds = first >= 0 && last > first ? static_cast<double>(last - first) / 1e6 : 0.0;
  if (s != hal::BaseStatus::ok) r.error = hal::to_string(s);
  if (opened.diagnostics) r.diagnostics = opened.diagnostics();
  robot.disconnect();
  print(r, a);
  return s == hal::BaseStatus::ok ? 0 : 1;
}

}  // namespace fastnav::cli
