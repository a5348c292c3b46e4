// fastnav occupancy-eval: drive a scripted route through a built-in world whose known map lacks
// some boxes, integrate every 8-sonar sweep into the occupancy grid and the costmap, and score
// what the sonars found against the ground truth.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "commands.hpp"
#include "fastnav/core/costmap.hpp"
#include "fastnav/scenarios/scenario.hpp"
#include "stats.hpp"

namespace fastnav::cli {
namespace {

constexpr std::int32_t kMaxSide = 200;

// The worlds come from the scenarios library (the same ones `fastnav sim` drives through);
// the eval adds the scripted route and where to look at the first box once it is removed.
struct Route {
  std::vector<core::Vec2> route;  // a closed loop of waypoints, metres
  core::Pose2 clear_view;         // where the robot looks at the first box when it is removed
};

Route make_route(const std::string& name) {
  Route w;
  if (name == "office") {
    // A loop through both rooms of the 16 m x 10 m office.
    w.route = {{1.2F, 1.2F}, {6.5F, 1.2F}, {6.5F, 4.1F}, {14.5F, 4.1F}, {14.5F, 8.8F}, {9.5F, 8.8F},
               {9.5F, 5.9F}, {1.2F, 5.9F}};
    w.clear_view = core::Pose2{core::Vec2{1.4F, 2.3F}, 0.0F};
  } else {
    // Around the paper's room, past O1 and O2.
    w.route = {{1.0F, 1.0F}, {5.0F, 1.0F}, {5.0F, 7.0F}, {1.0F, 7.0F}};
    w.clear_view = core::Pose2{core::Vec2{1.0F, 3.3F}, 0.0F};
  }
  return w;
}

// Poses along the route, one per 100 ms sweep: 0.25 m/s on the legs, 45 deg/s in the corners.
std::vector<core::Pose2> scripted_route(const Route& w) {
  std::vector<core::Pose2> poses;
  const float step = 0.025F, turn = core::deg_to_rad(4.5F);
  for (std::size_t i = 0; i < w.route.size(); ++i) {
    const core::Vec2 a = w.route[i], b = w.route[(i + 1) % w.route.size()];
    const float heading = std::atan2(b.y() - a.y(), b.x() - a.x());
    if (!poses.empty()) {  // turn on the spot toward the next leg
      float h = poses.back().heading;
      while (std::fabs(core::wrap_angle(heading - h)) > turn) {
        h = core::wrap_angle(h + std::copysign(turn, core::wrap_angle(heading - h)));
        poses.push_back({a, h});
      }
    }
    const float length = (b - a).norm();
    for (float s = 0.0F; s < length; s += step) poses.push_back({a + (s / length) * (b - a), heading});
  }
  return poses;
}

struct Scorer {
  std::size_t true_positive = 0, false_positive = 0, false_negative = 0, false_lethal = 0;
};

}  // namespace

int occupancy_eval_command(const OccupancyEvalArgs& args, const Platform& platform) {
  if (args.world != "room" && args.world != "office") {
    std::fprintf(stderr, "fastnav occupancy-eval: unknown world '%s' (room, office)\n", args.world.c_str());
    return 2;
  }
  const Route w = make_route(args.world);
  // The 2DX's front ring (numbers 0..7 of its model) senses; the scenario is built for its body.
  const std::optional<core::RobotDescription> p2dx = platform.robot_model ? platform.robot_model("p2dx") : std::nullopt;
  if (!p2dx || p2dx->sonars.count < 8) {
    std::fprintf(stderr, "fastnav occupancy-eval: this build has no Pioneer 2DX model\n");
    return 2;
  }
  scenarios::Scenario scenario =
      args.world == "office" ? scenarios::two_room_office(p2dx->body) : scenarios::paper_room(2, p2dx->body);
  const core::GridFrame frame = scenario.frame;
  scenarios::MapGrid* truth = scenario.world.get();
  const scenarios::KnownMap* known = scenario.known.get();
  const std::int32_t width = known->width(), height = known->height();
  auto occupancy = std::make_unique<core::OccupancyGrid<kMaxSide, kMaxSide>>();
  auto costmap = std::make_unique<core::Costmap<kMaxSide, kMaxSide>>();
  auto occ_changes = std::make_unique<core::CellList<16384>>();
  auto cost_changes = std::make_unique<core::CellList<65536>>();
  occupancy->reset(width, height);
  const core::SonarParams sonar;
  core::Random rng(args.seed);
  std::vector<double> micros;

  if (costmap->reset(known->view(), frame, core::CostmapParams::for_body(p2dx->body)) != core::CostmapStatus::ok) return 2;
  const core::SonarRing& ring = p2dx->sonars;
  auto sweep = [&](const core::Pose2& robot) {
    core::SonarReading readings[8];
    core::Pose2 sensors[8];
    for (std::size_t k = 0; k < 8; ++k) {
      sensors[k] = core::compose(robot, ring.units[k].pose());
      readings[k] = core::simulate_sonar(truth->view(), frame, sensors[k], sonar, rng);
    }
    const auto t0 = std::chrono::steady_clock::now();
    core::CellSpan occ = occ_changes->span();
    for (std::size_t k = 0; k < 8; ++k) occupancy->integrate(frame, sensors[k], readings[k], sonar, occ);
    core::CellSpan costs = cost_changes->span();
    costmap->update(*occupancy, occ, costs);
    micros.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  };

  const std::vector<core::Pose2> route = scripted_route(w);
  for (int lap = 0; lap < 2; ++lap)
    for (const core::Pose2& p : route) sweep(p);

  // Score over the cells the sonars observed (any evidence at all).
  Scorer s;
  for (std::int32_t y = 0; y < height; ++y) {
    for (std::int32_t x = 0; x < width; ++x) {
      const bool truly = truth->at({x, y}) == core::cost::lethal;
      if (!truly && costmap->at({x, y}) == core::cost::lethal) ++s.false_lethal;
      if (occupancy->log_odds({x, y}) == 0) continue;
      const bool marked = occupancy->state({x, y}) == core::CellState::occupied;
      if (marked && truly) ++s.true_positive;
      if (marked && !truly) ++s.false_positive;
      if (!marked && truly) ++s.false_negative;
    }
  }
  const double precision = s.true_positive + s.false_positive > 0
                               ? static_cast<double>(s.true_positive) / static_cast<double>(s.true_positive + s.false_positive)
                               : 0.0;
  const double recall = s.true_positive + s.false_negative > 0
                            ? static_cast<double>(s.true_positive) / static_cast<double>(s.true_positive + s.false_negative)
                            : 0.0;

  // Take the first box away and look at where it stood until no cell of it is marked.
  const scenarios::Box& gone = scenario.unknown_obstacles.front();
  scenarios::paint(*truth, frame, gone, core::cost::free_space);
  const scenarios::CellRange cells = scenarios::cells_of(gone, frame);
  const core::CellXY lo = cells.lo, hi = cells.hi;
  auto still_marked = [&] {
    for (std::int32_t y = lo.y; y <= hi.y; ++y)
      for (std::int32_t x = lo.x; x <= hi.x; ++x)
        if (occupancy->state({x, y}) == core::CellState::occupied || costmap->at({x, y}) == core::cost::lethal)
          return true;
    return false;
  };
  const bool was_marked = still_marked();
  int sweeps_to_clear = 0;
  while (still_marked() && sweeps_to_clear < 200) {
    sweep(w.clear_view);
    ++sweeps_to_clear;
  }
  const Summary us = summarize(micros);
  if (args.json) {
    nlohmann::json j{{"world", args.world},
                     {"seed", args.seed},
                     {"sweeps", micros.size()},
                     {"occupied_precision", precision},
                     {"occupied_recall", recall},
                     {"false_lethal_cells", s.false_lethal},
                     {"sweeps_to_clear", was_marked ? nlohmann::json(sweeps_to_clear) : nlohmann::json(nullptr)},
                     {"update_median_us", us.median},
                     {"update_p99_us", us.p99}};
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("occupancy-eval: world %s (%dx%d cells of 10 cm), seed %llu, %zu sweeps of 8 sonars\n",
                args.world.c_str(), width, height, static_cast<unsigned long long>(args.seed), micros.size());
    std::printf("  occupied precision %.3f, recall %.3f over observed cells (%zu true, %zu false, %zu missed)\n",
                precision, recall, s.true_positive, s.false_positive, s.false_negative);
    std::printf("  truly free cells lethal in the costmap: %zu\n", s.false_lethal);
    if (was_marked)
      std::printf("  a removed box cleared after %d sweeps of looking at it\n", sweeps_to_clear);
    else
      std::printf("  the removed box was never marked, so there was nothing to clear\n");
    std::printf("  one 8-sonar update with the costmap: median %.1f us, p99 %.1f us\n", us.median, us.p99);
  }
  return 0;
}

}  // namespace fastnav::cli
