#include "fastnav/nav_host/profiles.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>

namespace fastnav::nav_host {
namespace {

using nav::Profile;

using Setter = std::function<std::string(Profile&, const std::string&)>;

std::optional<double> number(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string range_error(const std::string& text, double lo, double hi) {
  return "'" + text + "' is not a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

Setter real(float Profile::*field, double lo, double hi) {
  return [field, lo, hi](Profile& p, const std::string& text) -> std::string {
    const auto v = number(text);
    if (!v || *v < lo || *v > hi) return range_error(text, lo, hi);
    p.*field = static_cast<float>(*v);
    return {};
  };
}

/// A field of one of the profile's parameter structs.
template <class Part>
Setter real(Part Profile::*part, float Part::*field, double lo, double hi) {
  return [part, field, lo, hi](Profile& p, const std::string& text) -> std::string {
    const auto v = number(text);
    if (!v || *v < lo || *v > hi) return range_error(text, lo, hi);
    (p.*part).*field = static_cast<float>(*v);
    return {};
  };
}

Setter integer(int Profile::*field, int lo, int hi) {
  return [field, lo, hi](Profile& p, const std::string& text) -> std::string {
    const auto v = number(text);
    if (!v || *v != std::floor(*v) || *v < lo || *v > hi) return "'" + text + "' is not a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    p.*field = static_cast<int>(*v);
    return {};
  };
}

Setter flag(bool Profile::*field) {
  return [field](Profile& p, const std::string& text) -> std::string {
    if (text == "1" || text == "true" || text == "on") p.*field = true;
    else if (text == "0" || text == "false" || text == "off") p.*field = false;
    else return "'" + text + "' is not on/off";
    return {};
  };
}

const std::map<std::string, Setter>& setters() {
  static const std::map<std::string, Setter> table = {
      {"decision_distance_m", real(&Profile::decision_distance_m, 0.0, 10.0)},
      {"sonar_max_range_m", real(&Profile::sonar_max_range_m, 0.2, 10.0)},
      {"sonar_half_angle_deg", real(&Profile::sonar_half_angle_deg, 1.0, 45.0)},
      // Radii set outright; the navigator refuses a pair whose inflation is below the inscribed.
      {"inflation_radius_m", real(&Profile::costmap, &core::CostmapParams::inflation_radius_m, 0.05, 3.0)},
      {"inscribed_radius_m", real(&Profile::costmap, &core::CostmapParams::inscribed_radius_m, 0.05, 3.0)},
      {"inscribed_margin_m", real(&Profile::inscribed_margin_m, 0.0, 1.0)},
      {"inflation_margin_m", real(&Profile::inflation_margin_m, 0.0, 3.0)},
      {"sonar_hit_fraction", [](Profile& p, const std::string& t) -> std::string {
         const auto v = number(t);
         if (!v || *v < 0.0 || *v > 1.0) return "'" + t + "' is not a fraction in [0, 1]";
         p.sonar_model.hit_fraction = static_cast<float>(*v);
         return {};
       }},
      {"near_echo_m", real(&Profile::near_echo_m, 0.0, 10.0)},
      {"near_hit_fraction", real(&Profile::near_hit_fraction, 0.0, 1.0)},
      {"no_echo_miss", [](Profile& p, const std::string& t) -> std::string {
         const auto v = number(t);
         if (!v || *v != std::floor(*v) || *v < -30.0 || *v > 0.0) return "'" + t + "' is not a whole number in [-30, 0]";
         p.no_echo_miss = static_cast<core::LogOdds>(*v);
         return {};
       }},
      {"known_echo_tolerance_m", real(&Profile::known_echo_tolerance_m, 0.0, 1.0)},
      {"corridor_m", real(&Profile::corridor_m, 0.0, 5.0)},
      {"replan_period_s", real(&Profile::replan_period_s, 0.1, 3600.0)},
      {"replan_keep_fraction", real(&Profile::replan_keep_fraction, 0.0, 1.0)},
      {"incremental_planner", flag(&Profile::incremental_planner)},
      {"planner", [](Profile& p, const std::string& t) -> std::string {
         if (t == "astar") p.planner = nav::SearchPlanner::astar;
         else if (t == "jps") p.planner = nav::SearchPlanner::jps;
         else return "'" + t + "' is not astar or jps";
         return {};
       }},
      {"max_speed_mps", real(&Profile::max_speed_mps, 0.01, 2.2)},
      {"max_turn_rate_deg_s", real(&Profile::max_turn_rate_deg_s, 1.0, 500.0)},
      {"accel_mps2", real(&Profile::accel_mps2, 0.01, 2.0)},
      {"rot_accel_deg_s2", real(&Profile::rot_accel_deg_s2, 1.0, 500.0)},
      {"lookahead_m", real(&Profile::lookahead_m, 0.05, 5.0)},
      {"start_align_deg", real(&Profile::start_align_deg, 1.0, 180.0)},
      {"goal_tolerance_m", real(&Profile::goal_tolerance_m, 0.01, 2.0)},
      {"action_limiters", flag(&Profile::action_limiters)},
      {"avoid_front", flag(&Profile::avoid_front)},
      {"collision_monitor", flag(&Profile::collision_monitor)},
      {"band_speed_mps", real(&Profile::band_speed_mps, 0.0, 2.2)},
      {"monitor_margin_m", real(&Profile::monitor_margin_m, 0.0, 1.0)},
      {"monitor_creep_mps", real(&Profile::monitor_creep_mps, 0.0, 0.5)},
      {"monitor_stop_margin_m", real(&Profile::monitor_stop_margin_m, 0.0, 1.0)},
      {"monitor_creep_after_s", real(&Profile::monitor_creep_after_s, 0.0, 60.0)},
      {"monitor_echoes", flag(&Profile::monitor_echoes)},
      {"monitor_echo_age_s", real(&Profile::monitor_echo_age_s, 0.0, 5.0)},
      {"monitor_echo_arc_deg", real(&Profile::monitor_echo_arc_deg, 0.0, 45.0)},
      {"alternate_look_rounds", flag(&Profile::alternate_look_rounds)},
      {"localizer_skips_doubt_zones", flag(&Profile::localizer_skips_doubt_zones)},
      {"stop_distance_m", real(&Profile::stop_distance_m, 0.0, 5.0)},
      {"slow_distance_m", real(&Profile::slow_distance_m, 0.0, 10.0)},
      {"slow_speed_mps", real(&Profile::slow_speed_mps, 0.0, 2.2)},
      {"avoid_distance_m", real(&Profile::avoid_distance_m, 0.0, 5.0)},
      {"avoid_speed_mps", real(&Profile::avoid_speed_mps, 0.0, 2.2)},
      {"avoid_turn_deg", real(&Profile::avoid_turn_deg, 0.0, 90.0)},
      {"backup_distance_m", real(&Profile::backup_distance_m, 0.0, 2.0)},
      {"backup_speed_mps", real(&Profile::backup_speed_mps, 0.01, 1.0)},
      {"recovery_rotate_deg", real(&Profile::recovery_rotate_deg, 0.0, 720.0)},
      {"clear_radius_m", real(&Profile::clear_radius_m, 0.0, 5.0)},
      {"max_recoveries", integer(&Profile::max_recoveries, 0, 100)},
      {"max_closer_looks", integer(&Profile::max_closer_looks, 0, 100)},
      {"monitor_suspect_log_odds", integer(&Profile::monitor_suspect_log_odds, 0, 30)},
      {"monitor_suspect_margin_m", real(&Profile::monitor_suspect_margin_m, 0.0, 0.5)},
      {"closer_look_range_m", real(&Profile::closer_look_range_m, 0.0, 10.0)},
      {"progress_timeout_s", real(&Profile::progress_timeout_s, 1.0, 3600.0)},
      {"progress_m", real(&Profile::progress_m, 0.01, 10.0)},
      {"localization", flag(&Profile::localization)},
      {"start_sigma_m", real(&Profile::start_sigma_m, 0.0, 2.0)},
      {"start_sigma_deg", real(&Profile::start_sigma_deg, 0.0, 90.0)},
      {"relocalize_jump_m", real(&Profile::relocalize_jump_m, 0.01, 10.0)},
      {"localizer.particles", [](Profile& p, const std::string& t) -> std::string {
         const auto v = number(t);
         if (!v || *v != std::floor(*v) || *v < 1 || *v > 100000) return "'" + t + "' is not a whole number in [1, 100000]";
         p.localizer.particles = static_cast<std::uint32_t>(*v);
         return {};
       }},
      {"localizer.turn_per_turn", real(&Profile::localizer, &core::LocalizerParams::turn_per_turn, 0.0, 2.0)},
      {"localizer.turn_per_metre", real(&Profile::localizer, &core::LocalizerParams::turn_per_metre, 0.0, 2.0)},
      {"localizer.travel_per_metre", real(&Profile::localizer, &core::LocalizerParams::travel_per_metre, 0.0, 2.0)},
      {"localizer.travel_per_turn", real(&Profile::localizer, &core::LocalizerParams::travel_per_turn, 0.0, 2.0)},
      {"localizer.hit_sigma_m", real(&Profile::localizer, &core::LocalizerParams::hit_sigma_m, 0.005, 2.0)},
      {"localizer.z_hit", real(&Profile::localizer, &core::LocalizerParams::z_hit, 0.0, 1.0)},
      {"localizer.z_rand", real(&Profile::localizer, &core::LocalizerParams::z_rand, 0.0, 1.0)},
      {"localizer.update_travel_m", real(&Profile::localizer, &core::LocalizerParams::update_travel_m, 0.0, 5.0)},
      {"localizer.resample_below", real(&Profile::localizer, &core::LocalizerParams::resample_below, 0.0, 1.0)},
      {"max_time_s", real(&Profile::max_time_s, 1.0, 86400.0)},
      {"link_fault_timeout_s", real(&Profile::link_fault_timeout_s, 0.1, 60.0)},
  };
  return table;
}

}  // namespace

std::string to_string(const nav::ProfileClamp& c) {
  char line[160];
  std::snprintf(line, sizeof line, "%s %.3g -> %.3g (the robot's %s)", c.key, static_cast<double>(c.from),
                static_cast<double>(c.to), c.bound);
  return line;
}

std::optional<nav::Profile> named_profile(const std::string& name) {
  Profile p;
  if (name == "fastnav") return p;
  if (name == "m1") {
    p.decision_distance_m = 0.05F;
    p.action_limiters = false;
    p.collision_monitor = false;
    p.start_align_deg = 60.0F;  // the follower's usual threshold: the paper's robot just drives
    p.incremental_planner = false;
    p.max_closer_looks = 0;
    p.localization = false;  // the paper's robot drove on its odometry
    p.goal_tolerance_m = 0.10F;
    p.no_echo_miss = p.sonar_model.miss;  // silence clears as an echo's way: the rows as measured
    p.alternate_look_rounds = false;      // the rows as measured
    p.inscribed_margin_m = 0.05F;
    return p;
  }
  if (name == "m2") {
    p.decision_distance_m = 0.225F;
    p.action_limiters = true;
    p.collision_monitor = false;  // the paper's limiters only
    p.start_align_deg = 60.0F;
    p.incremental_planner = false;
    p.max_closer_looks = 0;
    p.localization = false;  // the paper's robot drove on its odometry
    p.goal_tolerance_m = 0.10F;
    p.no_echo_miss = p.sonar_model.miss;  // silence clears as an echo's way: the rows as measured
    p.alternate_look_rounds = false;      // the rows as measured
    p.inscribed_margin_m = 0.05F;
    return p;
  }
  return std::nullopt;
}

std::string profile_parameter_names() {
  std::string names;
  for (const auto& [key, setter] : setters()) names += (names.empty() ? "" : ", ") + key;
  return names;
}

std::string set_parameter(Profile& profile, const std::string& key, const std::string& value) {
  const auto it = setters().find(key);
  if (it == setters().end()) return "unknown parameter '" + key + "' (" + profile_parameter_names() + ")";
  const std::string error = it->second(profile, value);
  return error.empty() ? error : key + ": " + error;
}

}  // namespace fastnav::nav_host
