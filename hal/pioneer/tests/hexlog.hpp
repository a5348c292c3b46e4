#pragma once
// The recorded session, as this suite names it (the reader is shared: tests/support).
#include "fastnav_test/hexlog.hpp"

namespace fastnav::pioneer::test {
using fastnav::test::Bytes;
using Session = fastnav::test::HexLog;
using fastnav::test::load_hexlog;
inline const std::string kRecordedSession = fastnav::test::recorded_session_path();
}  // namespace fastnav::pioneer::test
