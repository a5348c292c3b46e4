#pragma once
// The OS's words for an errno ("No such file or directory"), thread-safe, for messages.
#include <string>

namespace fastnav::posix::detail {

std::string errno_text(int sys_errno);

}  // namespace fastnav::posix::detail
