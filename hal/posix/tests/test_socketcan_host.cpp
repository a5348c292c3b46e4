// SocketCAN's errors on any kernel: without AF_CAN (the build machines) opening says so in
// one clear line; with it (the VM of scripts/vm-can-test) a missing interface and a non-CAN
// interface are named. A too-long name is refused before the kernel is asked.
#include <catch2/catch.hpp>

#include <linux/can.h>
#include <linux/can/raw.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <string>

#include "fastnav/posix/socketcan.hpp"

namespace {

/// What this kernel answers to a raw CAN socket, asked directly (0: it has them).
int kernel_answer() {
  const int fd = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (fd < 0) return errno;
  ::close(fd);
  return 0;
}

}  // namespace

TEST_CASE("socketcan: on a kernel without AF_CAN opening fails with a clear message, never a crash") {
  const int answer = kernel_answer();
  if (answer == EAFNOSUPPORT) {
    const auto bus = fastnav::posix::SocketCanBus::open("vcan0");
    REQUIRE_FALSE(bus);
    CHECK(bus.error.find("can vcan0: SocketCAN is not available on this kernel (AF_CAN: Address family not supported") == 0);
    const auto available = fastnav::posix::socketcan_available();
    REQUIRE_FALSE(available);
    CHECK(available.error.find("SocketCAN is not available on this kernel (AF_CAN: ") == 0);
  } else {
    // This kernel has SocketCAN: the same call must then get past the socket.
    REQUIRE(answer == 0);
    CHECK(fastnav::posix::socketcan_available());
    const auto bus = fastnav::posix::SocketCanBus::open("fastnavnone0");
    REQUIRE_FALSE(bus);
    CHECK(bus.error.find("can fastnavnone0: no such network interface") == 0);
    const auto lo = fastnav::posix::SocketCanBus::open("lo");
    REQUIRE_FALSE(lo);
    CHECK(lo.error == "can lo: not a CAN interface");
  }
}

TEST_CASE("socketcan: names the kernel cannot hold are refused before the kernel is asked") {
  const auto bus = fastnav::posix::SocketCanBus::open("averyveryverylongname0");
  REQUIRE_FALSE(bus);
  CHECK(bus.error == "can averyveryverylongname0: interface name longer than 15 characters");
  const auto none = fastnav::posix::SocketCanBus::open("");
  REQUIRE_FALSE(none);
  CHECK(none.error == "can: no interface name given");
}
