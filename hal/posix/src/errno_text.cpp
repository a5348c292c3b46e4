#include "errno_text.hpp"

#include <array>
#include <cstring>

namespace fastnav::posix::detail {

std::string errno_text(int sys_errno) {
  // glibc's GNU strerror_r (g++ defines _GNU_SOURCE): returns the text, maybe not in `buffer`.
  std::array<char, 128> buffer{};
  return ::strerror_r(sys_errno, buffer.data(), buffer.size());
}

}  // namespace fastnav::posix::detail
