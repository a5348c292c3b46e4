#include "fastnav_test/hexlog.hpp"

#include <fstream>
#include <sstream>

namespace fastnav::test {
namespace {

// "HH:MM:SS.000uuuuuu": socat prints microseconds in a nine-digit field.
double seconds_of_day(const std::string& time) {
  if (time.size() <= 6 || time[2] != ':') return 0.0;
  const std::string seconds = time.substr(6);
  const auto dot = seconds.find('.');
  const double micros = dot == std::string::npos ? 0.0 : std::stod(seconds.substr(dot + 1));
  return std::stoi(time.substr(0, 2)) * 3600.0 + std::stoi(time.substr(3, 2)) * 60.0 +
         std::stod(seconds.substr(0, dot)) + micros * 1e-6;
}

}  // namespace

HexLog load_hexlog(const std::string& path) {
  HexLog log;
  std::ifstream in(path);
  if (!in) {
    log.error = "cannot open " + path;
    return log;
  }
  std::string header, hex;
  while (std::getline(in, header)) {
    if (header.empty()) continue;
    if (header[0] != '>' && header[0] != '<') {
      log.error = "unexpected line: " + header;
      return log;
    }
    if (!std::getline(in, hex)) {
      log.error = "record without bytes: " + header;
      return log;
    }
    HexRecord r;
    r.from_client = header[0] == '>';
    std::istringstream fields(header.substr(1));
    std::string date, time;
    fields >> date >> time;
    r.time_s = seconds_of_day(time);
    std::istringstream words(hex);
    std::string word;
    while (words >> word) {
      if (word.size() != 2 || word.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos) {
        log.error = "not a hex byte: " + word;
        return log;
      }
      r.bytes.push_back(static_cast<std::uint8_t>(std::stoul(word, nullptr, 16)));
    }
    Bytes& stream = r.from_client ? log.client_to_robot : log.robot_to_client;
    stream.insert(stream.end(), r.bytes.begin(), r.bytes.end());
    log.records.push_back(std::move(r));
  }
  return log;
}

}  // namespace fastnav::test
