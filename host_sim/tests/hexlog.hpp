#pragma once
// Reads a socat-style hex capture (shared/pioneer/*.hexlog): "> date time length=N ..." or
// "< ..." header lines, each followed by a line of hex bytes. '>' is client to robot.
#include <cstdint>
#include <string>
#include <vector>

namespace fastnav::host_sim::test {

struct HexRecord {
  bool from_client = false;  ///< '>' line
  double time_s = 0.0;       ///< seconds within the capture's day
  std::vector<std::uint8_t> bytes;
};

/// Parses the file; an empty vector if it cannot be read.
std::vector<HexRecord> read_hexlog(const std::string& path);

/// The recorded session of the ARIA client with the AMRISim robot.
inline std::string recorded_session_path() {
  return std::string(FASTNAV_SHARED_DIR) + "/pioneer/aria-client-amrisim-robot.hexlog";
}

}  // namespace fastnav::host_sim::test
