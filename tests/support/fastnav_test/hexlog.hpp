#pragma once
// Reads a recorded session (socat-style hexlog, as shared/pioneer/*.hexlog): a header line
// "> date time length=N ..." or "< ...", then a line of hex bytes; '>' is client to robot.
// One reader for every suite that replays the recording.
#include <cstdint>
#include <string>
#include <vector>

namespace fastnav::test {

using Bytes = std::vector<std::uint8_t>;

struct HexRecord {
  bool from_client = false;  ///< a '>' record
  double time_s = 0.0;       ///< seconds within the capture's day
  Bytes bytes;
};

struct HexLog {
  std::vector<HexRecord> records;
  Bytes client_to_robot;  ///< every '>' record's bytes, in order
  Bytes robot_to_client;  ///< every '<' record's bytes, in order
  std::string error;      ///< empty when the whole file parsed
};

/// Parses the file; on a malformed line, `error` names it and the records so far are kept.
HexLog load_hexlog(const std::string& path);

/// The recorded session of the ARIA client with the AMRISim robot.
inline std::string recorded_session_path() {
  return std::string(FASTNAV_SHARED_DIR) + "/pioneer/aria-client-amrisim-robot.hexlog";
}

}  // namespace fastnav::test
