#include "hexlog.hpp"

#include <fstream>
#include <sstream>

namespace fastnav::pioneer::test {

Session load_hexlog(const std::string& path) {
  Session s;
  std::ifstream in(path);
  if (!in) {
    s.error = "cannot open " + path;
    return s;
  }
  std::string header;
  std::string hex;
  while (std::getline(in, header)) {
    if (header.empty()) continue;
    if (header[0] != '>' && header[0] != '<') {
      s.error = "unexpected line: " + header;
      return s;
    }
    if (!std::getline(in, hex)) {
      s.error = "record without bytes: " + header;
      return s;
    }
    Bytes& out = header[0] == '>' ? s.client_to_robot : s.robot_to_client;
    std::istringstream words(hex);
    std::string word;
    while (words >> word) {
      if (word.size() != 2 || word.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos) {
        s.error = "not a hex byte: " + word;
        return s;
      }
      out.push_back(static_cast<std::uint8_t>(std::stoul(word, nullptr, 16)));
    }
    ++s.records;
  }
  return s;
}

}  // namespace fastnav::pioneer::test
