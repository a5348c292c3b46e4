#include "fault_proxy.hpp"

#include <random>
#include <stdexcept>
#include <vector>

#include "fastnav/posix/tcp_stream.hpp"

namespace fastnav::test {

FaultProxy::FaultProxy(std::uint16_t upstream_port, std::uint64_t seed) : upstream_port_(upstream_port) {
  auto l = posix::TcpListener::open("127.0.0.1", 0);
  if (!l) throw std::runtime_error(l.error);
  listener_ = std::move(*l.value);
  thread_ = std::thread([this, seed] { run(seed); });
}

FaultProxy::~FaultProxy() {
  stop_ = true;
  thread_.join();
}

void FaultProxy::set_damage(const Damage& d) {
  junk_ = d.junk_per_kib;
  flips_ = d.flips_per_kib;
  truncate_ = d.truncate_chance;
  cut_ = d.cut;
}

void FaultProxy::run(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::uint8_t> buffer(512), out;
  // Forwards one chunk from `from` to `to`, damaged as configured; false when either closed.
  auto pump = [&](hal::ByteStream& from, hal::ByteStream& to) {
    const hal::IoResult r = from.read(buffer, 2 * hal::kMicrosPerMilli);
    if (r.status == hal::IoStatus::timeout) return true;
    if (!r.ok()) return false;
    if (cut_) {
      damaged_ += r.bytes;
      return true;
    }
    out.assign(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(r.bytes));
    const double per_byte_junk = junk_ / 1024.0, per_byte_flip = flips_ / 1024.0;
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (unit(rng) < per_byte_flip) {
        out[i] ^= static_cast<std::uint8_t>(1U << (rng() % 8));
        ++damaged_;
      }
      if (unit(rng) < per_byte_junk) {
        // Junk that looks like a header half the time: the hardest case for a reader.
        const bool header = (rng() & 1) != 0;
        const std::uint8_t junk[] = {0xFA, 0xFB, static_cast<std::uint8_t>(rng())};
        if (header) out.insert(out.begin() + static_cast<std::ptrdiff_t>(i), junk, junk + 3);
        else out.insert(out.begin() + static_cast<std::ptrdiff_t>(i), static_cast<std::uint8_t>(rng()));
        i += header ? 3 : 1;
        damaged_ += header ? 3 : 1;
      }
    }
    if (!out.empty() && unit(rng) < truncate_) {
      const std::size_t keep = rng() % out.size();
      damaged_ += out.size() - keep;
      out.resize(keep);
    }
    forwarded_ += r.bytes;
    if (out.empty()) return true;
    return to.write(out, 200 * hal::kMicrosPerMilli).status != hal::IoStatus::closed;
  };
  // The robot side stays connected while clients come and go, as a serial cable or a WiFi
  // bridge would: the robot never sees its host reconnect, only the traffic stop and resume.
  std::unique_ptr<posix::TcpStream> robot;
  while (!stop_) {
    std::unique_ptr<posix::TcpStream> client = listener_->accept(20 * hal::kMicrosPerMilli);
    if (!client) {
      if (robot) {  // nobody on the client side: drain the robot, like a line with no host
        std::uint8_t sink[256];
        if (robot->read(sink, 0).status == hal::IoStatus::closed) robot.reset();
      }
      continue;
    }
    if (!robot) {
      auto upstream = posix::connect_tcp("127.0.0.1", upstream_port_, hal::kMicrosPerSecond);
      if (!upstream) continue;  // the client sees its connection close
      robot = std::move(*upstream.value);
    }
    ++sessions_;
    while (!stop_ && pump(*client, *robot) && pump(*robot, *client)) {
    }
    if (robot->closed()) robot.reset();
  }
}

}  // namespace fastnav::test
