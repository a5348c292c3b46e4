#include "hexlog.hpp"

#include <fstream>
#include <sstream>

namespace fastnav::host_sim::test {

std::vector<HexRecord> read_hexlog(const std::string& path) {
  std::vector<HexRecord> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || (line[0] != '>' && line[0] != '<')) continue;
    HexRecord r;
    r.from_client = line[0] == '>';
    std::istringstream header(line.substr(1));
    std::string date, time;
    header >> date >> time;
    if (time.size() > 6 && time[2] == ':') {
      const int h = std::stoi(time.substr(0, 2));
      const int m = std::stoi(time.substr(3, 2));
      // "SS.000uuuuuu": socat prints microseconds in a nine-digit field.
      const std::string seconds = time.substr(6);
      const auto dot = seconds.find('.');
      const double whole = std::stod(seconds.substr(0, dot));
      const double micros = dot == std::string::npos ? 0.0 : std::stod(seconds.substr(dot + 1));
      r.time_s = h * 3600.0 + m * 60.0 + whole + micros * 1e-6;
    }
    std::string hex;
    if (!std::getline(in, hex)) break;
    std::istringstream bytes(hex);
    std::string b;
    while (bytes >> b) r.bytes.push_back(static_cast<std::uint8_t>(std::stoul(b, nullptr, 16)));
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace fastnav::host_sim::test
