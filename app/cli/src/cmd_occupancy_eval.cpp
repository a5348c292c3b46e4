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
#include "stats.hpp"

namespace fastnav::cli {
namespace {

constexpr std::int32_t kMaxSide = 200;
using WorldGrid = core::Grid<kMaxSide, kMaxSide>;

struct Box {
  float x0, y0, x1, y1;  // metres
};

struct World {
  std::int32_t width = 0, height = 0;  // cells of 10 cm
  std::vector<Box> walls;              // in the known map and the world
  std::vector<Box> unknown_boxes;      // in the world only
  std::vector<core::Vec2> route;       // a closed loop of waypoints, metres
  core::Pose2 clear_view;              // where the robot looks at the first box when it is removed
};

World make_world(const std::string& name) {
  World w;
  if (name == "office") {
    // 16 m x 10 m: a dividing wall with two doorways, a loop through both rooms, four boxes.
    w.width = 160;
    w.height = 100;
    w.walls = {{7.9F, 0.0F, 8.1F, 3.5F}, {7.9F, 4.7F, 8.1F, 5.3F}, {7.9F, 6.5F, 8.1F, 10.0F}};
    w.unknown_boxes = {{3.0F, 2.0F, 3.6F, 2.6F}, {4.5F, 6.8F, 5.1F, 7.4F}, {11.0F, 2.5F, 11.8F, 3.1F},
                       {12.0F, 6.5F, 12.6F, 7.3F}};
    w.route = {{1.2F, 1.2F}, {6.5F, 1.2F}, {6.5F, 4.1F}, {14.5F, 4.1F}, {14.5F, 8.8F}, {9.5F, 8.8F},
               {9.5F, 5.9F}, {1.2F, 5.9F}};
    w.clear_view = core::Pose2{core::Vec2{1.4F, 2.3F}, 0.0F};
  } else {
    // The paper's room: 6 m x 8 m, two boxes the known map lacks (O1, O2).
    w.width = 60;
    w.height = 80;
    w.unknown_boxes = {{2.2F, 3.0F, 2.8F, 3.6F}, {3.3F, 4.6F, 3.9F, 5.2F}};
    w.route = {{1.0F, 1.0F}, {5.0F, 1.0F}, {5.0F, 7.0F}, {1.0F, 7.0F}};
    w.clear_view = core::Pose2{core::Vec2{1.0F, 3.3F}, 0.0F};
  }
  return w;
}

void paint(WorldGrid& g, const core::GridFrame& f, const Box& b, core::Cost c) {
  const core::CellXY lo = f.cell_of({b.x0 + 0.001F, b.y0 + 0.001F}), hi = f.cell_of({b.x1 - 0.001F, b.y1 - 0.001F});
  for (std::int32_t y = lo.y; y <= hi.y; ++y)
    for (std::int32_t x = lo.x; x <= hi.x; ++x) g.set({x, y}, c);
}

void build(WorldGrid& g, const World& w, const core::GridFrame& f, bool with_boxes) {
  g.resize(w.width, w.height);
  for (std::int32_t x = 0; x < w.width; ++x) {
    g.set({x, 0}, core::cost::lethal);
    g.set({x, w.height - 1}, core::cost::lethal);
  }
  for (std::int32_t y = 0; y < w.height; ++y) {
    g.set({0, y}, core::cost::lethal);
    g.set({w.width - 1, y}, core::cost::lethal);
  }
  for (const Box& b : w.walls) paint(g, f, b, core::cost::lethal);
  if (with_boxes)
    for (const Box& b : w.unknown_boxes) paint(g, f, b, core::cost::lethal);
}

// Poses along the route, one per 100 ms sweep: 0.25 m/s on the legs, 45 deg/s in the corners.
std::vector<core::Pose2> scripted_route(const World& w) {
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

int occupancy_eval_command(const OccupancyEvalArgs& args) {
  if (args.world != "room" && args.world != "office") {
    std::fprintf(stderr, "fastnav occupancy-eval: unknown world '%s' (room, office)\n", args.world.c_str());
    return 2;
  }
  const World w = make_world(args.world);
  const core::GridFrame frame{0.1F, core::Vec2::Zero()};
  auto truth = std::make_unique<WorldGrid>();
  auto known = std::make_unique<WorldGrid>();
  build(*truth, w, frame, true);
  build(*known, w, frame, false);
  auto occupancy = std::make_unique<core::OccupancyGrid<kMaxSide, kMaxSide>>();
  auto costmap = std::make_unique<core::Costmap<kMaxSide, kMaxSide>>();
  auto occ_changes = std::make_unique<core::CellList<16384>>();
  auto cost_changes = std::make_unique<core::CellList<65536>>();
  occupancy->reset(w.width, w.height);
  if (costmap->reset(known->view(), frame, core::CostmapParams{}) != core::CostmapStatus::ok) return 2;
  const core::SonarParams sonar;
  core::Random rng(args.seed);
  std::vector<double> micros;

  auto sweep = [&](const core::Pose2& robot) {
    core::SonarReading readings[8];
    core::Pose2 sensors[8];
    for (std::size_t k = 0; k < 8; ++k) {
      sensors[k] = core::compose(robot, core::kPioneer2dxFrontRing[k].pose());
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
  for (std::int32_t y = 0; y < w.height; ++y) {
    for (std::int32_t x = 0; x < w.width; ++x) {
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
  paint(*truth, frame, w.unknown_boxes.front(), core::cost::free_space);
  const Box& gone = w.unknown_boxes.front();
  const core::CellXY lo = frame.cell_of({gone.x0 + 0.001F, gone.y0 + 0.001F});
  const core::CellXY hi = frame.cell_of({gone.x1 - 0.001F, gone.y1 - 0.001F});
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
                args.world.c_str(), w.width, w.height, static_cast<unsigned long long>(args.seed), micros.size());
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
