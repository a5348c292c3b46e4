#include "fastnav/posix/socketcan.hpp"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "deadline.hpp"
#include "errno_text.hpp"
#include "unique_fd.hpp"

namespace fastnav::posix {
namespace {

using hal::IoResult;
using hal::IoStatus;
using R = hal::Result<std::unique_ptr<SocketCanBus>>;

std::string socket_error(int sys_errno) {
  if (sys_errno == EAFNOSUPPORT) {
    return "SocketCAN is not available on this kernel (AF_CAN: " + detail::errno_text(sys_errno) +
           "); it needs the can and can-raw modules (scripts/vm-can-test runs the CAN tests in a VM)";
  }
  if (sys_errno == EPROTONOSUPPORT) {
    return "SocketCAN raw sockets are not available on this kernel (CAN_RAW: " + detail::errno_text(sys_errno) +
           "); load the can-raw module";
  }
  return "socket(PF_CAN): " + detail::errno_text(sys_errno);
}

int open_raw_socket() noexcept { return ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW); }

can_filter to_kernel(const hal::CanFilter& f) noexcept {
  can_filter k{};
  k.can_id = (f.id & (f.extended ? CAN_EFF_MASK : CAN_SFF_MASK)) | (f.extended ? CAN_EFF_FLAG : 0U);
  k.can_mask = f.mask & CAN_EFF_MASK;
  if (!f.any_format) k.can_mask |= CAN_EFF_FLAG;
  if (!f.remote_too) k.can_mask |= CAN_RTR_FLAG;
  if (f.invert) k.can_id |= CAN_INV_FILTER;
  return k;
}

bool gone(int sys_errno) noexcept { return sys_errno == ENODEV || sys_errno == ENXIO; }

R open_unguarded(const std::string& name, const SocketCanOptions& options) {
  const std::string prefix = "can " + name + ": ";
  if (name.empty()) return R::failure("can: no interface name given");
  if (name.size() >= IFNAMSIZ) return R::failure(prefix + "interface name longer than " + std::to_string(IFNAMSIZ - 1) + " characters");

  detail::UniqueFd fd(open_raw_socket());
  if (!fd.valid()) return R::failure(prefix + socket_error(errno));

  const unsigned index = ::if_nametoindex(name.c_str());
  if (index == 0) {
    if (errno == ENODEV || errno == ENXIO) {
      return R::failure(prefix + "no such network interface (a virtual one: ip link add dev " + name +
                        " type vcan && ip link set up " + name + ")");
    }
    return R::failure(prefix + detail::errno_text(errno));
  }
  ifreq request{};
  std::memcpy(request.ifr_name, name.c_str(), name.size());
  if (::ioctl(fd.get(), SIOCGIFFLAGS, &request) == 0 && (request.ifr_flags & IFF_UP) == 0) {
    return R::failure(prefix + "interface is down (ip link set up " + name + ")");
  }

  if (options.filters) {
    std::vector<can_filter> kernel;
    kernel.reserve(options.filters->size());
    for (const hal::CanFilter& f : *options.filters) kernel.push_back(to_kernel(f));
    if (::setsockopt(fd.get(), SOL_CAN_RAW, CAN_RAW_FILTER, kernel.empty() ? nullptr : kernel.data(),
                     static_cast<socklen_t>(kernel.size() * sizeof(can_filter))) != 0) {
      return R::failure(prefix + "CAN_RAW_FILTER: " + detail::errno_text(errno));
    }
  }
  if (options.error_classes != 0) {
    const can_err_mask_t mask = options.error_classes & CAN_ERR_MASK;
    if (::setsockopt(fd.get(), SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &mask, sizeof mask) != 0) {
      return R::failure(prefix + "CAN_RAW_ERR_FILTER: " + detail::errno_text(errno));
    }
  }
  if (options.receive_own) {
    const int on = 1;
    if (::setsockopt(fd.get(), SOL_CAN_RAW, CAN_RAW_RECV_OWN_MSGS, &on, sizeof on) != 0) {
      return R::failure(prefix + "CAN_RAW_RECV_OWN_MSGS: " + detail::errno_text(errno));
    }
  }

  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = static_cast<int>(index);
  if (::bind(fd.get(), reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    if (errno == ENODEV) return R::failure(prefix + "not a CAN interface");
    return R::failure(prefix + "bind: " + detail::errno_text(errno));
  }
  return R::success(std::make_unique<SocketCanBus>(fd.release(), name));
}

}  // namespace

SocketCanBus::SocketCanBus(int fd, std::string interface) noexcept : fd_(fd), interface_(std::move(interface)) {}

SocketCanBus::~SocketCanBus() {
  if (fd_ >= 0) ::close(fd_);
}

R SocketCanBus::open(const std::string& interface, const SocketCanOptions& options) noexcept {
  try {
    return open_unguarded(interface, options);
  } catch (...) {
    return R::failure("out of memory");
  }
}

IoResult SocketCanBus::send(const hal::CanFrame& frame, hal::Micros timeout_us) noexcept {
  if (closed_) return IoResult{IoStatus::closed, 0, ENODEV};
  if (!frame.valid() || frame.error) return IoResult{IoStatus::error, 0, EINVAL};
  can_frame k{};
  k.can_id = frame.id | (frame.extended ? CAN_EFF_FLAG : 0U) | (frame.remote ? CAN_RTR_FLAG : 0U);
  k.len = frame.length;
  if (!frame.remote) std::memcpy(k.data, frame.data.data(), frame.length);

  const detail::Deadline deadline(timeout_us);
  for (;;) {
    const ssize_t n = ::write(fd_, &k, sizeof k);
    if (n == static_cast<ssize_t>(sizeof k)) return IoResult{IoStatus::ok, 1, 0};
    const int e = n < 0 ? errno : EIO;
    if (e == EINTR) continue;
    if (gone(e)) {
      closed_ = true;
      return IoResult{IoStatus::closed, 0, e};
    }
    if (e != ENOBUFS && e != EAGAIN) return IoResult{IoStatus::error, 0, e};
    // The queue is full. poll() says writable as soon as the socket's buffer has room, which
    // is not the device's queue (ENOBUFS): retry on a short, bounded sleep.
    if (deadline.expired()) return IoResult{IoStatus::timeout, 0, 0};
    const detail::WaitOutcome w = detail::wait_for(fd_, POLLOUT, detail::Deadline(std::min<hal::Micros>(
                                                                  1000, timeout_us > 0 ? timeout_us : 0)));
    if (w.wait == detail::Wait::ready && e == ENOBUFS) detail::sleep_until(detail::Deadline(500));
  }
}

IoResult SocketCanBus::receive(hal::CanFrame& frame, hal::Micros timeout_us) noexcept {
  if (closed_) return IoResult{IoStatus::closed, 0, ENODEV};
  const detail::Deadline deadline(timeout_us);
  for (;;) {
    can_frame k{};
    const ssize_t n = ::read(fd_, &k, sizeof k);
    if (n == static_cast<ssize_t>(sizeof k)) {
      frame = hal::CanFrame{};
      frame.error = (k.can_id & CAN_ERR_FLAG) != 0;
      frame.extended = !frame.error && (k.can_id & CAN_EFF_FLAG) != 0;
      frame.remote = !frame.error && (k.can_id & CAN_RTR_FLAG) != 0;
      frame.id = k.can_id & (frame.error ? CAN_ERR_MASK : frame.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
      frame.length = k.len > 8 ? 8 : k.len;
      if (!frame.remote) std::memcpy(frame.data.data(), k.data, frame.length);
      return IoResult{IoStatus::ok, 1, 0};
    }
    if (n >= 0) return IoResult{IoStatus::error, 0, EPROTO};  // a short read: not a classic frame
    const int e = errno;
    if (e == EINTR) continue;
    if (gone(e)) {
      closed_ = true;
      return IoResult{IoStatus::closed, 0, e};
    }
    if (e != EAGAIN && e != EWOULDBLOCK) return IoResult{IoStatus::error, 0, e};
    const detail::WaitOutcome w = detail::wait_for(fd_, POLLIN, deadline);
    if (w.wait == detail::Wait::timeout) return IoResult{IoStatus::timeout, 0, 0};
    if (w.wait == detail::Wait::failed) return IoResult{IoStatus::error, 0, w.sys_errno};
    if ((w.revents & POLLNVAL) != 0) return IoResult{IoStatus::error, 0, EBADF};
    if ((w.revents & POLLIN) == 0 && (w.revents & POLLERR) != 0) {
      // A pending socket error (ENETDOWN, ENODEV): the next read returns it.
      continue;
    }
  }
}

hal::Result<bool> socketcan_available() noexcept {
  try {
    detail::UniqueFd fd(open_raw_socket());
    if (!fd.valid()) return hal::Result<bool>::failure(socket_error(errno));
    return hal::Result<bool>::success(true);
  } catch (...) {
    return hal::Result<bool>::failure("out of memory");
  }
}

}  // namespace fastnav::posix
