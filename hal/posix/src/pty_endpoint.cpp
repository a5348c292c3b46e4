#include "fastnav/posix/pty_endpoint.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdlib>
#include <utility>

#include "errno_text.hpp"
#include "tty_raw.hpp"
#include "unique_fd.hpp"

namespace fastnav::posix {
namespace {

using R = hal::Result<std::unique_ptr<PtyEndpoint>>;

// Where `link` points, or empty if it is not a readable symlink.
std::string symlink_target(const std::string& link) {
  std::array<char, 4096> buffer{};
  const ssize_t n = ::readlink(link.c_str(), buffer.data(), buffer.size() - 1);
  return n > 0 ? std::string(buffer.data(), static_cast<std::size_t>(n)) : std::string{};
}

// Points `link` at `target`: a symlink already there (a crashed emulator's) is replaced;
// anything else is someone's file and is refused. Returns an empty string or the reason.
std::string make_link(const std::string& link, const std::string& target) {
  struct stat existing {};
  if (::lstat(link.c_str(), &existing) == 0) {
    if (!S_ISLNK(existing.st_mode)) return "exists and is not a symlink, not replacing it";
    if (::unlink(link.c_str()) != 0 && errno != ENOENT) return detail::errno_text(errno);
  } else if (errno != ENOENT) {
    return detail::errno_text(errno);
  }
  if (::symlink(target.c_str(), link.c_str()) != 0) return detail::errno_text(errno);
  return {};
}

R open_unguarded(const std::string& link) {
  const std::string prefix = "pty " + (link.empty() ? std::string("(no link)") : link) + ": ";
  detail::UniqueFd master(::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC));
  if (!master.valid()) return R::failure(prefix + "posix_openpt: " + detail::errno_text(errno));
  if (::grantpt(master.get()) != 0) return R::failure(prefix + "grantpt: " + detail::errno_text(errno));
  if (::unlockpt(master.get()) != 0) return R::failure(prefix + "unlockpt: " + detail::errno_text(errno));
  std::array<char, 128> name{};
  if (const int failed = ::ptsname_r(master.get(), name.data(), name.size()); failed != 0) {
    return R::failure(prefix + "ptsname: " + detail::errno_text(failed));
  }
  const std::string slave_path(name.data());
  const int flags = ::fcntl(master.get(), F_GETFL);
  if (flags < 0 || ::fcntl(master.get(), F_SETFL, flags | O_NONBLOCK) != 0) {
    return R::failure(prefix + "fcntl: " + detail::errno_text(errno));
  }
  detail::UniqueFd slave(::open(slave_path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC));
  if (!slave.valid()) return R::failure(prefix + slave_path + ": " + detail::errno_text(errno));
  // Raw before any client opens it: an echoing, line-editing slave would mangle the protocol.
  if (const int failed = detail::configure_raw_8n1(slave.get(), B9600); failed != 0) {
    return R::failure(prefix + slave_path + ": " + detail::errno_text(failed));
  }
  if (!link.empty()) {
    if (const std::string reason = make_link(link, slave_path); !reason.empty()) {
      return R::failure(prefix + reason);
    }
  }
  auto endpoint = std::make_unique<PtyEndpoint>(master.get(), slave.get(), slave_path, link);
  master.release();
  slave.release();
  return R::success(std::move(endpoint));
}

}  // namespace

R PtyEndpoint::open(const std::string& link) noexcept {
  try {
    return open_unguarded(link);
  } catch (...) {
    return R::failure("out of memory");
  }
}

PtyEndpoint::PtyEndpoint(int master_fd, int slave_fd, std::string slave_path, std::string link) noexcept
    : FdStream(master_fd, EIO), slave_fd_(slave_fd), slave_path_(std::move(slave_path)), link_(std::move(link)) {}

PtyEndpoint::~PtyEndpoint() {
  try {
    // Only our own link: a newer emulator may have taken the name over since.
    if (!link_.empty() && symlink_target(link_) == slave_path_) ::unlink(link_.c_str());
  } catch (...) {  // out of memory reading the link: leave it, a stale link is replaced later
  }
  if (slave_fd_ >= 0) ::close(slave_fd_);
}

void PtyEndpoint::discard_input() noexcept { ::tcflush(native_handle(), TCIFLUSH); }

}  // namespace fastnav::posix
