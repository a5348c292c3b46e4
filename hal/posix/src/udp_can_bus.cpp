#include "fastnav/posix/udp_can_bus.hpp"

#include <arpa/inet.h>
#include <linux/can.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "deadline.hpp"
#include "errno_text.hpp"
#include "unique_fd.hpp"

namespace fastnav::posix {
namespace {

using hal::IoResult;
using hal::IoStatus;
using R = hal::Result<std::unique_ptr<UdpCanBus>>;

static_assert(sizeof(can_frame) == 16, "SocketCAN's classic frame is 16 bytes");

sockaddr_in loopback(std::uint16_t port) noexcept {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return a;
}

}  // namespace

R UdpCanBus::open(std::uint16_t local_port, std::uint16_t peer_port,
                  std::optional<std::vector<hal::CanFilter>> filters) noexcept {
  try {
    const std::string prefix = "udpcan " + std::to_string(local_port) + ":" + std::to_string(peer_port) + ": ";
    if (peer_port == 0) return R::failure(prefix + "no peer port");
    detail::UniqueFd fd(::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0));
    if (!fd.valid()) return R::failure(prefix + detail::errno_text(errno));
    const sockaddr_in local = loopback(local_port);
    if (::bind(fd.get(), reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
      return R::failure(prefix + detail::errno_text(errno));
    }
    sockaddr_in bound{};
    socklen_t length = sizeof bound;
    if (::getsockname(fd.get(), reinterpret_cast<sockaddr*>(&bound), &length) != 0) {
      return R::failure(prefix + detail::errno_text(errno));
    }
    return R::success(std::make_unique<UdpCanBus>(fd.release(), ntohs(bound.sin_port), peer_port, std::move(filters)));
  } catch (...) {
    return R::failure("out of memory");
  }
}

UdpCanBus::UdpCanBus(int fd, std::uint16_t local_port, std::uint16_t peer_port,
                     std::optional<std::vector<hal::CanFilter>> filters) noexcept
    : fd_(fd), local_port_(local_port), peer_port_(peer_port), filters_(std::move(filters)) {}

UdpCanBus::~UdpCanBus() {
  if (fd_ >= 0) ::close(fd_);
}

IoResult UdpCanBus::send(const hal::CanFrame& frame, hal::Micros timeout_us) noexcept {
  if (!frame.valid() || frame.error) return IoResult{IoStatus::error, 0, EINVAL};
  can_frame k{};
  k.can_id = frame.id | (frame.extended ? CAN_EFF_FLAG : 0U) | (frame.remote ? CAN_RTR_FLAG : 0U);
  k.len = frame.length;
  if (!frame.remote) std::memcpy(k.data, frame.data.data(), frame.length);
  const sockaddr_in peer = loopback(peer_port_);
  const detail::Deadline deadline(timeout_us);
  for (;;) {
    const ssize_t n = ::sendto(fd_, &k, sizeof k, 0, reinterpret_cast<const sockaddr*>(&peer), sizeof peer);
    if (n == static_cast<ssize_t>(sizeof k)) return IoResult{IoStatus::ok, 1, 0};
    const int e = n < 0 ? errno : EIO;
    if (e == EINTR || e == ECONNREFUSED) {
      if (e == ECONNREFUSED) return IoResult{IoStatus::ok, 1, 0};  // nobody listens: the frame is lost
      continue;
    }
    if (e != EAGAIN && e != EWOULDBLOCK && e != ENOBUFS) return IoResult{IoStatus::error, 0, e};
    const detail::WaitOutcome w = detail::wait_for(fd_, POLLOUT, deadline);
    if (w.wait != detail::Wait::ready) return IoResult{w.wait == detail::Wait::timeout ? IoStatus::timeout : IoStatus::error, 0, w.sys_errno};
  }
}

IoResult UdpCanBus::receive(hal::CanFrame& frame, hal::Micros timeout_us) noexcept {
  const detail::Deadline deadline(timeout_us);
  for (;;) {
    std::uint8_t bytes[sizeof(can_frame) + 1];
    sockaddr_in from{};
    socklen_t from_length = sizeof from;
    const ssize_t n = ::recvfrom(fd_, bytes, sizeof bytes, 0, reinterpret_cast<sockaddr*>(&from), &from_length);
    if (n >= 0) {
      can_frame k{};
      const bool sized = n == static_cast<ssize_t>(sizeof k);
      if (sized) std::memcpy(&k, bytes, sizeof k);
      const bool from_peer = from.sin_family == AF_INET && ntohs(from.sin_port) == peer_port_;
      if (!sized || !from_peer || k.len > 8 || k.__pad != 0 || k.__res0 != 0 || (k.can_id & CAN_ERR_FLAG) != 0) {
        ++malformed_;
        continue;
      }
      hal::CanFrame f;
      f.extended = (k.can_id & CAN_EFF_FLAG) != 0;
      f.remote = (k.can_id & CAN_RTR_FLAG) != 0;
      f.id = k.can_id & (f.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
      f.length = k.len;
      if (!f.remote) std::memcpy(f.data.data(), k.data, f.length);
      if (filters_ && std::none_of(filters_->begin(), filters_->end(), [&](const hal::CanFilter& c) { return c.passes(f); })) {
        continue;
      }
      frame = f;
      return IoResult{IoStatus::ok, 1, 0};
    }
    const int e = errno;
    if (e == EINTR || e == ECONNREFUSED) continue;
    if (e != EAGAIN && e != EWOULDBLOCK) return IoResult{IoStatus::error, 0, e};
    const detail::WaitOutcome w = detail::wait_for(fd_, POLLIN, deadline);
    if (w.wait == detail::Wait::timeout) return IoResult{IoStatus::timeout, 0, 0};
    if (w.wait == detail::Wait::failed) return IoResult{IoStatus::error, 0, w.sys_errno};
  }
}

}  // namespace fastnav::posix
