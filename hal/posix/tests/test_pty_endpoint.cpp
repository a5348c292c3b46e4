// The robot emulator's pty: its symlink, and a master that stays usable with no client.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "fastnav/posix/pty_endpoint.hpp"
#include "fastnav/posix/serial_port.hpp"
#include "stream_helpers.hpp"

namespace fs = std::filesystem;
using fastnav::hal::IoStatus;
using fastnav::hal::kMicrosPerMilli;
using namespace fastnav::posix;
using namespace fastnav::posix::test;

namespace {

std::unique_ptr<PtyEndpoint> open_pty(const std::string& link) {
  auto opened = PtyEndpoint::open(link);
  INFO(opened.error);
  REQUIRE(opened.ok());
  return std::move(*opened.value);
}

std::string first_line(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

}  // namespace

TEST_CASE("pty: the link is created to the slave and removed with the endpoint", "[posix][pty]") {
  const ScratchDir dir;
  const std::string link = dir.file("robot");
  auto pty = open_pty(link);
  CHECK(pty->link_path() == link);
  CHECK(pty->slave_path().rfind("/dev/pts/", 0) == 0);
  REQUIRE(fs::is_symlink(link));
  CHECK(fs::read_symlink(link) == pty->slave_path());

  // A client opens the link just as it opens a serial device.
  auto port = open_serial(link, 9600);
  REQUIRE(port.ok());
  REQUIRE((*port.value)->write(bytes_of("SYNC"), kGenerous).ok());
  CHECK(read_exactly(*pty, 4) == bytes_of("SYNC"));

  pty.reset();
  CHECK_FALSE(fs::exists(fs::symlink_status(link)));
}

TEST_CASE("pty: a stale symlink is replaced", "[posix][pty]") {
  const ScratchDir dir;
  const std::string link = dir.file("robot");
  fs::create_symlink("/dev/pts/fastnav-gone", link);
  auto pty = open_pty(link);
  CHECK(fs::read_symlink(link) == pty->slave_path());
}

TEST_CASE("pty: a regular file at the link is not overwritten", "[posix][pty]") {
  const ScratchDir dir;
  const std::string link = dir.file("robot");
  std::ofstream(link) << "keep me";
  const auto opened = PtyEndpoint::open(link);
  REQUIRE_FALSE(opened.ok());
  CHECK(opened.error == "pty " + link + ": exists and is not a symlink, not replacing it");
  CHECK_FALSE(fs::is_symlink(link));
  CHECK(first_line(link) == "keep me");
}

TEST_CASE("pty: a link in a missing directory is refused with the reason", "[posix][pty]") {
  const auto opened = PtyEndpoint::open("/nonexistent-fastnav-dir/robot");
  REQUIRE_FALSE(opened.ok());
  CHECK(opened.error == "pty /nonexistent-fastnav-dir/robot: No such file or directory");
}

TEST_CASE("pty: a link taken over by someone else is left in place", "[posix][pty]") {
  const ScratchDir dir;
  const std::string link = dir.file("robot");
  auto pty = open_pty(link);
  fs::remove(link);
  fs::create_symlink("/dev/pts/someone-else", link);
  pty.reset();
  REQUIRE(fs::is_symlink(link));
  CHECK(fs::read_symlink(link) == "/dev/pts/someone-else");
}

TEST_CASE("pty: with no client the master reads time out, never closed", "[posix][pty]") {
  auto pty = open_pty("");
  CHECK(pty->link_path().empty());
  std::array<std::uint8_t, 16> buffer{};
  CHECK(pty->read(buffer, 50 * kMicrosPerMilli).status == IoStatus::timeout);

  // A client that comes and goes leaves the master as it was, ready for the next one.
  {
    auto port = open_serial(pty->slave_path(), 9600);
    REQUIRE(port.ok());
    REQUIRE((*port.value)->write(bytes_of("hi"), kGenerous).ok());
    CHECK(read_exactly(*pty, 2) == bytes_of("hi"));
  }
  CHECK(pty->read(buffer, 50 * kMicrosPerMilli).status == IoStatus::timeout);
  CHECK(pty->write(bytes_of("SIP"), kGenerous).ok());
  CHECK_FALSE(pty->closed());

  auto next = open_serial(pty->slave_path(), 9600);
  REQUIRE(next.ok());
  REQUIRE(pty->write(bytes_of("again"), kGenerous).ok());
  CHECK(read_exactly(*(*next.value), 5) == bytes_of("again"));
}

TEST_CASE("pty: discard_input on the master drops what the client sent", "[posix][pty]") {
  auto pty = open_pty("");
  auto port = open_serial(pty->slave_path(), 9600);
  REQUIRE(port.ok());
  REQUIRE((*port.value)->write(bytes_of("stale"), kGenerous).ok());
  REQUIRE(wait_readable(pty->native_handle()));
  pty->discard_input();
  std::array<std::uint8_t, 16> buffer{};
  CHECK(pty->read(buffer, 0).status == IoStatus::timeout);
}
