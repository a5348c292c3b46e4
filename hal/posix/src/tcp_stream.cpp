#include "fastnav/posix/tcp_stream.hpp"

#include <poll.h>
#include <sys/socket.h>

#include <array>
#include <cerrno>

#include "deadline.hpp"
#include "errno_text.hpp"
#include "socket_setup.hpp"
#include "unique_fd.hpp"

namespace fastnav::posix {
namespace {

using R = hal::Result<std::unique_ptr<TcpStream>>;

// One non-blocking connect to one resolved address: 0 when connected, else the errno.
int connect_one(const addrinfo& address, const detail::Deadline& deadline, detail::UniqueFd& out) {
  detail::UniqueFd fd(::socket(address.ai_family, address.ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC,
                               address.ai_protocol));
  if (!fd.valid()) return errno;
  if (::connect(fd.get(), address.ai_addr, address.ai_addrlen) != 0) {
    if (errno != EINPROGRESS && errno != EINTR) return errno;
    const detail::WaitOutcome ready = detail::wait_for(fd.get(), POLLOUT, deadline);
    if (ready.wait == detail::Wait::timeout) return ETIMEDOUT;
    if (ready.wait == detail::Wait::failed) return ready.sys_errno;
    int so_error = 0;
    socklen_t length = sizeof so_error;
    if (::getsockopt(fd.get(), SOL_SOCKET, SO_ERROR, &so_error, &length) != 0) return errno;
    if (so_error != 0) return so_error;
  }
  out.reset(fd.release());
  return 0;
}

R connect_tcp_unguarded(const std::string& host, std::uint16_t port, hal::Micros timeout_us) {
  const std::string prefix = "tcp " + detail::host_port_text(host, port) + ": ";
  if (host.empty()) return R::failure(prefix + "no host given");
  detail::AddrInfoList addresses;
  if (const int code = detail::resolve_tcp(host, port, false, addresses); code != 0) {
    return R::failure(prefix + detail::resolve_error_text(code));
  }
  const detail::Deadline deadline(timeout_us);
  int last_errno = EADDRNOTAVAIL;
  for (const addrinfo* a = addresses.get(); a != nullptr; a = a->ai_next) {
    detail::UniqueFd fd;
    last_errno = connect_one(*a, deadline, fd);
    if (last_errno == 0) {
      detail::set_no_delay(fd.get());
      return R::success(std::make_unique<TcpStream>(fd.release()));
    }
    if (deadline.expired()) break;
  }
  return R::failure(prefix + detail::errno_text(last_errno));
}

}  // namespace

TcpStream::TcpStream(int fd) noexcept : FdStream(fd) {}

long TcpStream::write_some(const std::uint8_t* data, std::size_t size) noexcept {
  // MSG_NOSIGNAL: a peer that went away is an EPIPE result, not a process-killing SIGPIPE.
  return ::send(native_handle(), data, size, MSG_NOSIGNAL);
}

void TcpStream::discard_input() noexcept {
  std::array<std::uint8_t, 512> sink{};
  while (::recv(native_handle(), sink.data(), sink.size(), MSG_DONTWAIT) > 0) {
  }
}

R connect_tcp(const std::string& host, std::uint16_t port, hal::Micros timeout_us) noexcept {
  try {
    return connect_tcp_unguarded(host, port, timeout_us);
  } catch (...) {
    return R::failure("out of memory");
  }
}

}  // namespace fastnav::posix
