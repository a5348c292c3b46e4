#include "fastnav/pioneer/param_choice.hpp"

#include <array>
#include <fstream>
#include <sstream>

#include "fastnav/pioneer/param_file.hpp"
#include "fastnav/pioneer/robot_table.hpp"

namespace fastnav::pioneer {

std::string model_names() {
  std::string names;
  for (const RobotParams& m : robot_models()) names += (names.empty() ? "" : ", ") + std::string(m.subclass.view());
  return names;
}

ParamChoice choose_params(const std::string& model, const std::string& params_file) {
  ParamChoice out;
  if (!model.empty()) {
    const RobotParams* p = find_model(model);
    if (p == nullptr) {
      out.error = "--robot-model '" + model + "' is not a model of the robot table (" + model_names() + ")";
      return out;
    }
    out.model = *p;
  }
  if (params_file.empty()) return out;
  std::ifstream in(params_file, std::ios::binary);
  if (!in) {
    out.error = params_file + ": cannot read the parameter file";
    return out;
  }
  std::ostringstream text;
  text << in.rdbuf();
  out.file_text = text.str();
  // Checked in full now, so a bad file stops the command before the robot is touched; the
  // session applies it again over the entry it chooses, which cannot fail differently.
  RobotParams check = out.model ? *out.model : RobotParams{};
  const ParamFileResult r = apply_param_file(out.file_text, check);
  if (r.status != ParamFileStatus::ok) {
    std::array<char, 512> line{};
    format_param_file_error(line.data(), line.size(), params_file, r);
    out.error = line.data();
    out.file_text.clear();
    return out;
  }
  out.source = params_file;
  return out;
}

std::vector<std::pair<std::string, std::string>> config_fields(const ConfigReply& c) {
  std::vector<std::pair<std::string, std::string>> fields;
  visit_config_reply(
      c,
      [](void* context, const char* name, std::int32_t number, std::string_view text, bool is_text) {
        auto& f = *static_cast<std::vector<std::pair<std::string, std::string>>*>(context);
        std::string value;
        if (is_text) {
          value.reserve(text.size() + 2);
          value.push_back('"');
          value.append(text);
          value.push_back('"');
        } else {
          value = std::to_string(number);
        }
        f.emplace_back(name, std::move(value));
      },
      &fields);
  return fields;
}

}  // namespace fastnav::pioneer
