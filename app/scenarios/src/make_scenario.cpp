#include <string>

#include "fastnav/scenarios/scenario.hpp"

namespace fastnav::scenarios {

const std::vector<std::string>& scenario_names() {
  static const std::vector<std::string> names{"paper-room", "random", "docked", "office-1000", "two-room-office"};
  return names;
}

ScenarioOrError make_scenario(std::string_view name, int obstacles, std::uint64_t seed, const core::RobotBody& body) {
  ScenarioOrError out;
  if (name == "paper-room") {
    if (obstacles < 0 || obstacles > 2) {
      out.error = "paper-room has 0, 1 or 2 unknown obstacles, not " + std::to_string(obstacles);
      return out;
    }
    out.scenario = paper_room(obstacles, body);
  } else if (name == "random") {
    out.scenario = random_scenario(seed, body);
  } else if (name == "docked") {
    out.scenario = docked_scenario(seed, body);
  } else if (name == "office-1000") {
    out.scenario = office_1000(body);
  } else if (name == "two-room-office") {
    out.scenario = two_room_office(body);
  } else {
    std::string known;
    for (const std::string& n : scenario_names()) known += (known.empty() ? "" : ", ") + n;
    out.error = "unknown scenario '" + std::string(name) + "' (" + known + ")";
  }
  return out;
}

}  // namespace fastnav::scenarios
