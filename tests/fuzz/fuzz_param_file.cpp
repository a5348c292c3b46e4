// Fuzz target: ARIA robot parameter files (`.p`) through param_file_subclass and
// apply_param_file, onto the built-in entry the file's Subclass names (the p2dx otherwise), as
// `--robot-params` does. Aborts when an accepted file leaves a value the controller cannot use,
// or a refused one changes the parameters.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include "fastnav/pioneer/param_file.hpp"
#include "fastnav/pioneer/robot_table.hpp"

namespace {

namespace pn = fastnav::pioneer;
namespace core = fastnav::core;

void check(bool ok) {
  if (!ok) std::abort();
}

bool finite_positive(double v) { return std::isfinite(v) && v > 0; }
bool finite_non_negative(float v) { return std::isfinite(v) && v >= 0.0F; }

bool same_mount(const core::SonarMount& a, const core::SonarMount& b) {
  return a.x_m == b.x_m && a.y_m == b.y_m && a.heading_rad == b.heading_rad;
}

// Field by field: RobotParams has padding, so no memcmp.
bool same(const pn::RobotParams& a, const pn::RobotParams& b) {
  const core::RobotBody& x = a.robot.body;
  const core::RobotBody& y = b.robot.body;
  const core::MotionLimits& l = a.robot.limits;
  const core::MotionLimits& m = b.robot.limits;
  bool eq = a.robot_class.text == b.robot_class.text && a.subclass.text == b.subclass.text &&
            a.dist_conv_mm == b.dist_conv_mm && a.vel_conv_mm_s == b.vel_conv_mm_s &&
            a.range_conv_mm == b.range_conv_mm && a.angle_conv_rad == b.angle_conv_rad &&
            a.diff_conv == b.diff_conv && a.vel2_divisor_mm_s == b.vel2_divisor_mm_s &&
            a.front_bumpers == b.front_bumpers && a.rear_bumpers == b.rear_bumpers && x.radius_m == y.radius_m &&
            x.width_m == y.width_m && x.length_front_m == y.length_front_m && x.length_rear_m == y.length_rear_m &&
            x.wheel_track_m == y.wheel_track_m && l.max_speed_mps == m.max_speed_mps &&
            l.max_turn_rate_deg_s == m.max_turn_rate_deg_s && l.trans_accel_mps2 == m.trans_accel_mps2 &&
            l.trans_decel_mps2 == m.trans_decel_mps2 && l.rot_accel_deg_s2 == m.rot_accel_deg_s2 &&
            l.rot_decel_deg_s2 == m.rot_decel_deg_s2 && a.robot.sonars.count == b.robot.sonars.count;
  for (std::size_t i = 0; i < core::kMaxSonars; ++i)
    eq = eq && a.robot.sonars.present[i] == b.robot.sonars.present[i] &&
         same_mount(a.robot.sonars.units[i], b.robot.sonars.units[i]);
  return eq;
}

bool terminated(const pn::ModelName& n) { return n.text[pn::ModelName::kCapacity - 1] == '\0'; }

// What the controller relies on in parameters that came from a built-in entry and a good file.
void check_sane(const pn::RobotParams& p) {
  check(terminated(p.robot_class) && terminated(p.subclass));
  check(finite_positive(p.dist_conv_mm) && finite_positive(p.vel_conv_mm_s) && finite_positive(p.range_conv_mm));
  check(finite_positive(p.angle_conv_rad) && finite_positive(p.diff_conv));
  check(p.heading_units_per_turn() >= 1 && std::isfinite(p.heading_unit_rad()));
  check(p.vel2_divisor_mm_s >= 1 && p.front_bumpers <= 7 && p.rear_bumpers <= 7);
  const core::RobotBody& b = p.robot.body;
  check(std::isfinite(b.radius_m) && b.radius_m > 0.0F && b.radius_m < 5.0F);
  check(finite_non_negative(b.width_m) && finite_non_negative(b.length_front_m) &&
        finite_non_negative(b.length_rear_m));
  check(std::isfinite(b.wheel_track_m) && b.wheel_track_m > 0.0F);
  const core::MotionLimits& l = p.robot.limits;
  check(std::isfinite(l.max_speed_mps) && l.max_speed_mps > 0.0F);
  check(std::isfinite(l.max_turn_rate_deg_s) && l.max_turn_rate_deg_s > 0.0F);
  check(finite_non_negative(l.trans_accel_mps2) && finite_non_negative(l.trans_decel_mps2) &&
        finite_non_negative(l.rot_accel_deg_s2) && finite_non_negative(l.rot_decel_deg_s2));
  const core::SonarRing& r = p.robot.sonars;
  check(r.count <= core::kMaxSonars);
  for (std::size_t i = 0; i < core::kMaxSonars; ++i) {
    const core::SonarMount& u = r.units[i];
    check(std::isfinite(u.x_m) && std::isfinite(u.y_m) && std::isfinite(u.heading_rad));
    check(i < r.count || !r.present[i]);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const pn::ModelName subclass = pn::param_file_subclass(text);
  check(terminated(subclass) && subclass.view().size() < pn::ModelName::kCapacity);
  const pn::RobotParams* model = pn::find_model(subclass.view());
  pn::RobotParams params = model != nullptr ? *model : pn::pioneer_2dx();
  const pn::RobotParams before = params;

  const pn::ParamFileResult r = pn::apply_param_file(text, params);
  check(std::strlen(r.what) < 128 && terminated(r.key) && std::strlen(pn::to_string(r.status)) > 0);
  char message[160];
  const std::size_t n = pn::format_param_file_error(message, sizeof message, "fuzz.p", r);
  check(n < sizeof message && message[n] == '\0');
  if (!r) {
    check((r.line >= 1 || r.status == pn::ParamFileStatus::too_large) && std::strlen(r.what) > 0);
    check(same(params, before));
    return 0;
  }
  check(r.line == 0 && r.key.empty());
  check_sane(params);
  // A file that names a Subclass leaves that name in the parameters.
  if (!subclass.empty()) check(params.subclass.view() == subclass.view());
  return 0;
}
