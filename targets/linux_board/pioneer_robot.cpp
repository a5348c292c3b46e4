#include "pioneer_robot.hpp"

#include "fastnav/pioneer/param_choice.hpp"

namespace fastnav::linux_board {

std::optional<pioneer::BaseConfig> base_config(const cli::RobotChoice& choice, cli::OpenedRobot& out) {
  pioneer::ParamChoice chosen = pioneer::choose_params(choice.model, choice.params_file);
  if (!chosen.ok()) {
    out.error = chosen.error;
    out.bad_address = true;
    return std::nullopt;
  }
  pioneer::BaseConfig config;
  config.model = chosen.model;
  config.params_file_text = std::move(chosen.file_text);
  return config;
}

void attach(cli::OpenedRobot& out, std::unique_ptr<pioneer::PioneerBase> base, const cli::RobotChoice& choice) {
  pioneer::PioneerBase* raw = base.get();
  const std::string source = choice.params_file.empty() ? "built-in" : choice.params_file;
  out.model_report = [raw, source] {
    const pioneer::RobotParams p = raw->params();
    cli::RobotModelReport r;
    r.model = std::string(p.subclass.view());
    r.params_source = source;
    r.dist_conv = p.dist_conv_mm;
    r.angle_conv = p.angle_conv_rad;
    r.vel_conv = p.vel_conv_mm_s;
    r.range_conv = p.range_conv_mm;
    r.diff_conv = p.diff_conv;
    r.vel2_divisor = p.vel2_divisor_mm_s;
    r.sonar_count = p.robot.sonars.count;
    const std::vector<std::uint8_t> packet = raw->config_packet();
    pioneer::ConfigReply c;
    if (!packet.empty() && pioneer::decode_config_reply(packet, c) == pioneer::ConfigError::ok) {
      r.has_config = true;
      r.config = pioneer::config_fields(c);
    }
    return r;
  };
  out.last_error = [raw] { return raw->health().last_error; };
  out.base = std::move(base);
}

}  // namespace fastnav::linux_board
