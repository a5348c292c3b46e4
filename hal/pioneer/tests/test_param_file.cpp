// The `.p` file reader (param_file.hpp; the format in pioneer/ROBOT-PARAMS.md): every key lands
// where it should, a partial file keeps the rest of a built-in entry, every built-in model
// survives a write/read round trip, and malformed files are refused by line and key with the
// parameters untouched.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>

#include "alloc_counter.hpp"
#include "fastnav/pioneer/param_file.hpp"
#include "fastnav/pioneer/robot_table.hpp"

using namespace fastnav::pioneer;
namespace core = fastnav::core;

namespace {

bool same_ring(const core::SonarRing& a, const core::SonarRing& b) {
  if (a.count != b.count) return false;
  for (std::size_t i = 0; i < core::kMaxSonars; ++i) {
    const core::SonarMount& u = a.units[i];
    const core::SonarMount& v = b.units[i];
    if (a.present[i] != b.present[i] || u.x_m != v.x_m || u.y_m != v.y_m || u.heading_rad != v.heading_rad)
      return false;
  }
  return true;
}

bool same_body(const core::RobotBody& a, const core::RobotBody& b) {
  return a.radius_m == b.radius_m && a.width_m == b.width_m && a.length_front_m == b.length_front_m &&
         a.length_rear_m == b.length_rear_m && a.wheel_track_m == b.wheel_track_m;
}

bool same_limits(const core::MotionLimits& a, const core::MotionLimits& b) {
  return a.max_speed_mps == b.max_speed_mps && a.max_turn_rate_deg_s == b.max_turn_rate_deg_s &&
         a.trans_accel_mps2 == b.trans_accel_mps2 && a.trans_decel_mps2 == b.trans_decel_mps2 &&
         a.rot_accel_deg_s2 == b.rot_accel_deg_s2 && a.rot_decel_deg_s2 == b.rot_decel_deg_s2;
}

bool same_factors(const RobotParams& a, const RobotParams& b) {
  return a.dist_conv_mm == b.dist_conv_mm && a.vel_conv_mm_s == b.vel_conv_mm_s && a.range_conv_mm == b.range_conv_mm &&
         a.angle_conv_rad == b.angle_conv_rad && a.diff_conv == b.diff_conv &&
         a.vel2_divisor_mm_s == b.vel2_divisor_mm_s;
}

bool same(const RobotParams& a, const RobotParams& b) {
  return a.robot_class.view() == b.robot_class.view() && a.subclass.view() == b.subclass.view() &&
         same_factors(a, b) && a.front_bumpers == b.front_bumpers && a.rear_bumpers == b.rear_bumpers &&
         same_body(a.robot.body, b.robot.body) && same_limits(a.robot.limits, b.robot.limits) &&
         same_ring(a.robot.sonars, b.robot.sonars);
}

const RobotParams& p3dx() {
  const RobotParams* p = find_model("p3dx");
  REQUIRE(p != nullptr);
  return *p;
}

// ---- A small `.p` writer, as ARIA lays its files out ----

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
long mm(float m) { return std::lround(static_cast<double>(m) * 1000.0); }
long degrees(float rad) { return std::lround(static_cast<double>(rad) * 180.0 / 3.14159265358979323846); }

std::string write_p(const RobotParams& p) {
  const core::RobotBody& b = p.robot.body;
  const core::MotionLimits& l = p.robot.limits;
  const long length = mm(b.length_front_m) + mm(b.length_rear_m);
  // ARIA's files write 0 for a front/rear that is half the length: the reader splits it back.
  const bool split = mm(b.length_front_m) == length / 2 && mm(b.length_rear_m) == length - length / 2;
  std::string s = "ConfigVersion 2.0\n;SectionFlags for :\n\nSection General settings\n";
  s += "Class " + std::string(p.robot_class.view()) + "\n";
  s += "Subclass " + std::string(p.subclass.view()) + "\n";
  s += "RobotRadius " + std::to_string(mm(b.radius_m)) + " ; radius in mm\n";
  s += "RobotWidth " + std::to_string(mm(b.width_m)) + "\n";
  s += "RobotLength " + std::to_string(length) + "\n";
  s += "RobotLengthFront " + std::to_string(split ? 0 : mm(b.length_front_m)) + "\n";
  s += "RobotLengthRear " + std::to_string(split ? 0 : mm(b.length_rear_m)) + "\n";
  s += "Holonomic true\nMaxVelocity " + std::to_string(mm(l.max_speed_mps)) + "\n";
  s += "MaxRVelocity " + number(static_cast<double>(l.max_turn_rate_deg_s)) + "\n";
  s += "MaxLatVelocity 0\nTransVelMax 0\nRotVelMax 0\n";
  s += "TransAccel " + std::to_string(mm(l.trans_accel_mps2)) + "\n";
  s += "TransDecel " + std::to_string(mm(l.trans_decel_mps2)) + "\n";
  s += "RotAccel " + number(static_cast<double>(l.rot_accel_deg_s2)) + "\n";
  s += "RotDecel " + number(static_cast<double>(l.rot_decel_deg_s2)) + "\n";
  s += "\nSection Conversion factors\n";
  s += "AngleConvFactor " + number(p.angle_conv_rad) + "\n";
  s += "DistConvFactor " + number(p.dist_conv_mm) + "\n";
  s += "VelConvFactor " + number(p.vel_conv_mm_s) + "\n";
  s += "RangeConvFactor " + number(p.range_conv_mm) + "\n";
  s += "DiffConvFactor " + number(p.diff_conv) + "\n";
  s += "Vel2Divisor " + std::to_string(p.vel2_divisor_mm_s) + "\n";
  s += "GyroScaler 1.626\n\nSection Accessories the robot has\n";
  // Files of robots with no bumpers still give ARIA's default count of 5.
  s += std::string("FrontBumpers ") + (p.front_bumpers > 0 ? "true" : "false") + "\n";
  s += "NumFrontBumpers " + std::to_string(p.front_bumpers > 0 ? p.front_bumpers : 5) + "\n";
  s += std::string("RearBumpers ") + (p.rear_bumpers > 0 ? "true" : "false") + "\n";
  s += "NumRearBumpers " + std::to_string(p.rear_bumpers > 0 ? p.rear_bumpers : 5) + "\n";
  s += "IRNum 0\n\nSection Sonar parameters\n";
  const core::SonarRing& r = p.robot.sonars;
  s += "SonarNum " + std::to_string(r.count) + "\n";
  for (std::size_t i = 0; i < r.count; ++i) {
    const core::SonarMount& u = r.units[i];
    s += "SonarUnit " + std::to_string(i) + " " + std::to_string(mm(u.x_m)) + " " + std::to_string(mm(u.y_m)) + " " +
         std::to_string(degrees(u.heading_rad)) + " 1 " + std::to_string(i % 8 + 1) + " 0 0 0\n";
  }
  return s;
}

// A file with every key, every section, comments and every kind of spacing.
constexpr std::string_view kFullFile =
    "; A modified P3-DX: every key the reader knows, laid out as badly as a user might.\r\n"
    "ConfigVersion 2.0\r\n"
    "\r\n"
    ";SectionFlags for General settings:\r\n"
    "Section General settings\r\n"
    "Class\tPioneer          ; the class\r\n"
    "  Subclass    mybot\r\n"
    "robotradius 260.5       ; mm, key in lower case\n"
    "RobotWidth\t\t430\n"
    "RobotLength 520\n"
    "RobotLengthFront   200  \n"
    "ROBOTLENGTHREAR\t320\t; tab before the comment\n"
    "Holonomic true\n"
    "MaxVelocity 1800 ; mm/s\n"
    "MaxRVelocity 400\n"
    "MaxLatVelocity 0\n"
    "TransVelMax 1500\n"
    "RotVelMax 0 ; 0 = keep\n"
    "TransAccel 300\n"
    "TransDecel 0\n"
    "RotAccel 100\n"
    "RotDecel 120.5\n"
    "\n"
    "Section Conversion factors\n"
    "AngleConvFactor 0.001534\n"
    "DistConvFactor 0.485\n"
    "VelConvFactor 0.6154\n"
    "RangeConvFactor 0.268\n"
    "DiffConvFactor 0.0057\n"
    "Vel2Divisor 20\n"
    "GyroScaler 1.626\n"
    "\n"
    "Section Accessories the robot has\n"
    "FrontBumpers true\n"
    "NumFrontBumpers 5\n"
    "RearBumpers False\n"
    "NumRearBumpers 5\n"
    "IRNum 0\n"
    "LaserPort COM3 ; unknown keys are ignored\n"
    "\n"
    "Section Sonar parameters\n"
    "SonarNum 4\n"
    ";SonarUnit <number> <x mm> <y mm> <heading deg> <MTX board> <MTX position> <MTX gain> <MTX threshold> <MTX max "
    "range>\n"
    "SonarUnit 0 69 136 90 1 1 0 0 0\n"
    "SonarUnit\t1  114  119  50   1 2 0 0 0\r\n"
    "SonarUnit 2 0 0 -180\n"
    "SonarUnit 3 -157 -136 -90.5 ; no MTX fields";

}  // namespace

TEST_CASE("param file: every key of a full file lands in RobotParams exactly", "[pioneer][param_file]") {
  RobotParams p{};
  p.robot.limits.trans_decel_mps2 = 0.7F;  // TransDecel 0 keeps it
  p.robot.limits.rot_decel_deg_s2 = 9.0F;
  const ParamFileResult r = apply_param_file(kFullFile, p);
  INFO(to_string(r.status) << " line " << r.line << " " << r.key.view() << ": " << r.what);
  REQUIRE(r.ok());

  CHECK(p.robot_class.view() == "Pioneer");
  CHECK(p.subclass.view() == "mybot");
  CHECK(p.angle_conv_rad == 0.001534);
  CHECK(p.dist_conv_mm == 0.485);
  CHECK(p.vel_conv_mm_s == 0.6154);
  CHECK(p.range_conv_mm == 0.268);
  CHECK(p.diff_conv == 0.0057);
  CHECK(p.vel2_divisor_mm_s == 20);
  CHECK(p.front_bumpers == 5);
  CHECK(p.rear_bumpers == 0);

  const core::RobotBody& b = p.robot.body;
  CHECK(b.radius_m == 260.5F / 1000.0F);
  CHECK(b.width_m == 430.0F / 1000.0F);
  CHECK(b.length_front_m == 200.0F / 1000.0F);
  CHECK(b.length_rear_m == 320.0F / 1000.0F);
  CHECK(b.wheel_track_m == static_cast<float>(2.0 / 0.0057 / 1000.0));

  const core::MotionLimits& l = p.robot.limits;
  CHECK(l.max_speed_mps == 1500.0F / 1000.0F);  // TransVelMax below MaxVelocity
  CHECK(l.max_turn_rate_deg_s == 400.0F);       // RotVelMax 0: MaxRVelocity stands
  CHECK(l.trans_accel_mps2 == 300.0F / 1000.0F);
  CHECK(l.trans_decel_mps2 == 0.7F);
  CHECK(l.rot_accel_deg_s2 == 100.0F);
  CHECK(l.rot_decel_deg_s2 == 120.5F);

  const core::SonarRing& ring = p.robot.sonars;
  REQUIRE(ring.count == 4);
  CHECK(ring.units[0].x_m == 69.0F / 1000.0F);
  CHECK(ring.units[0].y_m == 136.0F / 1000.0F);
  CHECK(ring.units[0].heading_rad == core::deg_to_rad(90.0F));
  CHECK(ring.units[1].x_m == 114.0F / 1000.0F);
  CHECK(ring.units[1].y_m == 119.0F / 1000.0F);
  CHECK(ring.units[1].heading_rad == core::deg_to_rad(50.0F));
  CHECK(ring.units[3].x_m == -157.0F / 1000.0F);
  CHECK(ring.units[3].y_m == -136.0F / 1000.0F);
  CHECK(ring.units[3].heading_rad == core::deg_to_rad(-90.5F));
  CHECK(ring.present[0]);
  CHECK(ring.present[1]);
  CHECK_FALSE(ring.present[2]);  // (0, 0) -180: a placeholder
  CHECK(ring.present[3]);
  for (std::size_t i = 4; i < core::kMaxSonars; ++i) CHECK_FALSE(ring.present[i]);
}

TEST_CASE("param file: a file with one key keeps the rest of the built-in entry", "[pioneer][param_file]") {
  RobotParams p = p3dx();
  REQUIRE(apply_param_file("; only the odometry is recalibrated\nDistConvFactor 0.4912\n", p).ok());
  CHECK(p.dist_conv_mm == 0.4912);
  RobotParams expected = p3dx();
  expected.dist_conv_mm = 0.4912;
  CHECK(same(p, expected));

  // An empty file, or one of comments and unknown keys, changes nothing.
  RobotParams q = p3dx();
  CHECK(apply_param_file("", q).ok());
  CHECK(apply_param_file("; nothing\n\n   \t\r\nSection Whatever\nLaserPort COM3\nIRUnit 0 1 2 3\n", q).ok());
  CHECK(same(q, p3dx()));
}

TEST_CASE("param file: every built-in model survives a write and read round trip", "[pioneer][param_file]") {
  for (const RobotParams& model : robot_models()) {
    const std::string text = write_p(model);
    RobotParams p{};  // neutral: every value must come from the file
    const ParamFileResult r = apply_param_file(text, p);
    INFO(model.subclass.view() << ": " << to_string(r.status) << " line " << r.line << " " << r.key.view() << ": "
                               << r.what << "\n"
                               << text);
    REQUIRE(r.ok());
    CHECK(param_file_subclass(text).view() == model.subclass.view());
    CHECK(same_factors(p, model));
    CHECK(same_body(p.robot.body, model.robot.body));
    CHECK(same_limits(p.robot.limits, model.robot.limits));
    CHECK(same_ring(p.robot.sonars, model.robot.sonars));
    CHECK(same(p, model));
  }
}

TEST_CASE("param file: malformed lines are refused by line and key, params untouched", "[pioneer][param_file]") {
  struct Case {
    std::string_view body;  // after two good lines: the bad line is line 3 unless said
    ParamFileStatus status;
    std::uint32_t line;
    std::string_view key;
  };
  const Case cases[] = {
      {"DistConvFactor abc", ParamFileStatus::bad_value, 3, "DistConvFactor"},
      {"distconvfactor 0,485", ParamFileStatus::bad_value, 3, "DistConvFactor"},
      {"DistConvFactor -0.485", ParamFileStatus::bad_value, 3, "DistConvFactor"},
      {"DiffConvFactor 0", ParamFileStatus::bad_value, 3, "DiffConvFactor"},
      {"AngleConvFactor nan", ParamFileStatus::bad_value, 3, "AngleConvFactor"},
      {"VelConvFactor 1e999", ParamFileStatus::bad_value, 3, "VelConvFactor"},
      {"RangeConvFactor 0x10", ParamFileStatus::bad_value, 3, "RangeConvFactor"},
      {"RobotRadius 5000", ParamFileStatus::bad_value, 3, "RobotRadius"},
      {"RobotRadius 0", ParamFileStatus::bad_value, 3, "RobotRadius"},
      {"RobotLength -1", ParamFileStatus::bad_value, 3, "RobotLength"},
      {"MaxVelocity 0", ParamFileStatus::bad_value, 3, "MaxVelocity"},
      {"Vel2Divisor 2.5", ParamFileStatus::bad_value, 3, "Vel2Divisor"},
      {"NumFrontBumpers 9", ParamFileStatus::bad_value, 3, "NumFrontBumpers"},
      {"FrontBumpers maybe", ParamFileStatus::bad_value, 3, "FrontBumpers"},
      {"TransAccel -5", ParamFileStatus::bad_value, 3, "TransAccel"},
      {"Subclass a-name-that-is-longer-than-31-chars", ParamFileStatus::bad_value, 3, "Subclass"},
      {"RobotRadius", ParamFileStatus::bad_syntax, 3, "RobotRadius"},
      {"RobotRadius   ; the value was commented out", ParamFileStatus::bad_syntax, 3, "RobotRadius"},
      {"MaxVelocity 1800 2200", ParamFileStatus::bad_syntax, 3, "MaxVelocity"},
      {"ConfigVersion 2.0", ParamFileStatus::bad_syntax, 3, "ConfigVersion"},
      {"SonarNum 40", ParamFileStatus::too_many_sonars, 3, "SonarNum"},
      {"SonarNum -1", ParamFileStatus::bad_value, 3, "SonarNum"},
      {"SonarNum 8\nSonarUnit 0 69 136", ParamFileStatus::bad_sonar, 4, "SonarUnit"},
      {"SonarNum 8\nSonarUnit 0 69 136 ninety", ParamFileStatus::bad_sonar, 4, "SonarUnit"},
      {"SonarNum 8\nSonarUnit 1.5 69 136 90", ParamFileStatus::bad_sonar, 4, "SonarUnit"},
      {"SonarNum 8\nSonarUnit 0 69 136 90\nSonarUnit 8 69 136 90", ParamFileStatus::bad_sonar, 5, "SonarUnit"},
      {"SonarUnit 12 69 136 90\nSonarNum 8", ParamFileStatus::bad_sonar, 3, "SonarUnit"},  // checked at the end
      {"SonarUnit 32 69 136 90", ParamFileStatus::bad_sonar, 3, "SonarUnit"},
      {"SonarUnit -1 69 136 90", ParamFileStatus::bad_sonar, 3, "SonarUnit"},
      {"SonarUnit 0 69 136 400", ParamFileStatus::bad_sonar, 3, "SonarUnit"},
  };
  for (const Case& c : cases) {
    const std::string text = "Section General settings\nMaxVelocity 1000 ; good\n" + std::string(c.body) + "\n";
    RobotParams p = p3dx();
    const ParamFileResult r = apply_param_file(text, p);
    INFO(c.body << " -> " << to_string(r.status) << " line " << r.line << " " << r.key.view() << ": " << r.what);
    CHECK(r.status == c.status);
    CHECK(r.line == c.line);
    CHECK(r.key.view() == c.key);
    CHECK(std::string_view{r.what}.size() > 0);
    CHECK(same(p, p3dx()));  // the good MaxVelocity line did not land either
  }

  // The first line may hold the version; only a version 1.x or 2.x.
  RobotParams p = p3dx();
  const ParamFileResult v = apply_param_file("; comment\nConfigVersion 9.0\nDistConvFactor 1\n", p);
  CHECK(v.status == ParamFileStatus::bad_value);
  CHECK(v.line == 2);
  CHECK(v.key.view() == "ConfigVersion");
  CHECK(same(p, p3dx()));
}

TEST_CASE("param file: the one-line error message names the file, the line and the key", "[pioneer][param_file]") {
  RobotParams p = p3dx();
  const ParamFileResult r = apply_param_file("ConfigVersion 2.0\n\nDistConvFactor abc\n", p);
  char out[128];
  const std::size_t n = format_param_file_error(out, sizeof out, "my_p3dx.p", r);
  CHECK(std::string_view(out, n) == "my_p3dx.p:3: DistConvFactor: not a number");
  CHECK(out[n] == '\0');

  // Truncated to the buffer, still terminated.
  char small[8];
  CHECK(format_param_file_error(small, sizeof small, "my_p3dx.p", r) == 7);
  CHECK(std::string_view(small) == "my_p3dx");

  std::string big(kMaxParamFileBytes + 1, '\n');
  const ParamFileResult t = apply_param_file(big, p);
  CHECK(t.status == ParamFileStatus::too_large);
  CHECK(format_param_file_error(out, sizeof out, "huge.p", t) == std::string_view("huge.p: larger than 1 MiB").size());
  CHECK(std::string_view(out) == "huge.p: larger than 1 MiB");
  CHECK(std::string_view(to_string(ParamFileStatus::too_many_sonars)) == "too_many_sonars");
}

TEST_CASE("param file: format rules", "[pioneer][param_file]") {
  SECTION("no ConfigVersion line, as ARIA's older files, and a last line without a newline") {
    RobotParams p = p3dx();
    CHECK(apply_param_file("Section Conversion factors\nDistConvFactor 0.5", p).ok());
    CHECK(p.dist_conv_mm == 0.5);
  }
  SECTION("numbers: signs, exponents, a bare fraction; integers written as decimals") {
    RobotParams p = p3dx();
    REQUIRE(apply_param_file("DistConvFactor +5e-1\nVelConvFactor .25\nRangeConvFactor 2.\nVel2Divisor 4.0\n", p).ok());
    CHECK(p.dist_conv_mm == 0.5);
    CHECK(p.vel_conv_mm_s == 0.25);
    CHECK(p.range_conv_mm == 2.0);
    CHECK(p.vel2_divisor_mm_s == 4);
  }
  SECTION("a key given twice: the last wins") {
    RobotParams p = p3dx();
    REQUIRE(apply_param_file("DistConvFactor 0.5\nDistConvFactor 0.6\n", p).ok());
    CHECK(p.dist_conv_mm == 0.6);
  }
  SECTION("RobotLength alone is split as the table splits it") {
    RobotParams p{};
    REQUIRE(apply_param_file("RobotLength 513\n", p).ok());
    CHECK(p.robot.body.length_front_m == 256.0F / 1000.0F);
    CHECK(p.robot.body.length_rear_m == 257.0F / 1000.0F);
    RobotParams q{};
    REQUIRE(apply_param_file("RobotLength 513\nRobotLengthFront 200\n", q).ok());
    CHECK(q.robot.body.length_front_m == 200.0F / 1000.0F);
    CHECK(q.robot.body.length_rear_m == 257.0F / 1000.0F);
  }
  SECTION("bumpers: the flag decides, the number counts") {
    RobotParams p = p3dx();  // no bumpers
    REQUIRE(apply_param_file("NumFrontBumpers 5\n", p).ok());
    CHECK(p.front_bumpers == 0);
    REQUIRE(apply_param_file("FrontBumpers true\n", p).ok());
    CHECK(p.front_bumpers == 5);  // ARIA's default count
    REQUIRE(apply_param_file("NumFrontBumpers 3\nRearBumpers 1\nNumRearBumpers 7\n", p).ok());
    CHECK(p.front_bumpers == 3);
    CHECK(p.rear_bumpers == 7);
    REQUIRE(apply_param_file("FrontBumpers FALSE\n", p).ok());
    CHECK(p.front_bumpers == 0);
  }
  SECTION("SonarUnit lines may precede SonarNum; unlisted numbers keep their mount") {
    RobotParams p = p3dx();
    REQUIRE(apply_param_file("SonarUnit 3 170 30 12\nSonarNum 16\n", p).ok());
    CHECK(p.robot.sonars.count == 16);
    CHECK(p.robot.sonars.units[3].heading_rad == core::deg_to_rad(12.0F));
    core::SonarRing expected = p3dx().robot.sonars;
    expected.units[3] = p.robot.sonars.units[3];
    CHECK(same_ring(p.robot.sonars, expected));
    // A shorter ring drops the numbers beyond it; a longer one has no transducer there.
    REQUIRE(apply_param_file("SonarNum 8\n", p).ok());
    CHECK(p.robot.sonars.count == 8);
    CHECK(p.robot.sonars.present_count() == 8);
    REQUIRE(apply_param_file("SonarNum 10\n", p).ok());
    CHECK(p.robot.sonars.count == 10);
    CHECK(p.robot.sonars.present_count() == 8);
  }
  SECTION("the Subclass, for the caller to pick the built-in entry") {
    CHECK(param_file_subclass(kFullFile).view() == "mybot");
    CHECK(param_file_subclass("Subclass p2dx\nSubclass P3DX ; the last\n").view() == "P3DX");
    CHECK(param_file_subclass("Class Pioneer\n;Subclass p2dx\n").empty());
    CHECK(param_file_subclass("Subclass\n").empty());
  }
}

TEST_CASE("param file: reading allocates nothing", "[pioneer][param_file]") {
  RobotParams p = p3dx();
  fastnav::test::start_counting();
  const ParamFileResult ok = apply_param_file(kFullFile, p);
  const ParamFileResult bad = apply_param_file("SonarNum 8\nSonarUnit 9 1 1 1\n", p);
  const ModelName subclass = param_file_subclass(kFullFile);
  char out[96];
  const std::size_t n = format_param_file_error(out, sizeof out, "x.p", bad);
  const fastnav::test::AllocCounts counts = fastnav::test::stop_counting();
  CHECK(ok.ok());
  CHECK_FALSE(bad.ok());
  CHECK(subclass.view() == "mybot");
  CHECK(n > 0);
  CHECK(counts.total() == 0);
}

TEST_CASE("param file: the fuzz seeds, laid out as ARIA's files, read as the built-in entries", "[pioneer][param_file]") {
  const auto read = [](const char* name) {
    const std::string path = std::string(FASTNAV_PARAM_FILE_CORPUS) + "/" + name;
    std::FILE* f = std::fopen(path.c_str(), "rb");
    REQUIRE(f != nullptr);
    std::string text;
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, n);
    std::fclose(f);
    return text;
  };
  for (const char* name : {"p2dx.p", "amigo.p", "peoplebot-sh.p"}) {
    const std::string text = read(name);
    const ModelName subclass = param_file_subclass(text);
    const RobotParams* model = find_model(subclass.view());
    REQUIRE(model != nullptr);
    RobotParams p{};
    const ParamFileResult r = apply_param_file(text, p);
    INFO(name << ": " << to_string(r.status) << " line " << r.line << " " << r.key.view() << ": " << r.what);
    REQUIRE(r.ok());
    CHECK(same(p, *model));
  }
  RobotParams p = p3dx();
  const ParamFileResult r = apply_param_file(read("broken-p3dx.p"), p);
  CHECK(r.status == ParamFileStatus::bad_value);
  CHECK(r.key.view() == "DistConvFactor");
  CHECK(r.line == 26);
  CHECK(same(p, p3dx()));
}
