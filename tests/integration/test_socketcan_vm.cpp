// The SocketCAN backend and the host bridge on a real kernel: run by scripts/vm-can-test
// inside a VM whose kernel has AF_CAN and vcan (the build machines' kernel has neither), with
// vcan0 and vcan1 up. Frames both ways, the kernel's receive filters, error frames, an
// interface that goes away, ISO-TP byte streams over vcan both ways (with the throughput),
// and a Pioneer session tunnelled over vcan: fastnav-robot-sim <-TCP-> fastnav bridge
// <-vcan0-> fastnav probe --robot can:vcan0. The paths of the two programs come in
// FASTNAV_BIN and FASTNAV_ROBOT_SIM_BIN. Not for the host suite: it needs vcan.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "fastnav/bridge/can_byte_stream.hpp"
#include "fastnav/posix/clock.hpp"
#include "fastnav/posix/socketcan.hpp"

extern char** environ;

namespace {

using namespace fastnav;
using Bytes = std::vector<std::uint8_t>;
const posix::MonotonicClock kClock;

std::unique_ptr<posix::SocketCanBus> open_bus(const std::string& name, posix::SocketCanOptions o = {}) {
  auto bus = posix::SocketCanBus::open(name, o);
  INFO(bus.error);
  REQUIRE(bus);
  return std::move(*bus.value);
}

hal::CanFrame frame(std::uint32_t id, std::initializer_list<std::uint8_t> data, bool extended = false) {
  hal::CanFrame f;
  f.id = id;
  f.extended = extended;
  f.length = static_cast<std::uint8_t>(data.size());
  std::copy(data.begin(), data.end(), f.data.begin());
  return f;
}

/// A child process with stdout and stderr to files; killed with SIGTERM when it goes.
class Child {
 public:
  Child(const std::vector<std::string>& argv, const std::string& log) : log_(log) {
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, (log + ".out").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&fa, 2, (log + ".err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int rc = posix_spawn(&pid_, args[0], &fa, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    REQUIRE(rc == 0);
  }
  ~Child() { stop(); }
  /// The exit status of a process that ends by itself, waiting up to `seconds`; then stop().
  /// (A process that has printed its result may still be shutting down: a SIGTERM then
  /// would kill it, and say nothing of how it would have ended.)
  int wait_exit(double seconds) {
    if (pid_ <= 0) return status_;
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      int st = 0;
      if (::waitpid(pid_, &st, WNOHANG) == pid_) {
        pid_ = -1;
        return status_ = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return stop();
  }
  /// SIGTERM and the exit status (or -1 if it had to be killed).
  int stop() {
    if (pid_ <= 0) return status_;
    ::kill(pid_, SIGTERM);
    for (int i = 0; i < 100; ++i) {
      int st = 0;
      if (::waitpid(pid_, &st, WNOHANG) == pid_) {
        pid_ = -1;
        status_ = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
        return status_;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
    return status_ = -1;
  }
  std::string out() const { return slurp(log_ + ".out"); }
  std::string err() const { return slurp(log_ + ".err"); }
  static std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  pid_t pid_ = -1;
  int status_ = -1;
  std::string log_;
};

const char* need_env(const char* name) {
  const char* v = std::getenv(name);
  INFO(name << " must name the program");
  REQUIRE(v != nullptr);
  return v;
}

/// Waits until `path` contains `text` (a child's log line), at most `seconds`.
bool log_says(const std::string& path, const std::string& text, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (Child::slurp(path).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

}  // namespace

TEST_CASE("vcan: frames both ways, 11- and 29-bit ids, every length, remote frames") {
  auto a = open_bus("vcan0"), b = open_bus("vcan0");
  for (std::uint8_t len = 0; len <= 8; ++len) {
    hal::CanFrame f;
    f.id = len % 2 ? 0x1234567U : 0x123U + len;
    f.extended = len % 2 == 1;
    f.length = len;
    for (std::uint8_t i = 0; i < len; ++i) f.data[i] = static_cast<std::uint8_t>(0x50 + i);
    REQUIRE(a->send(f, hal::kMicrosPerSecond).ok());
    hal::CanFrame g;
    REQUIRE(b->receive(g, hal::kMicrosPerSecond).ok());
    CHECK(g.id == f.id);
    CHECK(g.extended == f.extended);
    CHECK(g.length == f.length);
    CHECK(g.data == f.data);
    REQUIRE(b->send(g, hal::kMicrosPerSecond).ok());
    hal::CanFrame h;
    REQUIRE(a->receive(h, hal::kMicrosPerSecond).ok());
    CHECK(h.id == f.id);
  }
  hal::CanFrame r = frame(0x7FF, {});
  r.remote = true;
  r.length = 3;
  REQUIRE(a->send(r, hal::kMicrosPerSecond).ok());
  hal::CanFrame got;
  REQUIRE(b->receive(got, hal::kMicrosPerSecond).ok());
  CHECK(got.remote);
  CHECK(got.length == 3);
  // A socket does not see its own frames unless asked.
  CHECK(a->receive(got, 100 * hal::kMicrosPerMilli).status == hal::IoStatus::timeout);
  posix::SocketCanOptions own;
  own.receive_own = true;
  auto c = open_bus("vcan0", own);
  REQUIRE(c->send(frame(0x42, {1}), hal::kMicrosPerSecond).ok());
  REQUIRE(c->receive(got, hal::kMicrosPerSecond).ok());
  CHECK(got.id == 0x42);
}

TEST_CASE("vcan: the kernel's filters: exact, masked, inverted, by frame format, none at all") {
  posix::SocketCanOptions o;
  o.filters = std::vector<hal::CanFilter>{hal::CanFilter::exact(0x601), hal::CanFilter{0x100, 0x700, false, false, false, false},
                                          hal::CanFilter::exact(0x18DAF110, true)};
  auto rx = open_bus("vcan0", o);
  posix::SocketCanOptions none;
  none.filters = std::vector<hal::CanFilter>{};
  auto deaf = open_bus("vcan0", none);
  posix::SocketCanOptions inv;
  inv.filters = std::vector<hal::CanFilter>{hal::CanFilter{0x601, 0x7FF, false, false, false, true}};
  auto not601 = open_bus("vcan0", inv);
  auto tx = open_bus("vcan0");
  for (const hal::CanFrame& f : {frame(0x600, {1}), frame(0x601, {2}), frame(0x1FF, {3}), frame(0x155, {4}),
                                 frame(0x18DAF110, {5}, true), frame(0x601, {6}, true)}) {
    REQUIRE(tx->send(f, hal::kMicrosPerSecond).ok());
  }
  std::vector<std::uint8_t> seen, seen_inv;
  hal::CanFrame g;
  while (rx->receive(g, 200 * hal::kMicrosPerMilli).ok()) seen.push_back(g.data[0]);
  while (not601->receive(g, 200 * hal::kMicrosPerMilli).ok()) seen_inv.push_back(g.data[0]);
  CHECK(seen == std::vector<std::uint8_t>{2, 3, 4, 5});
  // Inversion negates the whole match, format included: the 29-bit frames do not match an
  // 11-bit filter, so they pass its inverse (hal::CanFilter::passes says the same).
  CHECK(seen_inv == std::vector<std::uint8_t>{1, 3, 4, 5, 6});
  hal::CanFilter inverse{0x601, 0x7FF, false, false, false, true};
  CHECK(inverse.passes(frame(0x601, {6}, true)));
  CHECK_FALSE(inverse.passes(frame(0x601, {2})));
  CHECK(deaf->receive(g, 100 * hal::kMicrosPerMilli).status == hal::IoStatus::timeout);
}

TEST_CASE("vcan: error frames reach a socket that asked for them, decoded, others never see them") {
  posix::SocketCanOptions o;
  o.error_classes = posix::kAllCanErrors;
  auto watcher = open_bus("vcan0", o);
  auto plain = open_bus("vcan0");
  // vcan has no controller: inject one as a driver would report it (bus-off, controller TX
  // passive, error counters) from a raw socket.
  const int fd = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  REQUIRE(fd >= 0);
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(if_nametoindex("vcan0"));
  REQUIRE(::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0);
  can_frame k{};
  k.can_id = CAN_ERR_FLAG | 0x040U | 0x004U | 0x200U;
  k.len = 8;
  k.data[1] = 0x20;
  k.data[6] = 128;
  k.data[7] = 5;
  REQUIRE(::write(fd, &k, sizeof k) == static_cast<ssize_t>(sizeof k));
  ::close(fd);
  hal::CanFrame g;
  REQUIRE(watcher->receive(g, hal::kMicrosPerSecond).ok());
  CHECK(g.error);
  const hal::CanError e = hal::decode_can_error(g);
  CHECK(e.has(hal::CanErrorClass::bus_off));
  CHECK(e.has(hal::CanErrorClass::controller));
  CHECK(e.has(hal::CanControllerError::tx_passive));
  CHECK(e.tx_error_count == 128);
  CHECK(e.rx_error_count == 5);
  CHECK(plain->receive(g, 200 * hal::kMicrosPerMilli).status == hal::IoStatus::timeout);
  // And the bridge's stream counts it without disturbing its data.
  bridge::CanStreamOptions so;
  so.tx_id = 0x700;
  so.rx_id = 0x701;
  posix::SocketCanOptions with_errors;
  with_errors.error_classes = posix::kAllCanErrors;
  bridge::CanByteStream s(open_bus("vcan0", with_errors), kClock, so);
  const int fd2 = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  REQUIRE(::bind(fd2, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0);
  REQUIRE(::write(fd2, &k, sizeof k) == static_cast<ssize_t>(sizeof k));
  ::close(fd2);
  std::uint8_t buf[8];
  CHECK(s.read(buf, 300 * hal::kMicrosPerMilli).status == hal::IoStatus::timeout);
  CHECK(s.stats().error_frames == 1);
  CHECK(hal::CanError{s.stats().last_error_classes}.has(hal::CanErrorClass::bus_off));
}

TEST_CASE("vcan: an interface that is down or goes away: clear errors, closed, never a hang") {
  REQUIRE(std::system("ip link add dev vcan9 type vcan") == 0);
  auto down = posix::SocketCanBus::open("vcan9");
  REQUIRE_FALSE(down);
  CHECK(down.error == "can vcan9: interface is down (ip link set up vcan9)");
  REQUIRE(std::system("ip link set up vcan9") == 0);
  auto bus = open_bus("vcan9");
  REQUIRE(std::system("ip link delete vcan9") == 0);
  hal::CanFrame g;
  hal::IoResult r{};
  for (int i = 0; i < 20 && r.status != hal::IoStatus::closed; ++i) r = bus->receive(g, 100 * hal::kMicrosPerMilli);
  CHECK(r.status == hal::IoStatus::closed);
  CHECK(bus->send(frame(1, {1}), 0).status == hal::IoStatus::closed);
  auto gone = posix::SocketCanBus::open("vcan9");
  REQUIRE_FALSE(gone);
  CHECK(gone.error.find("can vcan9: no such network interface") == 0);
}

TEST_CASE("vcan: ISO-TP byte streams both ways at once over vcan1, with the throughput") {
  bridge::CanStreamOptions oa, ob;
  oa.tx_id = ob.rx_id = 0x600;
  oa.rx_id = ob.tx_id = 0x601;
  oa.isotp.block_size = ob.isotp.block_size = 16;
  posix::SocketCanOptions fa, fb;
  fa.filters = std::vector<hal::CanFilter>{hal::CanFilter::exact(0x601)};
  fb.filters = std::vector<hal::CanFilter>{hal::CanFilter::exact(0x600)};
  bridge::CanByteStream a(open_bus("vcan1", fa), kClock, oa), b(open_bus("vcan1", fb), kClock, ob);
  Bytes ab(256 * 1024), ba(256 * 1024);
  for (std::size_t i = 0; i < ab.size(); ++i) {
    ab[i] = static_cast<std::uint8_t>(i * 131 + 7);
    ba[i] = static_cast<std::uint8_t>(i * 17 + 3);
  }
  const auto reader = [](hal::ByteStream& s, std::size_t n) {
    Bytes out;
    std::uint8_t buf[1024];
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (out.size() < n && std::chrono::steady_clock::now() < end) {
      const hal::IoResult r = s.read(buf, 100 * hal::kMicrosPerMilli);
      if (r.ok()) out.insert(out.end(), buf, buf + r.bytes);
    }
    return out;
  };
  const auto t0 = std::chrono::steady_clock::now();
  Bytes got_b, got_a;
  bool wa = false, wb = false;
  std::thread ta([&] { wa = a.write(ab, 120 * hal::kMicrosPerSecond).ok(); });
  std::thread tb([&] { wb = b.write(ba, 120 * hal::kMicrosPerSecond).ok(); });
  std::thread rb([&] { got_b = reader(b, ab.size()); });
  got_a = reader(a, ba.size());
  ta.join();
  tb.join();
  rb.join();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(wa);
  CHECK(wb);
  CHECK(got_b == ab);
  CHECK(got_a == ba);
  const bridge::CanStreamStats st = a.stats();
  CHECK(st.rx.dropped() == 0);
  std::printf("VM-METRIC iso-tp over vcan1, both ways at once: 2 x %zu bytes in %.2f s = %.1f KiB/s each way, %llu frames out of a\n",
              ab.size(), s, static_cast<double>(ab.size()) / 1024.0 / s, static_cast<unsigned long long>(st.tx.frames));
}

TEST_CASE("vcan: a Pioneer session tunnelled over vcan0: fastnav-robot-sim, fastnav bridge, fastnav probe") {
  const std::string fastnav = need_env("FASTNAV_BIN"), robot_sim = need_env("FASTNAV_ROBOT_SIM_BIN");
  Child sim({robot_sim, "--tcp", "127.0.0.1:8101"}, "/tmp/robot-sim");
  REQUIRE(log_says("/tmp/robot-sim.out", "listening on tcp", 20));
  Child bridge({fastnav, "bridge", "--a", "tcp:127.0.0.1:8101", "--b", "can:vcan0:0x601:0x600", "--telemetry",
                "can:vcan0", "--json"},
               "/tmp/bridge");
  REQUIRE(log_says("/tmp/bridge.err", "relaying", 20));
  const auto t0 = std::chrono::steady_clock::now();
  Child probe({fastnav, "probe", "--robot", "can:vcan0", "--seconds", "2", "--drive", "--json"}, "/tmp/probe");
  Child telemetry({fastnav, "telemetry", "--from", "can:vcan0", "--count", "5", "--seconds", "60", "--json"}, "/tmp/telemetry");
  // The probe ends by itself after about 7 s; give it 90 (an emulated CPU is slow).
  const bool probe_done = log_says("/tmp/probe.out", "}", 90);
  const double probe_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  INFO("probe stderr: " << probe.err() << "\nbridge stderr: " << bridge.err());
  REQUIRE(probe_done);
  const nlohmann::json j = nlohmann::json::parse(probe.out());
  CHECK(j["connected"] == true);
  CHECK(j["subclass"] == "p2dx");
  CHECK(j["name"] == "fastnav-robot-sim");
  CHECK(j["sip_hz"].get<double>() >= 8.0);
  CHECK(j["sip_hz"].get<double>() <= 12.0);
  CHECK(j["sonars"].size() == 16);  // the p2dx front and rear rings (pioneer/ROBOT-PARAMS.md)
  CHECK(j["drive_dx_mm"].get<double>() >= 300.0);
  CHECK(j["drive_dx_mm"].get<double>() <= 470.0);
  CHECK(j["drive_dtheta_deg"].get<double>() >= 32.0);
  CHECK(j["drive_dtheta_deg"].get<double>() <= 46.0);
  CHECK(probe.wait_exit(30.0) == 0);  // it ends by itself once it has reported
  REQUIRE(log_says("/tmp/telemetry.out", "\"state\"", 30));
  telemetry.stop();
  std::istringstream lines(telemetry.out());
  std::string line;
  int records = 0;
  while (std::getline(lines, line)) {
    if (line.empty()) continue;
    const nlohmann::json t = nlohmann::json::parse(line);
    CHECK(t["state"] == "unknown");  // a bridge knows the robot, not the navigator
    ++records;
  }
  CHECK(records >= 1);
  CHECK(bridge.stop() == 0);
  std::string last;
  std::istringstream out(bridge.out());
  while (std::getline(out, line))
    if (!line.empty()) last = line;
  INFO("bridge stdout: " << bridge.out());
  const nlohmann::json c = nlohmann::json::parse(last);
  CHECK(c["final"] == true);
  CHECK(c["a_to_b"]["bytes"].get<std::uint64_t>() > 2000);  // SIPs from the robot
  CHECK(c["b_to_a"]["bytes"].get<std::uint64_t>() > 100);   // commands from the controller
  CHECK(c["a_to_b"]["drops"] == 0);
  CHECK(c["b"]["frames_out"].get<std::uint64_t>() > 300);
  CHECK(c["b"]["dropped_messages"] == 0);
  CHECK(c["telemetry_records"].get<std::uint64_t>() >= 5);
  std::printf("VM-METRIC tunnelled probe --drive over vcan0: %.1f s, sip_hz %.2f, dx %.1f mm, dtheta %.1f deg\n", probe_s,
              j["sip_hz"].get<double>(), j["drive_dx_mm"].get<double>(), j["drive_dtheta_deg"].get<double>());
  std::printf("VM-METRIC bridge counters: %s\n", last.c_str());
  CHECK(sim.stop() == 0);
}

namespace {

/// probe --drive over a CAN link; its JSON.
nlohmann::json probe_drive(const std::string& fastnav, const std::string& robot, const std::string& log) {
  Child probe({fastnav, "probe", "--robot", robot, "--seconds", "1", "--drive", "--json"}, log);
  const bool done = log_says(log + ".out", "}", 90);
  INFO("probe stderr: " << probe.err());
  REQUIRE(done);
  CHECK(probe.wait_exit(30.0) == 0);  // it ends by itself once it has reported
  return nlohmann::json::parse(probe.out());
}

}  // namespace

TEST_CASE("vcan: the bridge waits for its CAN interface, and uses it again after it goes down and up or is re-created") {
  const std::string fastnav = need_env("FASTNAV_BIN"), robot_sim = need_env("FASTNAV_ROBOT_SIM_BIN");
  REQUIRE(std::system("ip link add dev vcan5 type vcan") == 0);  // there, but down
  Child sim({robot_sim, "--tcp", "127.0.0.1:8102"}, "/tmp/robot-sim-5");
  REQUIRE(log_says("/tmp/robot-sim-5.out", "listening on tcp", 20));
  Child bridge({fastnav, "bridge", "--a", "tcp:127.0.0.1:8102", "--b", "can:vcan5:0x601:0x600", "--json"}, "/tmp/bridge-5");
  INFO("bridge stderr: " << bridge.err());
  CHECK(log_says("/tmp/bridge-5.err", "can:vcan5:0x601:0x600: waiting: can vcan5: interface is down", 20));
  REQUIRE(std::system("ip link set up vcan5") == 0);
  REQUIRE(log_says("/tmp/bridge-5.err", "can:vcan5:0x601:0x600: up", 20));
  const nlohmann::json first = probe_drive(fastnav, "can:vcan5", "/tmp/probe-5a");
  CHECK(first["connected"] == true);
  // That the robot drove through the bridge, not how far: the 1 s drive's length follows the
  // emulated CPU's timing (292 mm was seen under load; 420 mm is usual).
  CHECK(first["drive_dx_mm"].get<double>() >= 200.0);

  REQUIRE(std::system("ip link set down vcan5") == 0);  // taken down under the bridge
  CHECK(log_says("/tmp/bridge-5.err", "can:vcan5:0x601:0x600: lost:", 20));
  REQUIRE(std::system("ip link set up vcan5") == 0);
  REQUIRE(log_says("/tmp/bridge-5.err", "can:vcan5:0x601:0x600: up again", 20));
  const nlohmann::json second = probe_drive(fastnav, "can:vcan5", "/tmp/probe-5b");
  CHECK(second["connected"] == true);
  CHECK(second["drive_dx_mm"].get<double>() >= 200.0);

  REQUIRE(std::system("ip link delete vcan5") == 0);  // gone, then made again
  CHECK(log_says("/tmp/bridge-5.err", "no such network interface", 20));
  REQUIRE(std::system("ip link add dev vcan5 type vcan && ip link set up vcan5") == 0);
  const nlohmann::json third = probe_drive(fastnav, "can:vcan5", "/tmp/probe-5c");
  CHECK(third["connected"] == true);

  CHECK(bridge.stop() == 0);
  std::string line, last;
  std::istringstream out(bridge.out());
  while (std::getline(out, line))
    if (!line.empty()) last = line;
  INFO("bridge stdout: " << bridge.out());
  const nlohmann::json c = nlohmann::json::parse(last);
  CHECK(c["b"]["opens"].get<std::uint64_t>() == 3);
  CHECK(c["b"]["closes"].get<std::uint64_t>() == 2);
  CHECK(c["b"]["open_failures"].get<std::uint64_t>() >= 2);
  std::printf("VM-METRIC bridge across vcan5 down/up and delete/add: %s\n", last.c_str());
  CHECK(sim.stop() == 0);
  (void)std::system("ip link delete vcan5");
}

TEST_CASE("vcan: SocketCAN open errors on a kernel that has it") {
  CHECK(posix::socketcan_available());
  auto missing = posix::SocketCanBus::open("nosuchcan0");
  REQUIRE_FALSE(missing);
  CHECK(missing.error.find("can nosuchcan0: no such network interface") == 0);
  auto lo = posix::SocketCanBus::open("lo");
  REQUIRE_FALSE(lo);
  CHECK(lo.error == "can lo: not a CAN interface");
}
