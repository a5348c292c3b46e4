#pragma once
// Test helper: reads a recorded session (socat-style hexlog: a `> ` or `< ` header line, then a
// line of hex bytes; `>` is client to robot) into the byte stream of each direction.
#include <cstdint>
#include <string>
#include <vector>

namespace fastnav::pioneer::test {

using Bytes = std::vector<std::uint8_t>;

struct Session {
  Bytes client_to_robot;
  Bytes robot_to_client;
  std::size_t records = 0;
  std::string error;  ///< empty when the whole file parsed
};

Session load_hexlog(const std::string& path);

inline const std::string kRecordedSession =
    std::string{FASTNAV_SHARED_DIR} + "/pioneer/aria-client-amrisim-robot.hexlog";

}  // namespace fastnav::pioneer::test
