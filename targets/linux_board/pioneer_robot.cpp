// The Pioneer backend as the tool's robot, on any link of the board: serial:DEVICE[@BAUD] and
// tcp:HOST:PORT (hal/posix), can:IFACE[:TXID:RXID] and udpcan:LOCAL:PEER[:TXID:RXID] (ISO-TP,
// hal/bridge); the parameters the user chose, and the reports the tool prints.
#include <functional>
#include <variant>

#include "fastnav/pioneer/param_choice.hpp"
#include "fastnav/pioneer/pioneer_base.hpp"
#include "fastnav/posix/robot_address.hpp"
#include "links.hpp"

namespace fastnav::linux_board {
namespace {

/// The base configuration for `choice` (the named model, the parameter file's text), or why
/// not as a Failure::bad_input (a usage error: exit 2).
hal::Result<pioneer::BaseConfig> base_config(const cli::RobotChoice& choice) {
  using R = hal::Result<pioneer::BaseConfig>;
  pioneer::ParamChoice chosen = pioneer::choose_params(choice.model, choice.params_file);
  if (!chosen.ok()) return R::failure(chosen.error, hal::Failure::bad_input);
  pioneer::BaseConfig config;
  config.model = chosen.model;
  config.params_file_text = std::move(chosen.file_text);
  return R::success(std::move(config));
}

/// `base` with its link diagnostics (the base's counters, and the CAN link's when `can_stats`
/// holds them), model report and newest error.
cli::RobotHandle attach(std::unique_ptr<pioneer::PioneerBase> base, const cli::RobotChoice& choice,
                        std::shared_ptr<std::function<bridge::LinkStats()>> can_stats) {
  cli::RobotHandle out;
  pioneer::PioneerBase* raw = base.get();
  out.diagnostics = [raw, can_stats] {
    const pioneer::BaseHealth h = raw->health();
    std::string d = "faults " + std::to_string(h.faults) + ", reconnects " + std::to_string(h.reconnects) +
                    ", bad checksums " + std::to_string(h.reader.bad_checksums) + ", junk bytes " +
                    std::to_string(h.reader.junk_bytes) + ", pulses " + std::to_string(h.session.pulses_sent) +
                    ", watchdog stops " + std::to_string(h.session.watchdog_stops);
    if (can_stats && *can_stats) {
      const bridge::LinkStats l = (*can_stats)();
      d += ", CAN frames in " + std::to_string(l.frames_in) + " out " + std::to_string(l.frames_out) +
           ", messages dropped " + std::to_string(l.dropped_messages) + ", error frames " + std::to_string(l.error_frames);
    }
    if (!h.last_error.empty()) d += ", last error: " + h.last_error;
    return d;
  };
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
  return out;
}

bool is_can_address(const std::string& text) { return text.rfind("can:", 0) == 0 || text.rfind("udpcan:", 0) == 0; }

}  // namespace

hal::Result<cli::RobotHandle> open_pioneer(const std::string& text, const cli::RobotChoice& choice,
                                           const hal::Clock& clock) {
  using R = hal::Result<cli::RobotHandle>;
  pioneer::LinkOpener opener;
  bool modem_preamble = false;
  std::shared_ptr<std::function<bridge::LinkStats()>> can_stats;
  if (is_can_address(text)) {
    auto parsed = bridge::parse_link_endpoint(text);
    if (!parsed) return R::failure(parsed.error, hal::Failure::bad_input);
    if (!is_can_link(*parsed.value))
      return R::failure("robot address '" + text + "': not a CAN address", hal::Failure::bad_input);
    const bridge::LinkEndpoint where = *parsed.value;
    // A clear error now rather than five silent reconnects later.
    if (auto probe = open_link_bus(where); !probe) return R::failure(probe.error);
    can_stats = std::make_shared<std::function<bridge::LinkStats()>>();
    opener = [where, &clock, can_stats]() -> pioneer::LinkOpener::result_type {
      bridge::StreamResult s = open_can_link(where, clock);
      *can_stats = s ? s.value->stats : nullptr;
      if (!s) return pioneer::LinkOpener::result_type::failure(s.error, s.kind);
      return pioneer::LinkOpener::result_type::success(std::move(s.value->stream));
    };
  } else {
    auto address = posix::parse_robot_address(text);
    if (!address) return R::failure(address.error, hal::Failure::bad_input);
    const posix::RobotAddress where = (*address.value);
    opener = [where] { return posix::open_robot_link(where, kOpenTimeout); };
    // ARIA's radio-modem string: harmless for a robot (it skips bytes before a header) and
    // needed by the serial-to-radio bridges some Pioneers carry.
    modem_preamble = std::holds_alternative<posix::SerialAddress>(where);
  }
  auto config = base_config(choice);
  if (!config) return R::failure(config.error, config.kind);
  config.value->session.send_modem_preamble = modem_preamble;
  auto base = std::make_unique<pioneer::PioneerBase>(std::move(opener), clock, std::move(*config.value));
  return R::success(attach(std::move(base), choice, std::move(can_stats)));
}

}  // namespace fastnav::linux_board
