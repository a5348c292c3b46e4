#pragma once
// The recorded session, as this suite names it (the reader is shared: tests/support).
#include "fastnav_test/hexlog.hpp"

namespace fastnav::host_sim::test {
using fastnav::test::HexRecord;
using fastnav::test::recorded_session_path;
/// The records of the file; empty if it cannot be read.
inline std::vector<HexRecord> read_hexlog(const std::string& path) { return fastnav::test::load_hexlog(path).records; }
}  // namespace fastnav::host_sim::test
