#include "fastnav/pioneer/param_file.hpp"

#include <array>
#include <cmath>

#include "fastnav/pioneer/robot_table.hpp"

namespace fastnav::pioneer {
namespace {

// ---- Lines and fields -------------------------------------------------------------------

constexpr bool is_blank(char c) noexcept { return c == ' ' || c == '\t' || c == '\r'; }

// A line's fields, the comment cut off: the first kKept of them and how many there were.
struct Fields {
  static constexpr std::size_t kKept = 6;  // SonarUnit's key and four fields, and one more
  std::array<std::string_view, kKept> field{};
  std::size_t count = 0;
};

Fields split(std::string_view line) noexcept {
  const std::size_t comment = line.find(';');
  if (comment != std::string_view::npos) line = line.substr(0, comment);
  Fields f;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    if (i == line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    if (f.count < Fields::kKept) f.field[f.count] = line.substr(start, i - start);
    ++f.count;
  }
  return f;
}

// Walks the text line by line, counting lines from 1.
struct LineCursor {
  std::string_view text;
  std::size_t pos = 0;
  std::uint32_t number = 0;

  bool next(Fields& out) noexcept {
    if (pos >= text.size()) return false;
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    out = split(text.substr(pos, end - pos));
    pos = end + 1;
    ++number;
    return true;
  }
};

// ---- Values -----------------------------------------------------------------------------

// Exact powers of ten: a double holds 10^0..10^22 exactly.
constexpr std::array<double, 23> kPow10{1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                        1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

constexpr bool is_digit(char c) noexcept { return c >= '0' && c <= '9'; }

// A decimal number: [+-]digits[.digits][(e|E)[+-]digits], the whole field. Rounded correctly
// when the digits fit in 2^53 and the scale is within 10^+-22 (every value of a real file, so a
// file's 0.00153 is the same double as the literal), closely otherwise. No locale, no heap.
bool parse_number(std::string_view s, double& out) noexcept {
  std::size_t i = 0;
  bool negative = false;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
  std::uint64_t mantissa = 0;
  int significant = 0;
  int scale = 0;  // the value is mantissa x 10^scale
  bool digits = false;
  auto take = [&](char c, bool fraction) {
    digits = true;
    if (significant < 19) {
      mantissa = mantissa * 10U + static_cast<std::uint64_t>(c - '0');
      if (mantissa != 0) ++significant;
      if (fraction) --scale;
    } else if (!fraction) {
      ++scale;  // digits beyond 19 only scale the integer part
    }
  };
  for (; i < s.size() && is_digit(s[i]); ++i) take(s[i], false);
  if (i < s.size() && s[i] == '.')
    for (++i; i < s.size() && is_digit(s[i]); ++i) take(s[i], true);
  if (!digits) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool exp_negative = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) exp_negative = s[i++] == '-';
    if (i == s.size() || !is_digit(s[i])) return false;
    int exponent = 0;
    for (; i < s.size() && is_digit(s[i]); ++i)
      if (exponent < 100000) exponent = exponent * 10 + (s[i] - '0');
    scale += exp_negative ? -exponent : exponent;
  }
  if (i != s.size()) return false;
  double v = static_cast<double>(mantissa);
  if (mantissa == 0) {
    // zero at any scale
  } else if (scale >= 0 && scale <= 22) {
    v *= kPow10[static_cast<std::size_t>(scale)];
  } else if (scale < 0 && scale >= -22) {
    v /= kPow10[static_cast<std::size_t>(-scale)];
  } else if (scale > 400) {
    v = HUGE_VAL;  // out of every range below
  } else if (scale < -400) {
    v = 0.0;
  } else {
    for (; scale > 0; --scale) v *= 10.0;
    for (; scale < 0; ++scale) v /= 10.0;
  }
  out = negative ? -v : v;
  return true;
}

bool parse_bool(std::string_view s, bool& out) noexcept {
  const bool yes = same_name(s, "true") || s == "1";
  const bool no = same_name(s, "false") || s == "0";
  if (yes || no) out = yes;
  return yes || no;
}

// ---- Keys -------------------------------------------------------------------------------

enum class Key : std::uint8_t {
  robot_class, subclass, radius, width, length, length_front, length_rear, max_velocity, max_rvelocity,
  angle_conv, dist_conv, vel_conv, range_conv, diff_conv, vel2_divisor, front_bumpers, num_front_bumpers,
  rear_bumpers, num_rear_bumpers, sonar_num, sonar_unit, trans_vel_max, rot_vel_max, trans_accel,
  trans_decel, rot_accel, rot_decel,
};
enum class Kind : std::uint8_t { name, boolean, number, integer, sonar_unit };

// A key, its value's kind and range (lo < v or lo <= v; v <= hi), and the reason when not.
struct KeySpec {
  std::string_view name;
  Key key;
  Kind kind;
  double lo, hi;
  bool lo_open;
  const char* range_what;
};

constexpr const char* kFactorWhat = "must be a number > 0 and <= 10000";
constexpr const char* kLengthWhat = "must be a length in mm, 0..10000";
constexpr const char* kAccelWhat = "must be 0 (keep) .. 100000";
constexpr KeySpec kKeys[] = {
    KeySpec{"Class", Key::robot_class, Kind::name, 0, 0, false, ""},
    KeySpec{"Subclass", Key::subclass, Kind::name, 0, 0, false, ""},
    KeySpec{"RobotRadius", Key::radius, Kind::number, 0, 4999.999, true, "must be a radius in mm, > 0 and < 5000"},
    KeySpec{"RobotWidth", Key::width, Kind::number, 0, 10000, false, kLengthWhat},
    KeySpec{"RobotLength", Key::length, Kind::number, 0, 10000, false, kLengthWhat},
    KeySpec{"RobotLengthFront", Key::length_front, Kind::number, 0, 10000, false, kLengthWhat},
    KeySpec{"RobotLengthRear", Key::length_rear, Kind::number, 0, 10000, false, kLengthWhat},
    KeySpec{"MaxVelocity", Key::max_velocity, Kind::number, 0, 10000, true, "must be mm/s, > 0 and <= 10000"},
    KeySpec{"MaxRVelocity", Key::max_rvelocity, Kind::number, 0, 3600, true, "must be deg/s, > 0 and <= 3600"},
    KeySpec{"AngleConvFactor", Key::angle_conv, Kind::number, 0, 6.283185307179586, true,
            "must be radians a unit, > 0 and <= 2 pi"},
    KeySpec{"DistConvFactor", Key::dist_conv, Kind::number, 0, 10000, true, kFactorWhat},
    KeySpec{"VelConvFactor", Key::vel_conv, Kind::number, 0, 10000, true, kFactorWhat},
    KeySpec{"RangeConvFactor", Key::range_conv, Kind::number, 0, 10000, true, kFactorWhat},
    // 2 / DiffConvFactor is the wheel track in mm: 1 mm .. 100 m.
    KeySpec{"DiffConvFactor", Key::diff_conv, Kind::number, 0.00002, 2, false, "must be 0.00002 .. 2"},
    KeySpec{"Vel2Divisor", Key::vel2_divisor, Kind::integer, 1, 1000, false, "must be a whole number 1..1000"},
    KeySpec{"FrontBumpers", Key::front_bumpers, Kind::boolean, 0, 0, false, ""},
    KeySpec{"NumFrontBumpers", Key::num_front_bumpers, Kind::integer, 0, 7, false, "must be a whole number 0..7"},
    KeySpec{"RearBumpers", Key::rear_bumpers, Kind::boolean, 0, 0, false, ""},
    KeySpec{"NumRearBumpers", Key::num_rear_bumpers, Kind::integer, 0, 7, false, "must be a whole number 0..7"},
    KeySpec{"SonarNum", Key::sonar_num, Kind::integer, 0, 1e9, false, "must be a whole number 0..32"},
    KeySpec{"SonarUnit", Key::sonar_unit, Kind::sonar_unit, 0, 0, false, ""},
    KeySpec{"TransVelMax", Key::trans_vel_max, Kind::number, 0, 10000, false, "must be mm/s, 0 (keep) .. 10000"},
    KeySpec{"RotVelMax", Key::rot_vel_max, Kind::number, 0, 3600, false, "must be deg/s, 0 (keep) .. 3600"},
    KeySpec{"TransAccel", Key::trans_accel, Kind::number, 0, 100000, false, kAccelWhat},
    KeySpec{"TransDecel", Key::trans_decel, Kind::number, 0, 100000, false, kAccelWhat},
    KeySpec{"RotAccel", Key::rot_accel, Kind::number, 0, 100000, false, kAccelWhat},
    KeySpec{"RotDecel", Key::rot_decel, Kind::number, 0, 100000, false, kAccelWhat},
};

const KeySpec* find_key(std::string_view name) noexcept {
  for (const KeySpec& k : kKeys)
    if (same_name(k.name, name)) return &k;
  return nullptr;
}

constexpr ParamFileResult fail(ParamFileStatus status, std::uint32_t line, std::string_view key,
                               const char* what) noexcept {
  return ParamFileResult{status, line, ModelName{key}, what};
}

// ---- What a file sets that depends on other keys: resolved once the whole file is read ----

struct Pending {
  bool has_length = false, has_front = false, has_rear = false;
  double length_mm = 0, front_mm = 0, rear_mm = 0;
  int sonar_num = -1;  // -1: the file has none
  std::array<std::uint32_t, core::kMaxSonars> unit_line{};  // 0: the file does not list it
  std::array<core::SonarMount, core::kMaxSonars> unit{};
  std::array<bool, core::kMaxSonars> unit_present{};
  int front_flag = -1, rear_flag = -1;  // -1 absent, 0 false, 1 true
  int front_num = -1, rear_num = -1;
  double trans_vel_max = 0, rot_vel_max = 0;
};

constexpr float mm_to_m(double mm) noexcept { return static_cast<float>(mm) / 1000.0F; }

// `SonarUnit <n> <x mm> <y mm> <heading deg> [MTX fields]`.
ParamFileResult read_sonar_unit(const Fields& f, std::uint32_t line, Pending& pending) noexcept {
  constexpr std::string_view key = "SonarUnit";
  if (f.count < 5)
    return fail(ParamFileStatus::bad_sonar, line, key, "needs <number> <x mm> <y mm> <heading deg>");
  double n = 0, x = 0, y = 0, th = 0;
  if (!parse_number(f.field[1], n) || n != std::floor(n))
    return fail(ParamFileStatus::bad_sonar, line, key, "the sonar number is not a whole number");
  if (n < 0 || n >= static_cast<double>(core::kMaxSonars))
    return fail(ParamFileStatus::bad_sonar, line, key, "the sonar number must be 0..31");
  if (!parse_number(f.field[2], x) || !parse_number(f.field[3], y) || !parse_number(f.field[4], th))
    return fail(ParamFileStatus::bad_sonar, line, key, "x, y or heading is not a number");
  if (!(std::fabs(x) <= 10000 && std::fabs(y) <= 10000))
    return fail(ParamFileStatus::bad_sonar, line, key, "x and y must be mm, -10000..10000");
  if (!(std::fabs(th) <= 360)) return fail(ParamFileStatus::bad_sonar, line, key, "heading must be -360..360");
  const auto i = static_cast<std::size_t>(n);
  pending.unit_line[i] = line;
  pending.unit[i] = core::SonarMount{mm_to_m(x), mm_to_m(y), core::deg_to_rad(static_cast<float>(th))};
  // ARIA's files mark a number with no transducer as (0, 0) -180.
  pending.unit_present[i] = !(x == 0 && y == 0 && th == -180);
  return {};
}

ParamFileResult read_line(const KeySpec& spec, const Fields& f, std::uint32_t line, RobotParams& p,
                          Pending& pending) noexcept {
  if (spec.kind == Kind::sonar_unit) return read_sonar_unit(f, line, pending);
  if (f.count < 2) return fail(ParamFileStatus::bad_syntax, line, spec.name, "no value");
  if (f.count > 2) return fail(ParamFileStatus::bad_syntax, line, spec.name, "more than one value");
  const std::string_view value = f.field[1];

  if (spec.kind == Kind::name) {
    if (value.size() >= ModelName::kCapacity)
      return fail(ParamFileStatus::bad_value, line, spec.name, "longer than 31 characters");
    (spec.key == Key::robot_class ? p.robot_class : p.subclass) = ModelName{value};
    return {};
  }
  if (spec.kind == Kind::boolean) {
    bool b = false;
    if (!parse_bool(value, b)) return fail(ParamFileStatus::bad_value, line, spec.name, "must be true or false");
    (spec.key == Key::front_bumpers ? pending.front_flag : pending.rear_flag) = b ? 1 : 0;
    return {};
  }
  double v = 0;
  if (!parse_number(value, v)) return fail(ParamFileStatus::bad_value, line, spec.name, "not a number");
  if (spec.kind == Kind::integer && v != std::floor(v))
    return fail(ParamFileStatus::bad_value, line, spec.name, "not a whole number");
  if (spec.key == Key::sonar_num && v > static_cast<double>(core::kMaxSonars))
    return fail(ParamFileStatus::too_many_sonars, line, spec.name, "more than 32 sonars");
  if (!((spec.lo_open ? v > spec.lo : v >= spec.lo) && v <= spec.hi))
    return fail(ParamFileStatus::bad_value, line, spec.name, spec.range_what);

  core::RobotBody& body = p.robot.body;
  core::MotionLimits& limits = p.robot.limits;
  switch (spec.key) {
    case Key::radius: body.radius_m = mm_to_m(v); break;
    case Key::width: body.width_m = mm_to_m(v); break;
    case Key::length:
      pending.has_length = true;
      pending.length_mm = v;
      break;
    case Key::length_front:
      pending.has_front = true;
      pending.front_mm = v;
      break;
    case Key::length_rear:
      pending.has_rear = true;
      pending.rear_mm = v;
      break;
    case Key::max_velocity: limits.max_speed_mps = mm_to_m(v); break;
    case Key::max_rvelocity: limits.max_turn_rate_deg_s = static_cast<float>(v); break;
    case Key::angle_conv: p.angle_conv_rad = v; break;
    case Key::dist_conv: p.dist_conv_mm = v; break;
    case Key::vel_conv: p.vel_conv_mm_s = v; break;
    case Key::range_conv: p.range_conv_mm = v; break;
    case Key::diff_conv:
      p.diff_conv = v;
      body.wheel_track_m = static_cast<float>(2.0 / v / 1000.0);
      break;
    case Key::vel2_divisor: p.vel2_divisor_mm_s = static_cast<int>(v); break;
    case Key::num_front_bumpers: pending.front_num = static_cast<int>(v); break;
    case Key::num_rear_bumpers: pending.rear_num = static_cast<int>(v); break;
    case Key::sonar_num: pending.sonar_num = static_cast<int>(v); break;
    case Key::trans_vel_max: pending.trans_vel_max = v; break;
    case Key::rot_vel_max: pending.rot_vel_max = v; break;
    case Key::trans_accel: if (v > 0) limits.trans_accel_mps2 = mm_to_m(v); break;
    case Key::trans_decel: if (v > 0) limits.trans_decel_mps2 = mm_to_m(v); break;
    case Key::rot_accel: if (v > 0) limits.rot_accel_deg_s2 = static_cast<float>(v); break;
    case Key::rot_decel: if (v > 0) limits.rot_decel_deg_s2 = static_cast<float>(v); break;
    default: break;  // names, booleans and sonar units are read above
  }
  return {};
}

std::uint8_t bumpers(int flag, int num, std::uint8_t kept) noexcept {
  if (flag == 0) return 0;
  if (flag == 1) return static_cast<std::uint8_t>(num >= 0 ? num : (kept > 0 ? kept : 5));
  return static_cast<std::uint8_t>(kept > 0 && num >= 0 ? num : kept);
}

ParamFileResult finish(const Pending& pending, RobotParams& p) noexcept {
  // The ring first: the only check that needs the whole file (SonarUnit may precede SonarNum).
  core::SonarRing& ring = p.robot.sonars;
  const std::size_t count = pending.sonar_num >= 0 ? static_cast<std::size_t>(pending.sonar_num) : ring.count;
  std::uint32_t bad_line = 0;
  for (std::size_t i = count; i < core::kMaxSonars; ++i)
    if (pending.unit_line[i] != 0 && (bad_line == 0 || pending.unit_line[i] < bad_line)) bad_line = pending.unit_line[i];
  if (bad_line != 0) return fail(ParamFileStatus::bad_sonar, bad_line, "SonarUnit", "the sonar number is >= SonarNum");
  for (std::size_t i = 0; i < core::kMaxSonars; ++i) {
    if (i < count && pending.unit_line[i] != 0) {
      ring.units[i] = pending.unit[i];
      ring.present[i] = pending.unit_present[i];
    } else if (i >= count || i >= ring.count) {
      ring.units[i] = core::SonarMount{0.0F, 0.0F, 0.0F};  // unknown: no transducer
      ring.present[i] = false;
    }
  }
  ring.count = static_cast<std::uint8_t>(count);

  // Lengths: a front or rear of 0 (or none, when RobotLength is given) is half the length.
  core::RobotBody& body = p.robot.body;
  const double length =
      pending.has_length ? pending.length_mm : (static_cast<double>(body.length_front_m) + static_cast<double>(body.length_rear_m)) * 1000.0;
  const double half = std::floor(length / 2);
  if (pending.has_front || pending.has_length)
    body.length_front_m = mm_to_m(pending.has_front && pending.front_mm > 0 ? pending.front_mm : half);
  if (pending.has_rear || pending.has_length)
    body.length_rear_m = mm_to_m(pending.has_rear && pending.rear_mm > 0 ? pending.rear_mm : length - half);

  p.front_bumpers = bumpers(pending.front_flag, pending.front_num, p.front_bumpers);
  p.rear_bumpers = bumpers(pending.rear_flag, pending.rear_num, p.rear_bumpers);

  core::MotionLimits& limits = p.robot.limits;
  if (pending.trans_vel_max > 0) {
    const float v = mm_to_m(pending.trans_vel_max);
    if (limits.max_speed_mps <= 0.0F || v < limits.max_speed_mps) limits.max_speed_mps = v;
  }
  if (pending.rot_vel_max > 0) {
    const auto v = static_cast<float>(pending.rot_vel_max);
    if (limits.max_turn_rate_deg_s <= 0.0F || v < limits.max_turn_rate_deg_s) limits.max_turn_rate_deg_s = v;
  }
  return {};
}

// Appends to a bounded buffer, keeping room for the NUL.
struct Writer {
  char* out;
  std::size_t capacity;
  std::size_t size = 0;
  void put(std::string_view s) noexcept {
    for (const char c : s)
      if (size + 1 < capacity) out[size++] = c;
  }
  void put(std::uint32_t n) noexcept {
    std::array<char, 10> digits{};
    std::size_t k = 0;
    do {
      digits[k++] = static_cast<char>('0' + n % 10U);
      n /= 10U;
    } while (n != 0);
    while (k > 0) put(std::string_view{&digits[--k], 1});
  }
};

}  // namespace

const char* to_string(ParamFileStatus status) noexcept {
  switch (status) {
    case ParamFileStatus::ok: return "ok";
    case ParamFileStatus::bad_syntax: return "bad_syntax";
    case ParamFileStatus::bad_value: return "bad_value";
    case ParamFileStatus::bad_sonar: return "bad_sonar";
    case ParamFileStatus::too_many_sonars: return "too_many_sonars";
    case ParamFileStatus::too_large: return "too_large";
  }
  return "unknown";
}

ModelName param_file_subclass(std::string_view text) noexcept {
  ModelName subclass{};
  if (text.size() > kMaxParamFileBytes) return subclass;
  LineCursor lines{text};
  Fields f;
  while (lines.next(f))
    if (f.count == 2 && same_name(f.field[0], "Subclass") && f.field[1].size() < ModelName::kCapacity)
      subclass = ModelName{f.field[1]};
  return subclass;
}

ParamFileResult apply_param_file(std::string_view text, RobotParams& params) noexcept {
  if (text.size() > kMaxParamFileBytes) return fail(ParamFileStatus::too_large, 0, "", "larger than 1 MiB");
  RobotParams work = params;  // all-or-nothing: params changes only at the end
  Pending pending;
  LineCursor lines{text};
  Fields f;
  bool first = true;
  while (lines.next(f)) {
    if (f.count == 0) continue;
    const bool is_first = first;
    first = false;
    if (same_name(f.field[0], "ConfigVersion")) {
      constexpr std::string_view key = "ConfigVersion";
      if (!is_first) return fail(ParamFileStatus::bad_syntax, lines.number, key, "must be the first line");
      if (f.count != 2) return fail(ParamFileStatus::bad_syntax, lines.number, key, "needs one value");
      double v = 0;
      if (!parse_number(f.field[1], v) || !(v >= 1 && v < 3))
        return fail(ParamFileStatus::bad_value, lines.number, key, "must be a version 1.x or 2.x");
      continue;
    }
    if (same_name(f.field[0], "Section")) continue;
    const KeySpec* spec = find_key(f.field[0]);
    if (spec == nullptr) continue;  // a key a navigation client does not use
    const ParamFileResult r = read_line(*spec, f, lines.number, work, pending);
    if (!r) return r;
  }
  const ParamFileResult r = finish(pending, work);
  if (!r) return r;
  params = work;
  return {};
}

std::size_t format_param_file_error(char* out, std::size_t capacity, std::string_view file,
                                    const ParamFileResult& result) noexcept {
  if (out == nullptr || capacity == 0) return 0;
  Writer w{out, capacity};
  w.put(file);
  if (result.line != 0) {
    w.put(":");
    w.put(result.line);
  }
  w.put(": ");
  if (!result.key.empty()) {
    w.put(result.key.view());
    w.put(": ");
  }
  w.put(result.what != nullptr ? std::string_view{result.what} : std::string_view{to_string(result.status)});
  out[w.size] = '\0';
  return w.size;
}

}  // namespace fastnav::pioneer
