#include "fastnav/pioneer/robot_table.hpp"

#include <array>

namespace fastnav::pioneer {
namespace {

// Numbers as ARIA's parameter files give them: millimetres, mm/s, deg/s, degrees.
struct SonarUnit {
  int x_mm, y_mm, heading_deg;
};
struct Body {
  int radius, width, length, front, rear;
};
struct Speeds {
  int max_velocity, max_rvelocity;
};
struct Factors {
  double angle, dist, vel, range, diff;
  int vel2_divisor;
};

// p2dx, p2de, p2df, p2d8, p2d8+, p2ce, p3dx, p3dx-sh: 16 units
constexpr SonarUnit kRing_p2dx[] = {
    {69, 136, 90},
    {114, 119, 50},
    {148, 78, 30},
    {166, 27, 10},
    {166, -27, -10},
    {148, -78, -30},
    {114, -119, -50},
    {69, -136, -90},
    {-157, -136, -90},
    {-203, -119, -130},
    {-237, -78, -150},
    {-255, -27, -170},
    {-255, 27, 170},
    {-237, 78, 150},
    {-203, 119, 130},
    {-157, 136, 90},
};
// p2at, p2at8, p2at8+, p2it, p3at, p3at-sh: 16 units
constexpr SonarUnit kRing_p2at[] = {
    {147, 136, 90},
    {193, 119, 50},
    {227, 79, 30},
    {245, 27, 10},
    {245, -27, -10},
    {227, -79, -30},
    {193, -119, -50},
    {147, -136, -90},
    {-144, -136, -90},
    {-189, -119, -130},
    {-223, -79, -150},
    {-241, -27, -170},
    {-241, 27, 170},
    {-223, 79, 150},
    {-189, 119, 130},
    {-144, 136, 90},
};
// p2pb, p2pp: 24 units
constexpr SonarUnit kRing_p2pb[] = {
    {69, 136, 90},
    {114, 119, 50},
    {148, 78, 30},
    {166, 27, 10},
    {166, -27, -10},
    {148, -78, -30},
    {114, -119, -50},
    {69, -136, -90},
    {-20, 136, 90},
    {24, 119, 50},
    {58, 78, 30},
    {77, 27, 10},
    {77, -27, -10},
    {58, -78, -30},
    {24, -119, -50},
    {-20, -136, -90},
    {-157, -136, -90},
    {-203, -119, -130},
    {-237, -78, -150},
    {-255, -27, -170},
    {-255, 27, 170},
    {-237, 78, 150},
    {-203, 119, 130},
    {-157, 136, 90},
};
// amigo: 8 units
constexpr SonarUnit kRing_amigo[] = {
    {76, 100, 90},
    {125, 75, 41},
    {150, 30, 15},
    {150, -30, -15},
    {125, -75, -41},
    {76, -100, -90},
    {-140, -58, -145},
    {-140, 58, 145},
};
// amigo-sh: 8 units
constexpr SonarUnit kRing_amigo_sh[] = {
    {70, 100, 90},
    {125, 75, 41},
    {144, 30, 15},
    {144, -30, -15},
    {120, -75, -41},
    {70, -100, -90},
    {-146, -58, -145},
    {-146, 58, 145},
};
// peoplebot-sh: 32 units
constexpr SonarUnit kRing_peoplebot_sh[] = {
    {69, 136, 90},
    {114, 119, 50},
    {148, 78, 30},
    {166, 27, 10},
    {166, -27, -10},
    {148, -78, -30},
    {114, -119, -50},
    {69, -136, -90},
    {-157, -136, -90},
    {-203, -119, -130},
    {-237, -78, -150},
    {-255, -27, -170},
    {-255, 27, 170},
    {-237, 78, 150},
    {-203, 119, 130},
    {-157, 136, 90},
    {-20, 136, 90},
    {24, 119, 50},
    {58, 78, 30},
    {77, 27, 10},
    {77, -27, -10},
    {58, -78, -30},
    {24, -119, -50},
    {-20, -136, -90},
    {-191, -136, -90},
    {-237, -119, -130},
    {-271, -78, -150},
    {-290, -27, -170},
    {-290, 27, 170},
    {-271, 78, 150},
    {-237, 119, 130},
    {-191, 136, 90},
};
// powerbot: 31 units
constexpr SonarUnit kRing_powerbot[] = {
    {152, 278, 90},
    {200, 267, 65},
    {241, 238, 45},
    {274, 200, 35},
    {300, 153, 25},
    {320, 96, 15},
    {332, 33, 5},
    {0, 0, -180},
    {332, -33, -5},
    {320, -96, -15},
    {300, -153, -25},
    {274, -200, -35},
    {241, -238, -45},
    {200, -267, -65},
    {152, -278, -90},
    {0, 0, -180},
    {-298, -278, -90},
    {-347, -267, -115},
    {-388, -238, -135},
    {-420, -200, -145},
    {-447, -153, -155},
    {-467, -96, -165},
    {-478, -33, -175},
    {0, 0, -180},
    {-478, 33, 175},
    {-467, 96, 165},
    {-447, 153, 155},
    {-420, 200, 145},
    {-388, 238, 135},
    {-347, 267, 115},
    {-298, 278, 90},
};
// pioneer-lx: 4 units
constexpr SonarUnit kRing_pioneer_lx[] = {
    {331, 61, 10},
    {331, -61, -10},
    {-317, 90, 164},
    {-317, -90, -164},
};
// seekurjr: no sonars
constexpr std::span<const SonarUnit> kRing_seekurjr{};
// patrolbot-sh: 16 units
constexpr SonarUnit kRing_patrolbot_sh[] = {
    {83, 229, 90},
    {169, 202, 55},
    {232, 134, 30},
    {263, 46, 10},
    {263, -46, -10},
    {232, -134, -30},
    {169, -202, -55},
    {83, -229, -90},
    {-83, -229, -90},
    {-169, -202, -125},
    {-232, -134, -150},
    {-263, -46, -170},
    {-263, 46, 170},
    {-232, 134, 150},
    {-169, 202, 125},
    {-83, 229, 90},
};
// pion1m, pion1x: 7 units
constexpr SonarUnit kRing_pion1m[] = {
    {100, 100, 90},
    {120, 80, 30},
    {130, 40, 15},
    {130, 0, 0},
    {130, -40, -15},
    {120, -80, -30},
    {100, -100, -90},
};

constexpr core::SonarRing ring_of(std::span<const SonarUnit> units) noexcept {
  core::SonarRing ring{};
  for (std::size_t i = 0; i < units.size() && i < core::kMaxSonars; ++i) {
    const SonarUnit& u = units[i];
    ring.units[i] = core::SonarMount{static_cast<float>(u.x_mm) / 1000.0F, static_cast<float>(u.y_mm) / 1000.0F,
                                     core::deg_to_rad(static_cast<float>(u.heading_deg))};
    // powerbot.p lists three numbers at (0, 0) -180: placeholders with no transducer.
    ring.present[i] = !(u.x_mm == 0 && u.y_mm == 0);
  }
  ring.count = static_cast<std::uint8_t>(units.size() < core::kMaxSonars ? units.size() : core::kMaxSonars);
  return ring;
}

constexpr RobotParams model(std::string_view robot_class, std::string_view subclass, Body b, Speeds s, Factors f,
                            int front_bumpers, int rear_bumpers, std::span<const SonarUnit> ring) noexcept {
  RobotParams p{};
  p.robot_class = robot_class;
  p.subclass = subclass;
  p.angle_conv_rad = f.angle;
  p.dist_conv_mm = f.dist;
  p.vel_conv_mm_s = f.vel;
  p.range_conv_mm = f.range;
  p.diff_conv = f.diff;
  p.vel2_divisor_mm_s = f.vel2_divisor;
  p.front_bumpers = static_cast<std::uint8_t>(front_bumpers);
  p.rear_bumpers = static_cast<std::uint8_t>(rear_bumpers);
  core::RobotBody& body = p.robot.body;
  body.radius_m = static_cast<float>(b.radius) / 1000.0F;
  body.width_m = static_cast<float>(b.width) / 1000.0F;
  // Files that give no front/rear split (0) centre the body on the axle.
  body.length_front_m = static_cast<float>(b.front > 0 ? b.front : b.length / 2) / 1000.0F;
  body.length_rear_m = static_cast<float>(b.rear > 0 ? b.rear : b.length - b.length / 2) / 1000.0F;
  body.wheel_track_m = static_cast<float>(2.0 / f.diff / 1000.0);
  p.robot.limits.max_speed_mps = static_cast<float>(s.max_velocity) / 1000.0F;
  p.robot.limits.max_turn_rate_deg_s = static_cast<float>(s.max_rvelocity);
  p.robot.sonars = ring_of(ring);
  return p;
}

// A plain array: GCC 12 puts a class-template-deduced constexpr std::array in .data (RAM on
// a microcontroller), an array of the named type in .rodata (flash).
constexpr RobotParams kModels[] = {
    model("Pioneer", "p2dx", {250, 425, 511, 210, 301}, {2200, 500}, {0.00153, 0.84, 1, 0.268, 0.0056, 20}, 0, 0, kRing_p2dx),
    model("Pioneer", "p2de", {250, 425, 511, 210, 301}, {2200, 500}, {0.00153, 0.969, 1, 0.268, 0.0056, 20}, 0, 0, kRing_p2dx),
    model("Pioneer", "p2df", {250, 425, 511, 210, 301}, {2200, 500}, {0.00153, 0.485, 1, 0.268, 0.006, 20}, 0, 0, kRing_p2dx),
    model("Pioneer", "p2d8", {250, 425, 511, 210, 301}, {2200, 500}, {0.00153, 0.485, 1, 1, 0.0056, 20}, 0, 0, kRing_p2dx),
    model("Pioneer", "p2d8+", {250, 425, 511, 210, 301}, {2200, 500}, {0.00153, 0.485, 1, 1, 0.0056, 20}, 0, 0, kRing_p2dx),
    model("Pioneer", "p2at", {500, 505, 626, 313, 313}, {1200, 300}, {0.00153, 1.32, 1, 0.268, 0.0034, 20}, 0, 0, kRing_p2at),
    model("Pioneer", "p2at8", {500, 505, 626, 313, 313}, {1200, 300}, {0.00153, 1.32, 1, 1, 0.0034, 20}, 0, 0, kRing_p2at),
    model("Pioneer", "p2at8+", {500, 505, 626, 313, 313}, {1200, 300}, {0.00153, 0.465, 1, 1, 0.0034, 20}, 0, 0, kRing_p2at),
    model("Pioneer", "p2ce", {250, 425, 511, 210, 301}, {2200, 500}, {0.00153, 0.826, 1, 0.268, 0.0057, 20}, 0, 0, kRing_p2dx),
    model("Pioneer", "p2it", {500, 505, 626, 313, 313}, {1200, 300}, {0.00153, 1.136, 1, 0.268, 0.0032, 20}, 0, 0, kRing_p2at),
    model("Pioneer", "p2pb", {300, 425, 513, 0, 0}, {2200, 500}, {0.00153, 0.424, 1, 0.268, 0.0056, 20}, 5, 5, kRing_p2pb),
    model("Pioneer", "p2pp", {300, 425, 513, 0, 0}, {2200, 500}, {0.00153, 0.485, 1, 0.268, 0.006, 20}, 5, 5, kRing_p2pb),
    model("Pioneer", "p3dx", {250, 425, 511, 210, 301}, {2200, 500}, {0.00153, 0.485, 1, 1, 0.0056, 20}, 0, 0, kRing_p2dx),
    model("Pioneer", "p3dx-sh", {250, 425, 511, 210, 301}, {2200, 500}, {0.00153, 1, 1, 1, 0.0056, 20}, 0, 0, kRing_p2dx),
    model("Pioneer", "p3at", {500, 505, 626, 313, 313}, {1200, 300}, {0.00153, 0.465, 1, 1, 0.0034, 20}, 0, 0, kRing_p2at),
    model("Pioneer", "p3at-sh", {500, 505, 626, 313, 313}, {1200, 300}, {0.00153, 1, 1, 1, 0.0034, 20}, 0, 0, kRing_p2at),
    model("Pioneer", "amigo", {180, 279, 330, 160, 170}, {1000, 300}, {0.00153, 0.5083, 0.6154, 1, 0.011, 20}, 0, 0, kRing_amigo),
    model("Pioneer", "amigo-sh", {180, 279, 330, 160, 170}, {1000, 300}, {0.00153, 1, 1, 1, 0.011, 20}, 0, 0, kRing_amigo_sh),
    model("Pioneer", "peoplebot-sh", {340, 425, 513, 0, 0}, {2200, 500}, {0.00153, 1, 1, 1, 0.006, 20}, 5, 5, kRing_peoplebot_sh),
    model("Pioneer", "powerbot", {550, 680, 911, 369, 542}, {2000, 360}, {0.00153, 0.5813, 1, 1, 0.00373, 20}, 7, 5, kRing_powerbot),
    model("MTX", "pioneer-lx", {348, 500, 696, 348, 348}, {2500, 180}, {0.00153, 1, 1, 1, 0.0056, 20}, 3, 3, kRing_pioneer_lx),
    model("Pioneer", "seekurjr", {600, 830, 1200, 600, 600}, {1200, 80}, {0.00153, 1, 1, 1, 0.0056, 20}, 4, 4, kRing_seekurjr),
    model("Pioneer", "patrolbot-sh", {250, 425, 510, 255, 255}, {2200, 500}, {0.00153, 1, 1, 1, 0.0056, 20}, 6, 6, kRing_patrolbot_sh),
    model("Pioneer", "pion1m", {220, 400, 500, 0, 0}, {400, 100}, {0.00614, 0.05066, 2.5332, 0.1734, 0.00333, 4}, 0, 0, kRing_pion1m),
    model("Pioneer", "pion1x", {220, 400, 500, 0, 0}, {400, 100}, {0.00614, 0.05066, 2.5332, 0.1734, 0.00333, 4}, 0, 0, kRing_pion1m),
};

constexpr char lower(char c) noexcept { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

}  // namespace

bool same_name(std::string_view a, std::string_view b) noexcept {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (lower(a[i]) != lower(b[i])) return false;
  return true;
}

std::span<const RobotParams> robot_models() noexcept { return kModels; }

const RobotParams* find_model(std::string_view subclass) noexcept {
  for (const RobotParams& p : kModels)
    if (same_name(p.subclass.view(), subclass)) return &p;
  return nullptr;
}

const RobotParams* find_robot(std::string_view robot_class, std::string_view subclass) noexcept {
  const RobotParams* p = find_model(subclass);
  return p != nullptr && same_name(p->robot_class.view(), robot_class) ? p : nullptr;
}

const RobotParams& pioneer_2dx() noexcept { return kModels[0]; }

}  // namespace fastnav::pioneer
