#pragma once
// The supported bauds as messages list them, so every refusal says what would be accepted.
#include <string>

namespace fastnav::posix::detail {

/// "(9600, 19200, 38400, 57600, 115200)"
std::string supported_bauds_text();

}  // namespace fastnav::posix::detail
