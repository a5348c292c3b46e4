// The UDP stand-in for vcan: frames both ways in SocketCAN's 16-byte layout (checked byte by
// byte against a plain UDP socket), software filters with CAN_RAW_FILTER's meaning,
// malformed and foreign datagrams dropped, time-outs kept.
#include <catch2/catch.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstring>

#include "fastnav/posix/udp_can_bus.hpp"

namespace {

using namespace fastnav;

std::uint16_t free_port() {
  auto probe = posix::UdpCanBus::open(0, 9);
  REQUIRE(probe);
  return (*probe.value)->local_port();
}

}  // namespace

TEST_CASE("udpcan: frames both ways: 11- and 29-bit ids, every length, remote frames") {
  auto a = posix::UdpCanBus::open(0, 1);  // the peer port is fixed below
  REQUIRE(a);
  const std::uint16_t pa = (*a.value)->local_port();
  auto b = posix::UdpCanBus::open(0, pa);
  REQUIRE(b);
  (*a.value).reset();  // free its port, then bind it again with the right peer
  a = posix::UdpCanBus::open(pa, (*b.value)->local_port());
  REQUIRE(a);
  for (std::uint8_t len = 0; len <= 8; ++len) {
    hal::CanFrame f;
    f.id = len % 2 == 0 ? 0x123U + len : 0x1ABCDE0U + len;
    f.extended = len % 2 == 1;
    f.length = len;
    for (std::uint8_t i = 0; i < len; ++i) f.data[i] = static_cast<std::uint8_t>(0xA0 + i);
    REQUIRE((*a.value)->send(f, hal::kMicrosPerSecond).ok());
    hal::CanFrame g;
    REQUIRE((*b.value)->receive(g, hal::kMicrosPerSecond).ok());
    CHECK(g.id == f.id);
    CHECK(g.extended == f.extended);
    CHECK(g.length == f.length);
    CHECK(g.data == f.data);
    REQUIRE((*b.value)->send(g, hal::kMicrosPerSecond).ok());  // and back
    hal::CanFrame h;
    REQUIRE((*a.value)->receive(h, hal::kMicrosPerSecond).ok());
    CHECK(h.id == f.id);
  }
  hal::CanFrame r;
  r.id = 0x7FF;
  r.remote = true;
  r.length = 4;
  REQUIRE((*a.value)->send(r, hal::kMicrosPerSecond).ok());
  hal::CanFrame got;
  REQUIRE((*b.value)->receive(got, hal::kMicrosPerSecond).ok());
  CHECK(got.remote);
  CHECK(got.length == 4);
  hal::CanFrame bad;
  bad.id = 0x800;  // beyond 11 bits
  CHECK((*a.value)->send(bad, 0).status == hal::IoStatus::error);
  bad.id = 1;
  bad.error = true;
  CHECK((*a.value)->send(bad, 0).status == hal::IoStatus::error);
}

TEST_CASE("udpcan: the datagram is SocketCAN's struct can_frame, byte by byte, bad ones are dropped") {
  const int raw = ::socket(AF_INET, SOCK_DGRAM, 0);
  REQUIRE(raw >= 0);
  sockaddr_in me{};
  me.sin_family = AF_INET;
  me.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  REQUIRE(::bind(raw, reinterpret_cast<sockaddr*>(&me), sizeof me) == 0);
  socklen_t len = sizeof me;
  REQUIRE(::getsockname(raw, reinterpret_cast<sockaddr*>(&me), &len) == 0);
  auto bus = posix::UdpCanBus::open(0, ntohs(me.sin_port));
  REQUIRE(bus);
  hal::CanFrame f;
  f.id = 0x18DAF110;
  f.extended = true;
  f.length = 2;
  f.data[0] = 0x11;
  f.data[1] = 0x22;
  REQUIRE((*bus.value)->send(f, hal::kMicrosPerSecond).ok());
  std::uint8_t got[32] = {};
  sockaddr_in from{};
  socklen_t from_len = sizeof from;
  REQUIRE(::recvfrom(raw, got, sizeof got, 0, reinterpret_cast<sockaddr*>(&from), &from_len) == 16);
  const std::uint8_t expect[16] = {0x10, 0xF1, 0xDA, 0x98, 2, 0, 0, 0, 0x11, 0x22, 0, 0, 0, 0, 0, 0};
  CHECK(std::memcmp(got, expect, 16) == 0);

  // Back to the bus: a good record, then a short one, a DLC of 9, then good again.
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  to.sin_port = htons((*bus.value)->local_port());
  std::uint8_t bad_dlc[16] = {0x23, 0x01, 0, 0, 9};
  REQUIRE(::sendto(raw, expect, 10, 0, reinterpret_cast<sockaddr*>(&to), sizeof to) == 10);
  REQUIRE(::sendto(raw, bad_dlc, 16, 0, reinterpret_cast<sockaddr*>(&to), sizeof to) == 16);
  REQUIRE(::sendto(raw, expect, 16, 0, reinterpret_cast<sockaddr*>(&to), sizeof to) == 16);
  hal::CanFrame g;
  REQUIRE((*bus.value)->receive(g, hal::kMicrosPerSecond).ok());
  CHECK(g.id == 0x18DAF110);
  CHECK(g.extended);
  CHECK((*bus.value)->malformed() == 2);
  ::close(raw);
}

TEST_CASE("udpcan: filters pass what CAN_RAW_FILTER would, a receive with nothing times out on time") {
  const std::uint16_t pb = free_port();
  auto a = posix::UdpCanBus::open(0, pb);
  REQUIRE(a);
  std::vector<hal::CanFilter> only;
  only.push_back(hal::CanFilter::exact(0x601));
  only.push_back(hal::CanFilter{0x100, 0x700, false, false, false, false});
  auto b = posix::UdpCanBus::open(pb, (*a.value)->local_port(), only);
  REQUIRE(b);
  for (std::uint32_t id : {0x600U, 0x601U, 0x1FFU, 0x155U, 0x602U}) {
    hal::CanFrame f;
    f.id = id;
    f.length = 1;
    REQUIRE((*a.value)->send(f, hal::kMicrosPerSecond).ok());
  }
  std::vector<std::uint32_t> seen;
  hal::CanFrame g;
  while ((*b.value)->receive(g, 200 * hal::kMicrosPerMilli).ok()) seen.push_back(g.id);
  CHECK(seen == std::vector<std::uint32_t>{0x601, 0x1FF, 0x155});
  const auto t0 = std::chrono::steady_clock::now();
  CHECK((*b.value)->receive(g, 100 * hal::kMicrosPerMilli).status == hal::IoStatus::timeout);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(took >= 0.095);
  CHECK(took < 2.0);
}
