// The serial port against a real pty: the slave side is a tty exactly like a USB adapter's.
#include <fcntl.h>
#include <sys/time.h>
#include <termios.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <cerrno>
#include <csignal>

#include "fastnav/posix/clock.hpp"
#include "fastnav/posix/pty_endpoint.hpp"
#include "fastnav/posix/serial_port.hpp"
#include "stream_helpers.hpp"

using fastnav::hal::IoStatus;
using fastnav::hal::kMicrosPerMilli;
using fastnav::hal::kMicrosPerSecond;
using fastnav::hal::Micros;
using namespace fastnav::posix;
using namespace fastnav::posix::test;

namespace {

std::unique_ptr<PtyEndpoint> make_pty() {
  auto opened = PtyEndpoint::open("");
  REQUIRE(opened.ok());
  return std::move(*opened.value);
}

std::unique_ptr<SerialPort> open_port(const std::string& path, int baud = 9600) {
  auto opened = open_serial(path, baud);
  INFO(opened.error);
  REQUIRE(opened.ok());
  return std::move(*opened.value);
}

// Interrupts the test thread's blocking calls with SIGALRM every 10 ms (no SA_RESTART).
class SignalStorm {
 public:
  SignalStorm() {
    struct sigaction action {};
    action.sa_handler = [](int) {};
    ::sigaction(SIGALRM, &action, &previous_);
    const itimerval every_10ms{{0, 10000}, {0, 10000}};
    ::setitimer(ITIMER_REAL, &every_10ms, nullptr);
  }
  ~SignalStorm() {
    const itimerval off{};
    ::setitimer(ITIMER_REAL, &off, nullptr);
    ::sigaction(SIGALRM, &previous_, nullptr);
  }
  SignalStorm(const SignalStorm&) = delete;
  SignalStorm& operator=(const SignalStorm&) = delete;

 private:
  struct sigaction previous_ {};
};

speed_t expected_speed(int baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    default: return B115200;
  }
}

}  // namespace

TEST_CASE("serial port: bytes round-trip both ways at every accepted baud", "[posix][serial]") {
  const int baud = GENERATE(9600, 19200, 38400, 57600, 115200);
  CAPTURE(baud);
  auto pty = make_pty();
  auto port = open_port(pty->slave_path(), baud);
  CHECK(port->path() == pty->slave_path());
  CHECK(port->baud() == baud);

  const auto all = every_byte_value();
  const auto to_robot = port->write(all, kGenerous);
  REQUIRE(to_robot.status == IoStatus::ok);
  CHECK(to_robot.bytes == all.size());
  CHECK(read_exactly(*pty, all.size()) == all);

  const auto reply = bytes_of("\xFA\xFB\x03\x00\x00\x00 sync0 echo\r\n");
  REQUIRE(pty->write(reply, kGenerous).ok());
  CHECK(read_exactly(*port, reply.size()) == reply);
}

TEST_CASE("serial port: configured raw 8N1 at the baud, no flow control", "[posix][serial]") {
  const int baud = GENERATE(9600, 115200);
  auto pty = make_pty();
  auto port = open_port(pty->slave_path(), baud);
  termios tio{};
  REQUIRE(::tcgetattr(port->native_handle(), &tio) == 0);
  CHECK(::cfgetispeed(&tio) == expected_speed(baud));
  CHECK(::cfgetospeed(&tio) == expected_speed(baud));
  CHECK((tio.c_cflag & CSIZE) == CS8);
  CHECK((tio.c_cflag & (PARENB | CSTOPB | CRTSCTS)) == 0);
  CHECK((tio.c_cflag & (CLOCAL | CREAD)) == (CLOCAL | CREAD));
  CHECK((tio.c_lflag & (ICANON | ECHO | ISIG)) == 0);
  CHECK((tio.c_iflag & (IXON | IXOFF | ICRNL)) == 0);
  CHECK((::fcntl(port->native_handle(), F_GETFL) & O_NONBLOCK) != 0);
}

TEST_CASE("serial port: an unsupported baud is refused, naming the accepted ones", "[posix][serial]") {
  auto pty = make_pty();
  const auto opened = open_serial(pty->slave_path(), 12345);
  REQUIRE_FALSE(opened.ok());
  CHECK(opened.error == "serial " + pty->slave_path() +
                              ": unsupported baud 12345 (9600, 19200, 38400, 57600, 115200)");
  CHECK_FALSE(is_supported_baud(12345));
  CHECK_FALSE(is_supported_baud(0));
  CHECK(is_supported_baud(38400));
}

TEST_CASE("serial port: a missing device names the path and the reason", "[posix][serial]") {
  const auto opened = open_serial("/dev/ttyUSB-fastnav-missing", 9600);
  REQUIRE_FALSE(opened.ok());
  CHECK(opened.error == "serial /dev/ttyUSB-fastnav-missing: No such file or directory");
}

TEST_CASE("serial port: a file that is not a tty is refused", "[posix][serial]") {
  const auto opened = open_serial("/dev/null", 9600);
  REQUIRE_FALSE(opened.ok());
  CHECK(opened.error == "serial /dev/null: Inappropriate ioctl for device");
}

TEST_CASE("serial port: a vanished device reads and writes closed, not a hang", "[posix][serial]") {
  auto pty = make_pty();
  auto port = open_port(pty->slave_path());
  pty.reset();  // the master goes: as a USB adapter pulled out

  const MonotonicClock clock;
  const Micros before = clock.now_us();
  std::array<std::uint8_t, 16> buffer{};
  const auto first = port->read(buffer, 2 * kMicrosPerSecond);
  CHECK(first.status == IoStatus::closed);
  CHECK(first.bytes == 0);
  CHECK(first.sys_errno == EIO);
  CHECK(clock.now_us() - before < 10 * kMicrosPerSecond);
  CHECK(port->closed());
  // Closed for good, and at once, even with a long time-out.
  CHECK(port->read(buffer, 60 * kMicrosPerSecond).status == IoStatus::closed);
  CHECK(port->write(bytes_of("x"), kGenerous).status == IoStatus::closed);
}

TEST_CASE("serial port: a read with nothing to read times out", "[posix][serial]") {
  auto pty = make_pty();
  auto port = open_port(pty->slave_path());
  std::array<std::uint8_t, 16> buffer{};
  const MonotonicClock clock;
  const Micros before = clock.now_us();
  const auto waited = port->read(buffer, 100 * kMicrosPerMilli);
  CHECK(waited.status == IoStatus::timeout);
  CHECK(waited.bytes == 0);
  CHECK(clock.now_us() - before < kGenerous);
  CHECK(port->read(buffer, 0).status == IoStatus::timeout);  // a poll
  CHECK_FALSE(port->closed());
}

TEST_CASE("serial port: signals during a wait neither end it early nor fail it", "[posix][serial]") {
  auto pty = make_pty();
  auto port = open_port(pty->slave_path());
  std::array<std::uint8_t, 16> buffer{};
  const MonotonicClock clock;
  const SignalStorm storm;
  const Micros before = clock.now_us();
  const auto waited = port->read(buffer, 200 * kMicrosPerMilli);
  const Micros elapsed = clock.now_us() - before;
  CHECK(waited.status == IoStatus::timeout);
  CHECK(elapsed >= 200 * kMicrosPerMilli);  // the whole wait, though signals came every 10 ms
  CHECK(elapsed < kGenerous);
}

TEST_CASE("serial port: discard_input drops what arrived, not what comes later", "[posix][serial]") {
  auto pty = make_pty();
  auto port = open_port(pty->slave_path());
  REQUIRE(pty->write(bytes_of("stale SIP"), kGenerous).ok());
  REQUIRE(wait_readable(port->native_handle()));
  port->discard_input();
  std::array<std::uint8_t, 16> buffer{};
  CHECK(port->read(buffer, 0).status == IoStatus::timeout);

  REQUIRE(pty->write(bytes_of("fresh"), kGenerous).ok());
  CHECK(read_exactly(*port, 5) == bytes_of("fresh"));
}

TEST_CASE("serial port: bytes queued before the port was opened are dropped", "[posix][serial]") {
  auto pty = make_pty();
  REQUIRE(pty->write(bytes_of("from an earlier session"), kGenerous).ok());
  auto port = open_port(pty->slave_path());
  std::array<std::uint8_t, 64> buffer{};
  CHECK(port->read(buffer, 100 * kMicrosPerMilli).status == IoStatus::timeout);
}

TEST_CASE("serial port: zero-length transfers succeed without waiting", "[posix][serial]") {
  auto pty = make_pty();
  auto port = open_port(pty->slave_path());
  const auto r = port->read(std::span<std::uint8_t>{}, kGenerous);
  CHECK(r.status == IoStatus::ok);
  CHECK(r.bytes == 0);
  const auto w = port->write(std::span<const std::uint8_t>{}, kGenerous);
  CHECK(w.status == IoStatus::ok);
  CHECK(w.bytes == 0);
}
