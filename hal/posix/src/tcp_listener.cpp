#include "fastnav/posix/tcp_listener.hpp"

#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>

#include "deadline.hpp"
#include "errno_text.hpp"
#include "socket_setup.hpp"
#include "unique_fd.hpp"

namespace fastnav::posix {
namespace {

using R = hal::Result<std::unique_ptr<TcpListener>>;

constexpr int kBacklog = 8;

// Binds and listens on one resolved address: 0, or the errno.
int listen_one(const addrinfo& address, detail::UniqueFd& out) {
  detail::UniqueFd fd(::socket(address.ai_family, address.ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC,
                               address.ai_protocol));
  if (!fd.valid()) return errno;
  // A restarted emulator must rebind at once, not wait out TIME_WAIT.
  const int on = 1;
  if (::setsockopt(fd.get(), SOL_SOCKET, SO_REUSEADDR, &on, sizeof on) != 0) return errno;
  if (::bind(fd.get(), address.ai_addr, address.ai_addrlen) != 0) return errno;
  if (::listen(fd.get(), kBacklog) != 0) return errno;
  out.reset(fd.release());
  return 0;
}

std::uint16_t bound_port(int fd) noexcept {
  sockaddr_storage address{};
  socklen_t length = sizeof address;
  if (::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) != 0) return 0;
  if (address.ss_family == AF_INET) {
    return ntohs(reinterpret_cast<const sockaddr_in*>(&address)->sin_port);
  }
  if (address.ss_family == AF_INET6) {
    return ntohs(reinterpret_cast<const sockaddr_in6*>(&address)->sin6_port);
  }
  return 0;
}

R open_unguarded(const std::string& bind_host, std::uint16_t port) {
  const std::string prefix = "tcp listen " + detail::host_port_text(bind_host, port) + ": ";
  detail::AddrInfoList addresses;
  if (const int code = detail::resolve_tcp(bind_host, port, true, addresses); code != 0) {
    return R::failure(prefix + detail::resolve_error_text(code));
  }
  int last_errno = EADDRNOTAVAIL;
  for (const addrinfo* a = addresses.get(); a != nullptr; a = a->ai_next) {
    detail::UniqueFd fd;
    last_errno = listen_one(*a, fd);
    if (last_errno == 0) {
      const std::uint16_t actual_port = bound_port(fd.get());
      return R::success(std::make_unique<TcpListener>(fd.release(), actual_port));
    }
  }
  return R::failure(prefix + detail::errno_text(last_errno));
}

// Failures that concern only the connection being accepted: try the next one.
bool is_transient_accept_error(int sys_errno) noexcept {
  return sys_errno == EINTR || sys_errno == ECONNABORTED || sys_errno == EPROTO;
}

}  // namespace

R TcpListener::open(const std::string& bind_host, std::uint16_t port) noexcept {
  try {
    return open_unguarded(bind_host, port);
  } catch (...) {
    return R::failure("out of memory");
  }
}

TcpListener::TcpListener(int fd, std::uint16_t port) noexcept : fd_(fd), port_(port) {}

TcpListener::~TcpListener() {
  if (fd_ >= 0) ::close(fd_);
}

std::unique_ptr<TcpStream> TcpListener::accept(hal::Micros timeout_us) noexcept {
  const detail::Deadline deadline(timeout_us);
  for (;;) {
    detail::UniqueFd fd(::accept4(fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC));
    if (fd.valid()) {
      detail::set_no_delay(fd.get());
      try {
        auto stream = std::make_unique<TcpStream>(fd.get());
        fd.release();
        return stream;
      } catch (...) {
        return nullptr;  // out of memory; `fd` closes the connection
      }
    }
    const int sys_errno = errno;
    if (sys_errno == EAGAIN || sys_errno == EWOULDBLOCK) {
      if (detail::wait_for(fd_, POLLIN, deadline).wait != detail::Wait::ready) return nullptr;
      continue;
    }
    if (!is_transient_accept_error(sys_errno)) {
      detail::sleep_until(deadline);  // e.g. out of descriptors: the caller's loop must not spin
      return nullptr;
    }
    if (deadline.expired()) return nullptr;
  }
}

}  // namespace fastnav::posix
