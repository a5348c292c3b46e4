#pragma once
// A navigation profile: every parameter of the controller, with the paper's two modes as named
// profiles. M1: sonar decision distance 50 mm, no action limiters; M2: 225 mm, limiters on.
// "fastnav" (the default) uses every echo the sonars give and the limiters. A plain value:
// the names, and the parameters by key, are the host's (app/nav_host/profiles.hpp).
#include <array>
#include <cstdint>

#include "fastnav/core/costmap.hpp"
#include "fastnav/core/geometry.hpp"
#include "fastnav/core/localizer.hpp"
#include "fastnav/core/occupancy.hpp"
#include "fastnav/core/robot.hpp"

namespace fastnav::nav {

/// The planner that searches from scratch (Profile::planner).
enum class SearchPlanner : std::uint8_t {
  astar,  ///< the fast A* (core/planner.hpp)
  jps,    ///< the jump-point search (core/jump_point.hpp): the same optimal costs, fewer expansions
};

struct Profile {
  // --- sensing ---
  /// An echo counts as an obstacle only within the robot's radius plus this (the paper's
  /// "sensors distance parameter"); farther echoes still clear the space before them.
  float decision_distance_m = 5.0F;
  float sonar_max_range_m = 5.0F;  ///< readings at or beyond echo_below_m() are "no echo"
  /// A reading below this is an echo: the no-echo range comes within 5 cm of the maximum.
  float echo_below_m() const noexcept { return sonar_max_range_m - 0.05F; }
  /// Half the sonar's beam: the cone the inverse model and the localizer's arcs span.
  float sonar_half_angle_deg = 12.5F;
  /// The inverse sonar model (the mapping-tuned default marks only the arc's middle, 15 % of
  /// the half-angle). Near echoes mark more of the arc: an obstacle at a cone's edge close
  /// by must not be missed, while far echoes stay narrow so doorways stay open.
  core::InverseSonarModel sonar_model{};
  float near_echo_m = 1.0F;              ///< echoes closer than this use near_hit_fraction
  float near_hit_fraction = 1.0F;
  /// The free evidence of a reading with no echo at all, on the beam's axis (an echo's own
  /// way to it keeps sonar_model.miss). A Polaroid sonar also hears nothing from a face met
  /// beyond its critical angle or when a ping is lost, so silence is weaker evidence than an echo.
  core::LogOdds no_echo_miss = -2;
  /// An echo within this of the range the known map alone gives in the same cone is the known
  /// wall's: it clears the way to it and marks nothing (a wall seen obliquely would otherwise
  /// mark the free cells before it). 0: every echo marks.
  float known_echo_tolerance_m = 0.10F;
  // --- planning ---
  /// The costmap's radii follow the robot's own radius (its model's RobotRadius): inscribed =
  /// radius + inscribed_margin_m, inflation = radius + inflation_margin_m. For the 2DX's
  /// 0.25 m: 0.32 and 0.60 m (the margin covers what a sonar cone cannot place exactly; 0.25
  /// and 0.45 had 17 contacts over random seeds 1-200 against 1 at 0.30). The radius is to cell
  /// centres: at 0.30 a centre one cell off an axis (0.316 m from a lethal centre) is only
  /// 0.255 m from that cell's square, inside the collision monitor's margin, and paths through
  /// such cells stood the robot still (issue 15: random seeds 742, 1113); at 0.32 the nearest
  /// centre a path may take is 0.29 m from a square. Over random seeds 1..1200 at typical and
  /// 1001..2000 at ideal: 0 wrong answers and 7 contacts, against 2 and 9 at 0.30.
  float inscribed_margin_m = 0.07F;
  float inflation_margin_m = 0.35F;
  /// The cost band's level, and radii set outright (`inscribed_radius_m`, `inflation_radius_m`;
  /// 0: follow the robot's radius and the margins above).
  core::CostmapParams costmap{};
  /// The costmap parameters for a robot of this radius. O(1).
  core::CostmapParams costmap_for(float robot_radius_m) const {
    core::CostmapParams c = costmap;
    if (c.inscribed_radius_m <= 0.0F) c.inscribed_radius_m = robot_radius_m + inscribed_margin_m;
    if (c.inflation_radius_m <= 0.0F) c.inflation_radius_m = robot_radius_m + inflation_margin_m;
    return c;
  }
  /// A cost change within this of the path ahead triggers a replan.
  float corridor_m = 0.35F;
  /// Replan this often anyway (seconds), keeping the new path only if it is clearly cheaper.
  float replan_period_s = 2.0F;
  /// Hysteresis: a periodic replan's path replaces the current one only below this fraction
  /// of the current path's remaining cost (against flipping between two near-equal routes).
  float replan_keep_fraction = 0.85F;
  /// D* Lite (repairs its last search) instead of the fast A* from scratch (the paper's
  /// approach, kept by M1 and M2). On a 1000 x 1000 office: p99 per cycle 0.22 ms against 45 ms.
  bool incremental_planner = true;
  /// The planner of the first plan, of every from-scratch replan and of the one-off searches
  /// (the closer look's on the known map): the fast A* or the jump-point search, both exact
  /// (the navigator plans 8-connected, octile, weight 1, which the jump-point search answers).
  /// With incremental_planner D* Lite still repairs: it makes its own first search at the first
  /// replan after the jump-point search's first plan. A storage without a jump-point search
  /// (the firmware's) refuses jps: StartError::no_jump_point_planner. Not faster on today's
  /// inflated costmaps (every cell of the inflation band is a level boundary, where jumps
  /// stop): from scratch on random rooms, seeds 1..40, replan median 88 us against 45 us.
  SearchPlanner planner = SearchPlanner::astar;
  // --- following ---
  float max_speed_mps = 0.4F;
  float max_turn_rate_deg_s = 90.0F;
  float accel_mps2 = 0.3F;
  float rot_accel_deg_s2 = 100.0F;
  float lookahead_m = 0.45F;
  /// At the start of a run the robot turns on the spot until it faces its path within this,
  /// so the front sonars sweep the way before it drives (60: the follower's usual threshold).
  float start_align_deg = 15.0F;
  /// Arrived when the belief is this near the goal. With localization at typical realism over
  /// random seeds 1..400 the truth then ends within 0.14 m of the goal (0.165 at 0.07, where
  /// a run ending with a 0.1 m pose error along a room no wall bounds near adds the two).
  float goal_tolerance_m = 0.04F;
  // --- action limiters (ARIA's ArActionLimiterForwards and ArActionAvoidFront) ---
  bool action_limiters = true;
  /// ArActionAvoidFront as well: a reflex that turns away from anything within 450 mm in a
  /// +-70 degree fan. Off by default: it fights the planner's paths, which pass obstacles at
  /// the inflation distance, and stalls the robot beside them.
  bool avoid_front = false;
  /// A collision monitor on the costmap: the speed is capped so the robot's disc stops before
  /// any lethal cell along the commanded arc (forward and backing up). The front sonars cannot
  /// see a corner the arc swings into or an obstacle beside the robot; the costmap remembers them.
  bool collision_monitor = true;
  float monitor_margin_m = 0.03F;  ///< kept between the disc and a lethal cell
  /// Once the monitor has held the robot still (for `monitor_creep_after_s`, from the next
  /// cycle at 0) inside monitor_margin_m, it lets it creep at up to `monitor_creep_mps` until
  /// `monitor_stop_margin_m` of the costmap's cells, for as long as the margin alone would hold
  /// it (the echoes keep the full margin). The inscribed radius keeps a path's cells outside
  /// the margin, but the follower's arcs between them can still enter it, and a robot held
  /// there gave its goal up (random seed 1113 at ideal, with creeping off). Measured with the
  /// 0.30 m inscribed radius: 16 contacts over seeds 401..800 at typical with a 0.015 m stop
  /// margin against 5 at 0.02 (nearer, any turn touches). 0: no creeping.
  float monitor_creep_mps = 0.05F;
  float monitor_stop_margin_m = 0.02F;
  float monitor_creep_after_s = 0.0F;
  /// The monitor also keeps the disc `monitor_suspect_margin_m` off the squares of cells near
  /// the robot the sonars have some evidence of (log-odds at least `monitor_suspect_log_odds`)
  /// but not yet enough to mark: a box corner heard at the edge of a few cones, then lost in
  /// the blind gap between the 50 and 90 degree sonars while the robot turns into it (issue 15:
  /// random seed 385 at typical). Cells beside a known obstacle are left to the map (a docked
  /// robot would be held by its own wall's stray evidence). A small margin: such cells are
  /// often free, and the planner does not see them. At typical over random seeds 1..1200:
  /// 0 contacts and 0 wrong answers, against 1 and 0 off; 0.02 m gave 1 contact. The price: at
  /// ideal, seed 284 (a goal past a box with 5 cm to spare) is given up, held by a smear cell in
  /// front of the box's face that looks to the sonars as seed 385's corner does. 0: off.
  int monitor_suspect_log_odds = 1;
  float monitor_suspect_margin_m = 0.01F;
  /// The monitor also sweeps the disc among the sonars' echoes of the last
  /// `monitor_echo_age_s` (in the robot's frame, moved back by the present motion for their
  /// age): what is heard now is there whatever the pose estimate's error and whether or not
  /// the map has marked it yet (a box forgotten by a closer look, a face heard late).
  bool monitor_echoes = true;
  float monitor_echo_age_s = 0.6F;
  /// An echo is swept as three points at its range: the axis and this far to each side, as
  /// the face may lie anywhere in the cone. At typical realism over random seeds 1..400: 1
  /// contact on the axis alone, 3 at 6 degrees, 0 at 9; the whole 12.5 degree cone stops the
  /// robot in a 0.8 m doorway narrowed by a box (seed 973).
  float monitor_echo_arc_deg = 9.0F;
  /// Look-rounds turn left and right by turns instead of always left: a wheel track that is
  /// not the nominal one turns the odometry's heading by a fixed fraction of every turn (3.6
  /// degrees a full turn at 1 %, which the sonars seldom correct) and turns both ways cancel
  /// it (random seed 5 at typical: 0.19 m of pose error without).
  bool alternate_look_rounds = true;
  /// The localizer does not score echoes ending in a closer look's doubt zones (away from known
  /// obstacles): the look forgot the marks of an obstacle that is still there, whose echoes
  /// drag the pose (random seed 315 at typical: 0.36 m without).
  bool localizer_skips_doubt_zones = true;
  /// The speed cap while the robot's centre is in an obstacle's inflation band, or on a cell at
  /// least as costly (the inscribed zone, unknown, costly terrain) (0: none): near
  /// walls, doorways and sensed boxes, where a box's face met at a slant stays silent until the
  /// robot is close, it stops within what the sonars see late. At typical realism over random
  /// seeds 1..1200: 67 collisions at 0.4 m/s, 22 at 0.2, for 10 % more time to arrive.
  float band_speed_mps = 0.2F;
  float stop_distance_m = 0.25F;
  float slow_distance_m = 1.0F;
  float slow_speed_mps = 0.2F;
  float avoid_distance_m = 0.45F;
  float avoid_speed_mps = 0.2F;
  float avoid_turn_deg = 15.0F;
  // --- recovery ---
  float backup_distance_m = 0.3F;
  float backup_speed_mps = 0.1F;
  float recovery_rotate_deg = 360.0F;  ///< a full turn in place to look around
  float clear_radius_m = 1.0F;         ///< occupancy cleared around the robot before re-sensing
  int max_recoveries = 6;              ///< without progress in between: then "unreachable"
  /// When only sensed obstacles close the known map's way: forget them there and go closer
  /// to look again, at most this many times before "unreachable".
  int max_closer_looks = 3;
  /// After a closer look, echoes only from this near may mark the forgotten places again.
  float closer_look_range_m = 1.0F;
  float progress_timeout_s = 15.0F;    ///< no progress toward the goal for this long: recover
  float progress_m = 0.2F;             ///< what counts as progress
  // --- localization ---
  /// Sonar Monte Carlo localization on the known map: the controller plans, follows and maps
  /// at the filter's estimate instead of the dead-reckoned odometry (the paper's M1 and M2).
  bool localization = true;
  /// How well the start pose is known: the particles start spread this much about it.
  float start_sigma_m = 0.10F;
  float start_sigma_deg = 3.0F;
  /// An estimate that moves farther than this from where odometry alone put it, in one cycle,
  /// is a jump: what the sonars marked near the robot is forgotten (it was placed at the wrong
  /// pose) and sensed again.
  float relocalize_jump_m = 0.15F;
  core::LocalizerParams localizer{};
  // --- run ---
  float max_time_s = 600.0F;  ///< a run that lasts longer ends as a fault ("time-out")
  float link_fault_timeout_s = 2.0F;
};

/// One profile value lowered to the robot's limit: the key, the robot's limit it met, and the
/// values before and after.
struct ProfileClamp {
  const char* key = "";
  const char* bound = "";
  float from = 0.0F, to = 0.0F;
};
/// The values clamp_to_robot lowered (at most the four it looks at). No heap.
struct ProfileClamps {
  std::array<ProfileClamp, 4> items{};
  std::uint8_t count = 0;
};

/// Lowers the profile's speeds, turn rate and accelerations to what the robot can do (a limit
/// of 0 is unknown and bounds nothing), and says which. O(1); allocates nothing.
ProfileClamps clamp_to_robot(Profile& profile, const core::MotionLimits& limits) noexcept;
}  // namespace fastnav::nav
