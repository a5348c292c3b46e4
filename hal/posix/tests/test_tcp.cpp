// TCP over loopback: a real listener, a real connection.
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>

#include <catch2/catch.hpp>

#include <thread>

#include "fastnav/posix/tcp_listener.hpp"
#include "fastnav/posix/tcp_stream.hpp"
#include "stream_helpers.hpp"

using fastnav::hal::IoStatus;
using fastnav::hal::kMicrosPerMilli;
using fastnav::hal::kMicrosPerSecond;
using namespace fastnav::posix;
using namespace fastnav::posix::test;

namespace {

std::unique_ptr<TcpListener> listen_loopback() {
  auto opened = TcpListener::open("127.0.0.1", 0);
  INFO(opened.error);
  REQUIRE(opened.ok());
  return std::move(*opened.value);
}

struct Connection {
  std::unique_ptr<TcpStream> client;
  std::unique_ptr<TcpStream> server;
};

Connection connect_pair(TcpListener& listener) {
  auto client = connect_tcp("127.0.0.1", listener.port(), kGenerous);
  INFO(client.error);
  REQUIRE(client.ok());
  auto server = listener.accept(kGenerous);
  REQUIRE(server != nullptr);
  return {std::move(*client.value), std::move(server)};
}

bool no_delay(int fd) {
  int on = 0;
  socklen_t length = sizeof on;
  return ::getsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &on, &length) == 0 && on != 0;
}

}  // namespace

TEST_CASE("tcp: a listener on port 0 reports the port it got", "[posix][tcp]") {
  auto listener = listen_loopback();
  CHECK(listener->port() != 0);
}

TEST_CASE("tcp: bytes round-trip both ways over loopback", "[posix][tcp]") {
  auto listener = listen_loopback();
  auto link = connect_pair(*listener);
  CHECK(no_delay(link.client->native_handle()));
  CHECK(no_delay(link.server->native_handle()));

  const auto all = every_byte_value();
  const auto sent = link.client->write(all, kGenerous);
  REQUIRE(sent.ok());
  CHECK(sent.bytes == all.size());
  CHECK(read_exactly(*link.server, all.size()) == all);

  const auto reply = bytes_of("\xFA\xFB\x03\x01\x00\x01");
  REQUIRE(link.server->write(reply, kGenerous).ok());
  CHECK(read_exactly(*link.client, reply.size()) == reply);
}

TEST_CASE("tcp: a large write goes out whole while the peer reads", "[posix][tcp]") {
  auto listener = listen_loopback();
  auto link = connect_pair(*listener);
  std::vector<std::uint8_t> big(8 * 1024 * 1024);
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<std::uint8_t>(i * 7);

  std::vector<std::uint8_t> received;
  std::thread reader([&] { received = read_exactly(*link.server, big.size(), 30 * kMicrosPerSecond); });
  const auto sent = link.client->write(big, 30 * kMicrosPerSecond);
  reader.join();
  CHECK(sent.status == IoStatus::ok);
  CHECK(sent.bytes == big.size());
  CHECK(received == big);
}

TEST_CASE("tcp: a write nobody reads times out with the bytes that went out", "[posix][tcp]") {
  auto listener = listen_loopback();
  auto link = connect_pair(*listener);
  std::vector<std::uint8_t> huge(64 * 1024 * 1024);
  const auto sent = link.client->write(huge, 100 * kMicrosPerMilli);
  CHECK(sent.status == IoStatus::timeout);
  CHECK(sent.bytes > 0);
  CHECK(sent.bytes < huge.size());
  CHECK_FALSE(link.client->closed());
}

TEST_CASE("tcp: a peer close reads closed, and writes end closed too", "[posix][tcp]") {
  auto listener = listen_loopback();
  auto link = connect_pair(*listener);
  link.server.reset();

  std::array<std::uint8_t, 16> buffer{};
  const auto first = link.client->read(buffer, 2 * kMicrosPerSecond);
  CHECK(first.status == IoStatus::closed);
  CHECK(first.sys_errno == 0);
  CHECK(link.client->read(buffer, 0).status == IoStatus::closed);
  CHECK(link.client->write(bytes_of("x"), kGenerous).status == IoStatus::closed);
}

TEST_CASE("tcp: writing to a peer that went away gives closed, not SIGPIPE", "[posix][tcp]") {
  auto listener = listen_loopback();
  auto link = connect_pair(*listener);
  link.server.reset();
  // The first write may still be accepted locally; the peer's reset fails a later one.
  IoStatus status = IoStatus::ok;
  for (int attempt = 0; attempt < 100 && status == IoStatus::ok; ++attempt) {
    status = link.client->write(bytes_of("PULSE"), kGenerous).status;
    if (status == IoStatus::ok) sleep_us(10 * kMicrosPerMilli);
  }
  CHECK(status == IoStatus::closed);
}

TEST_CASE("tcp: connecting where nobody listens is refused with a clear message", "[posix][tcp]") {
  std::uint16_t free_port = 0;
  {
    auto listener = listen_loopback();
    free_port = listener->port();
  }
  const auto connected = connect_tcp("127.0.0.1", free_port, kGenerous);
  REQUIRE_FALSE(connected.ok());
  CHECK(connected.error == "tcp 127.0.0.1:" + std::to_string(free_port) + ": Connection refused");
}

TEST_CASE("tcp: an empty host is refused", "[posix][tcp]") {
  const auto connected = connect_tcp("", kSimulatorPort, kGenerous);
  REQUIRE_FALSE(connected.ok());
  CHECK(connected.error == "tcp :8101: no host given");
}

TEST_CASE("tcp: accept with nobody connecting times out", "[posix][tcp]") {
  auto listener = listen_loopback();
  CHECK(listener->accept(50 * kMicrosPerMilli) == nullptr);
  CHECK(listener->accept(0) == nullptr);
  // ...and still accepts afterwards.
  auto link = connect_pair(*listener);
  CHECK(link.server != nullptr);
}

TEST_CASE("tcp: a port in use cannot be listened on twice", "[posix][tcp]") {
  auto first = listen_loopback();
  const auto second = TcpListener::open("127.0.0.1", first->port());
  REQUIRE_FALSE(second.ok());
  CHECK(second.error ==
        "tcp listen 127.0.0.1:" + std::to_string(first->port()) + ": Address already in use");
}

TEST_CASE("tcp: discard_input drops bytes that already arrived", "[posix][tcp]") {
  auto listener = listen_loopback();
  auto link = connect_pair(*listener);
  REQUIRE(link.server->write(bytes_of("stale SIPs"), kGenerous).ok());
  REQUIRE(wait_readable(link.client->native_handle()));
  link.client->discard_input();
  std::array<std::uint8_t, 16> buffer{};
  CHECK(link.client->read(buffer, 0).status == IoStatus::timeout);
  REQUIRE(link.server->write(bytes_of("new"), kGenerous).ok());
  CHECK(read_exactly(*link.client, 3) == bytes_of("new"));
}
