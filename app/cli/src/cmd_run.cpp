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
  OpenedRobot opened = platform.open_robot(a.robot);
  if (!opened.base) {
    std::fprintf(stderr, "fastnav run: %s\n", opened.error.c_str());
    return opened.bad_address ? 2 : 1;
  }
  const hal::BaseStatus c = opened.base->connect(kConnectTimeout);
  if (c != hal::BaseStatus::ok) {
    std::fprintf(stderr, "fastnav run: cannot connect to %s: %s%s%s\n", a.robot.c_str(), hal::to_string(c),
                 opened.diagnostics ? ": " : "", opened.diagnostics ? opened.diagnostics().c_str() : "");
    return 1;
  }
  nav::Navigator navigator(*opened.base);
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
  const nav::NavState end = navigator.run();
  const nav::NavReport& r = navigator.report();
  const core::Pose2 pose = navigator.pose();
  opened.base->disconnect();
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
                     {"robot", a.robot}};
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("run %s: %s%s%s after %.1f s; driven %.2f m, %u replans, %u recoveries; at (%.2f, %.2f) by odometry\n",
                a.robot.c_str(), nav::to_string(end), r.reason.empty() ? "" : ": ", r.reason.c_str(), r.time_s,
                r.path_length_m, r.replans, r.recoveries, static_cast<double>(pose.position.x()),
                static_cast<double>(pose.position.y()));
  }
  return end == nav::NavState::arrived ? 0 : 1;
}

}  // namespace fastnav::cli
