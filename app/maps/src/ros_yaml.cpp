// The map_server YAML, parsed by yaml-cpp and checked key by key. yaml-cpp reports everything
// by exceptions: they are caught here and turned into messages with the line they point at.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "fastnav/maps/ros_map.hpp"
#include "file_bytes.hpp"

namespace fastnav::maps {
namespace {

// A check that failed: the message, with the line of the node it is about.
struct Invalid {
  std::string message;
};

std::size_t line_of(const YAML::Node& node) { return node.Mark().is_null() ? 0 : static_cast<std::size_t>(node.Mark().line) + 1; }

[[noreturn]] void invalid(const YAML::Node& node, const std::string& key, const std::string& what) {
  const std::string message = "key '" + key + "': " + what;
  const std::size_t line = line_of(node);
  throw Invalid{line > 0 ? detail::at_line(line, message) : message};
}

std::string scalar_text(const YAML::Node& node) { return node.IsScalar() ? node.Scalar() : std::string{}; }

double number(const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) invalid(node, key, "expected a number");
  double v = 0.0;
  if (!YAML::convert<double>::decode(node, v)) invalid(node, key, "expected a number, got " + detail::quote(node.Scalar()));
  if (!std::isfinite(v)) invalid(node, key, "must be finite, got " + detail::quote(node.Scalar()));
  return v;
}

bool flag(const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) invalid(node, key, "expected 0, 1, true or false");
  // map_server reads negate as an integer (non-zero negates); Nav2 also takes a boolean.
  long long as_int = 0;
  if (YAML::convert<long long>::decode(node, as_int)) return as_int != 0;
  bool as_bool = false;
  if (YAML::convert<bool>::decode(node, as_bool)) return as_bool;
  invalid(node, key, "expected 0, 1, true or false, got " + detail::quote(node.Scalar()));
}

RosMode mode_of(const YAML::Node& node) {
  const std::string s = scalar_text(node);
  if (s == "trinary") return RosMode::trinary;
  if (s == "scale") return RosMode::scale;
  if (s == "raw") return RosMode::raw;
  invalid(node, "mode",
          "expected trinary, scale or raw, got " + (node.IsScalar() ? detail::quote(s) : std::string{"a collection"}));
}

std::string resolve_image(const std::string& image, const std::string& yaml_path) {
  const std::filesystem::path p(image);
  if (p.is_absolute()) return image;
  const std::filesystem::path dir = std::filesystem::path(yaml_path).parent_path();
  return dir.empty() ? image : (dir / p).string();
}

RosMapInfo parse_document(const YAML::Node& doc, const std::string& yaml_path) {
  if (!doc.IsMap()) {
    const std::string what = doc.IsNull() ? "the file has no keys" : "expected a mapping of keys (image, resolution, ...)";
    const std::size_t line = line_of(doc);
    throw Invalid{line > 0 ? detail::at_line(line, what) : what};
  }
  static const std::set<std::string> known{"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"};
  std::set<std::string> seen;
  for (const auto& entry : doc) {
    const YAML::Node& key = entry.first;
    if (!key.IsScalar()) throw Invalid{detail::at_line(line_of(key), "a key must be a plain name")};
    // yaml-cpp keeps the first of two equal keys; map_server would too, but a second one is a mistake.
    if (known.count(key.Scalar()) != 0 && !seen.insert(key.Scalar()).second) {
      throw Invalid{detail::at_line(line_of(key), "duplicate key '" + key.Scalar() + "'")};
    }
  }
  for (const char* required : {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh"}) {
    if (seen.count(required) == 0) throw Invalid{std::string{"missing key '"} + required + "'"};
  }

  RosMapInfo info;
  const YAML::Node image = doc["image"];
  if (!image.IsScalar() || image.Scalar().empty()) invalid(image, "image", "expected a file name");
  info.image = image.Scalar();
  info.image_path = resolve_image(info.image, yaml_path);

  const YAML::Node resolution = doc["resolution"];
  info.frame.resolution_m = number(resolution, "resolution");
  if (info.frame.resolution_m <= 0.0) invalid(resolution, "resolution", "must be > 0, got " + detail::quote(resolution.Scalar()));

  const YAML::Node origin = doc["origin"];
  if (!origin.IsSequence() || origin.size() != 3) invalid(origin, "origin", "expected [x, y, yaw]");
  info.frame.origin_x_m = number(origin[0], "origin");
  info.frame.origin_y_m = number(origin[1], "origin");
  info.frame.origin_yaw_rad = number(origin[2], "origin");

  info.rule.negate = flag(doc["negate"], "negate");
  const YAML::Node occupied = doc["occupied_thresh"];
  const YAML::Node free = doc["free_thresh"];
  info.rule.occupied_thresh = number(occupied, "occupied_thresh");
  info.rule.free_thresh = number(free, "free_thresh");
  if (info.rule.occupied_thresh > 1.0)
    invalid(occupied, "occupied_thresh", "must be <= 1, got " + detail::quote(occupied.Scalar()));
  if (info.rule.free_thresh < 0.0) invalid(free, "free_thresh", "must be >= 0, got " + detail::quote(free.Scalar()));
  if (info.rule.free_thresh >= info.rule.occupied_thresh) {
    invalid(free, "free_thresh",
            "must be below occupied_thresh (" + detail::quote(occupied.Scalar()) + "), got " + detail::quote(free.Scalar()));
  }
  if (seen.count("mode") != 0) info.rule.mode = mode_of(doc["mode"]);
  return info;
}

hal::Result<RosMapInfo> parse(std::string_view text, const std::string& yaml_path) {
  try {
    const YAML::Node doc = YAML::Load(std::string{text});
    return detail::success(parse_document(doc, yaml_path));
  } catch (const Invalid& e) {
    return detail::fail<RosMapInfo>(e.message);
  } catch (const YAML::Exception& e) {
    const std::string what = "YAML: " + e.msg;
    if (e.mark.is_null()) return detail::fail<RosMapInfo>(what);
    return detail::fail<RosMapInfo>("line " + std::to_string(e.mark.line + 1) + ", column " + std::to_string(e.mark.column + 1) +
                                    ": " + what);
  }
}

}  // namespace

hal::Result<RosMapInfo> parse_ros_map_yaml(std::string_view text, const std::string& yaml_path) noexcept {
  return detail::guard<RosMapInfo>([&] { return parse(text, yaml_path); });
}

}  // namespace fastnav::maps
