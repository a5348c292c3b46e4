#pragma once
// The reader of ARIA's robot parameter files (`<subclass>.p`, pioneer/ROBOT-PARAMS.md): a
// user's own file overrides the built-in entry of their robot. Pure and static: the text comes
// in as a string_view (the caller reads the file), nothing allocates, nothing throws.
//
// The format as this reader takes it (ARIA's ArConfig text):
//  - Lines end in LF; a CR before it, spaces and tabs anywhere are blanks. `;` starts a comment
//    to the end of the line. Blank and comment-only lines are skipped.
//  - `ConfigVersion V` is optional (ARIA reads older files without it); when present it must be
//    the first non-comment line and V a number in [1, 3).
//  - `Section NAME WITH SPACES` opens a section. Sections only group keys: a key means the same
//    in every section, as in ARIA's robot parameters.
//  - Every other line is `Key value`, keys case-insensitive. Unknown keys are ignored (real
//    files carry many: IRNum, LaserPort, ...). A known key takes exactly one value (SonarUnit:
//    four fields, then any MTX fields, ignored); a known key with no value, an extra value, a
//    malformed or an out-of-range value is an error naming the line and the key.
//  - Numbers are decimal (`-12`, `0.00153`, `1e3`); integers may be written `20` or `20.0`.
//    Booleans are `true`/`false` (or `1`/`0`), case-insensitive.
//  - A key given twice: the last one wins (ARIA overwrites too).
// How the keys land in RobotParams (lengths mm -> m, headings deg -> rad):
//  - RobotLengthFront/Rear of 0 or absent while RobotLength is given: RobotLength split in two,
//    the front the whole-mm half rounded down, as the built-in table does.
//  - DiffConvFactor also sets the body's wheel track (2 / DiffConvFactor mm).
//  - FrontBumpers false = none; true = NumFrontBumpers segments (the kept count, or ARIA's 5,
//    when the file gives no number). NumFrontBumpers alone changes the count of a robot that has
//    bumpers. Rear alike.
//  - SonarNum sets the ring's count; `SonarUnit n x y heading` sets number n (n < SonarNum, or
//    < the kept count when the file has no SonarNum; SonarUnit lines may come before SonarNum).
//    A unit at (0, 0) heading -180 is a placeholder (not present); numbers the file does not
//    list keep their mount if the old ring had them, else are not present.
//  - MaxVelocity/MaxRVelocity are the limits; TransVelMax/RotVelMax lower them when > 0 (ARIA
//    caps what it sends the firmware by the Max values). Accelerations: 0 = keep.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fastnav/pioneer/robot_params.hpp"

namespace fastnav::pioneer {

/// The largest text apply_param_file reads (real files are a few kB).
inline constexpr std::size_t kMaxParamFileBytes = std::size_t{1} << 20;

enum class ParamFileStatus : std::uint8_t {
  ok,
  bad_syntax,       ///< a line's shape: a known key with no value or an extra one, a late ConfigVersion
  bad_value,        ///< a known key's value is not a number/boolean/name, or out of range
  bad_sonar,        ///< a SonarUnit line: missing or malformed field, number out of range
  too_many_sonars,  ///< SonarNum above core::kMaxSonars
  too_large,        ///< the text is longer than kMaxParamFileBytes
};

/// The status's name ("ok", "bad_syntax", ...). O(1).
const char* to_string(ParamFileStatus status) noexcept;

/// What went wrong and where. `line` counts from 1 (0 when no line is to blame), `key` is the
/// key as this reader spells it (empty when none), `what` a short static reason ("" when ok).
struct ParamFileResult {
  ParamFileStatus status = ParamFileStatus::ok;
  std::uint32_t line = 0;
  ModelName key{};
  const char* what = "";

  constexpr bool ok() const noexcept { return status == ParamFileStatus::ok; }
  constexpr explicit operator bool() const noexcept { return ok(); }
};

/// The Subclass the file names (the last valid one; empty when none or when the text is too
/// large), so the caller can start from that model's built-in entry. Reads nothing else.
/// O(text size), no allocation.
ModelName param_file_subclass(std::string_view text) noexcept;

/// Applies every known key of the file onto `params` (keys the file lacks keep their values).
/// All-or-nothing: `params` is untouched unless the result is ok; on failure the result names
/// the first bad line. O(text size + core::kMaxSonars), no allocation, a few hundred bytes of
/// stack (one RobotParams copy).
ParamFileResult apply_param_file(std::string_view text, RobotParams& params) noexcept;

/// The one-line message for a failed read: `FILE:LINE: KEY: WHAT` (`FILE:LINE: WHAT` without a
/// key, `FILE: WHAT` without a line), NUL-terminated, truncated to fit `out`. Returns the
/// message's length (what was written, without the NUL). O(message length), no allocation.
std::size_t format_param_file_error(char* out, std::size_t capacity, std::string_view file,
                                    const ParamFileResult& result) noexcept;

}  // namespace fastnav::pioneer
