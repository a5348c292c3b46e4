// fastnav run: the navigation controller on a real link (a Pioneer, MobileSim/AMRISim, or
// fastnav-robot-sim), with a map file, a start pose and a goal.
#include <nlohmann/json.hpp>

#include <cstdio>

#include "commands.hpp"
#include "profile_overrides.hpp"
#include "fastnav/maps/movingai.hpp"
#include "fastnav/navigator/navigator.hpp"
#include "stats.hpp"

namespace fastnav::cli {
namespace {
constexpr hal::Micros kConnectTimeout = 10 * hal::kMicrosPerSecond;
constexpr std::int32_t kMaxSide = 1024;

/// The robot base as the navigator sees it, keeping a copy of the newest state it polled (for
/// the telemetry's motion and flags). Everything else is passed through.
class StateTap final : public hal::RobotBase {
 public:
  explicit StateTap(hal::RobotBase& base) : base_(base) {}
  hal::BaseStatus connect(hal::Micros timeout_us) override { return base_.connect(timeout_us); }
  hal::BaseStatus enable_motors(bool on) override { return base_.enable_motors(on); }
  hal::BaseStatus set_velocity(float v_mps, float w_radps) override { return base_.set_velocity(v_mps, w_radps); }
  hal::BaseStatus stop() override { return base_.stop(); }
  hal::BaseStatus emergency_stop() override { return base_.emergency_stop(); }
  hal::BaseStatus poll(hal::RobotState& state, hal::Micros wait_us) override {
    const hal::BaseStatus s = base_.poll(state, wait_us);
    if (s == hal::BaseStatus::ok) last_ = state;
    return s;
  }
  hal::RobotIdentity identity() const override { return base_.identity(); }
  core::RobotDescription description() const override { return base_.description(); }
  void disconnect() override { base_.disconnect(); }
  const hal::RobotState& last() const noexcept { return last_; }

 private:
  hal::RobotBase& base_;
  hal::RobotState last_{};
};

hal::NavigatorState telemetry_state(nav::NavState s) noexcept {
  switch (s) {
    case nav::NavState::idle: return hal::NavigatorState::idle;
    case nav::NavState::plan: return hal::NavigatorState::plan;
    case nav::NavState::follow: return hal::NavigatorState::follow;
    case nav::NavState::replan: return hal::NavigatorState::replan;
    case nav::NavState::recover: return hal::NavigatorState::recover;
    case nav::NavState::arrived: return hal::NavigatorState::arrived;
    case nav::NavState::unreachable: return hal::NavigatorState::unreachable;
    case nav::NavState::fault: return hal::NavigatorState::fault;
  }
  return hal::NavigatorState::unknown;
}
}  // namespace

int run_command(const RunArgs& a, const Platform& platform) {
  auto profile = nav::named_profile(a.mode);
  if (!profile) {
    std::fprintf(stderr, "fastnav run: unknown mode '%s' (m1, m2, fastnav)\n", a.mode.c_str());
    return 2;
  }
  if (const std::string error = apply_profile_overrides(*profile, a.config, a.set); !error.empty()) {
    std::fprintf(stderr, "fastnav run: %s\n", error.c_str());
    return 2;
  }
  const auto map = maps::load_movingai_map(a.map);
  if (!map) {
    std::fprintf(stderr, "fastnav run: --map %s\n", map.error.c_str());
    return 2;
  }
  auto grid = std::make_unique<core::Grid<kMaxSide, kMaxSide>>();
  if (maps::copy_to_grid(*map.value, *grid) != core::GridStatus::ok) {
    std::fprintf(stderr, "fastnav run: --map %s: over %d x %d cells\n", a.map.c_str(), kMaxSide, kMaxSide);
    return 2;
  }
  // The telemetry output first: a bad endpoint is a usage error, before the robot is touched.
  std::unique_ptr<hal::TelemetrySink> telemetry;
  if (!a.telemetry.empty()) {
    if (!platform.open_telemetry_sink) {
      std::fprintf(stderr, "fastnav run: --telemetry is not available on this platform\n");
      return 2;
    }
    OpenedTelemetrySink t = platform.open_telemetry_sink(TelemetrySinkRequest{a.telemetry, a.telemetry_hz});
    if (!t.sink) {
      std::fprintf(stderr, "fastnav run: --telemetry %s: %s\n", a.telemetry.c_str(), t.error.c_str());
      return t.bad_address ? 2 : 1;
    }
    telemetry = std::move(t.sink);
  } else if (a.telemetry_hz > 0) {
    std::fprintf(stderr, "fastnav run: --telemetry-hz needs --telemetry\n");
    return 2;
  }
  OpenedRobot opened = platform.open_robot(a.robot, a.robot_choice);
  if (!opened.base) {
    std::fprintf(stderr, "fastnav run: %s\n", opened.error.c_str());
    return opened.bad_address ? 2 : 1;
  }
  const hal::BaseStatus c = opened.base->connect(kConnectTimeout);
  if (c == hal::BaseStatus::refused) {
    std::fprintf(stderr,
                 "fastnav run: %s refused: %s; pass --robot-params FILE (an ARIA .p file) or --robot-model NAME to say "
                 "what it is\n",
                 a.robot.c_str(), opened.last_error ? opened.last_error().c_str() : "unknown robot");
    return 1;
  }
  if (c != hal::BaseStatus::ok) {
    std::fprintf(stderr, "fastnav run: cannot connect to %s: %s%s%s\n", a.robot.c_str(), hal::to_string(c),
                 opened.diagnostics ? ": " : "", opened.diagnostics ? opened.diagnostics().c_str() : "");
    return 1;
  }
  StateTap tap(*opened.base);
  nav::Navigator navigator(tap);
  nav::NavigatorSetup setup;
  const core::GridView view = grid->view();
  setup.known_map = &view;
  setup.frame = core::GridFrame{static_cast<float>(a.resolution_m), core::Vec2::Zero()};
  setup.start = core::Pose2{{static_cast<float>(a.start_x), static_cast<float>(a.start_y)},
                            core::deg_to_rad(static_cast<float>(a.start_heading_deg))};
  setup.goal = {static_cast<float>(a.goal_x), static_cast<float>(a.goal_y)};
  setup.profile = *profile;
  if (a.trace) setup.trace = [](const std::string& line) { std::fprintf(stderr, "  %s\n", line.c_str()); };
  const std::string error = navigator.start(setup);
  if (!error.empty()) {
    std::fprintf(stderr, "fastnav run: %s\n", error.c_str());
    opened.base->disconnect();
    return 2;
  }
  // A profile faster than the robot is clamped to the robot's limits: say so.
  for (const std::string& line : navigator.report().profile_clamped)
    std::fprintf(stderr, "fastnav run: profile clamped to the robot: %s\n", line.c_str());
  const auto publish = [&] {
    if (!telemetry) return;
    hal::TelemetryRecord record;
    record.pose = navigator.pose();
    record.robot = tap.last();
    record.state = telemetry_state(navigator.state());
    record.has_goal = true;
    record.goal = setup.goal;
    telemetry->publish(record);
  };
  publish();
  nav::NavState end = navigator.state();
  while (!nav::is_terminal(end)) {  // Navigator::run(), with a record after every cycle
    end = navigator.step();
    publish();
  }
  const nav::NavReport& r = navigator.report();
  const core::Pose2 pose = navigator.pose();
  const std::string model = opened.model_report ? opened.model_report().model : std::string();
  opened.base->disconnect();
  if (telemetry) telemetry->close();  // the final record goes out first
  const Summary cycle = summarize(r.cycle_us);
  if (a.json) {
    nlohmann::json j{{"arrived", end == nav::NavState::arrived},
                     {"unreachable", end == nav::NavState::unreachable},
                     {"state", nav::to_string(end)},
                     {"reason", r.reason},
                     {"time_s", r.time_s},
                     {"path_length_m", r.path_length_m},
                     {"replans", r.replans},
                     {"recoveries", r.recoveries},
                     {"final_x_m", pose.position.x()},
                     {"final_y_m", pose.position.y()},
                     {"cycle_p99_us", cycle.p99},
                     {"robot", a.robot},
                     {"model", model},
                     {"profile_clamped", r.profile_clamped}};
    if (telemetry) {
      j["telemetry"] = a.telemetry;
      j["telemetry_records"] = telemetry->records();
      j["telemetry_errors"] = telemetry->errors();
    }
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("run %s: %s%s%s after %.1f s; driven %.2f m, %u replans, %u recoveries; at (%.2f, %.2f) by odometry\n",
                a.robot.c_str(), nav::to_string(end), r.reason.empty() ? "" : ": ", r.reason.c_str(), r.time_s,
                r.path_length_m, r.replans, r.recoveries, static_cast<double>(pose.position.x()),
                static_cast<double>(pose.position.y()));
    if (telemetry)
      std::printf("  telemetry on %s: %llu records sent, %llu not sent\n", a.telemetry.c_str(),
                  static_cast<unsigned long long>(telemetry->records()),
                  static_cast<unsigned long long>(telemetry->errors()));
  }
  return end == nav::NavState::arrived ? 0 : 1;
}

}  // namespace fastnav::cli
