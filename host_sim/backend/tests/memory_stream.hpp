#pragma once
// An in-memory hal::ByteStream pair for the emulator tests: what one end writes, the other
// reads, in order; either end can hang up. Test code: it uses the heap freely.
#include <algorithm>
#include <cstdint>
#include <deque>
#include <memory>
#include <span>
#include <vector>

#include "fastnav/hal/byte_stream.hpp"

namespace fastnav::host_sim::test {

struct Pipe {
  std::deque<std::uint8_t> bytes;
  bool closed = false;
};

class MemoryStream final : public hal::ByteStream {
 public:
  MemoryStream(std::shared_ptr<Pipe> in, std::shared_ptr<Pipe> out) : in_(std::move(in)), out_(std::move(out)) {}

  hal::IoResult read(std::span<std::uint8_t> buffer, hal::Micros /*timeout_us*/) noexcept override {
    if (in_->bytes.empty()) return {in_->closed ? hal::IoStatus::closed : hal::IoStatus::timeout, 0, 0};
    const std::size_t n = std::min(buffer.size(), in_->bytes.size());
    std::copy_n(in_->bytes.begin(), n, buffer.begin());
    in_->bytes.erase(in_->bytes.begin(), in_->bytes.begin() + static_cast<std::ptrdiff_t>(n));
    return {hal::IoStatus::ok, n, 0};
  }
  hal::IoResult write(std::span<const std::uint8_t> data, hal::Micros /*timeout_us*/) noexcept override {
    if (out_->closed) return {hal::IoStatus::closed, 0, 0};
    out_->bytes.insert(out_->bytes.end(), data.begin(), data.end());
    return {hal::IoStatus::ok, data.size(), 0};
  }
  void discard_input() noexcept override { in_->bytes.clear(); }

  /// Test side helper: everything the peer wrote that this end has not read yet.
  std::vector<std::uint8_t> drain_written() {
    std::vector<std::uint8_t> v(in_->bytes.begin(), in_->bytes.end());
    in_->bytes.clear();
    return v;
  }
  /// The peer hangs up: reads see closed once the pending bytes are read; writes fail.
  void hang_up() {
    in_->closed = true;
    out_->closed = true;
  }

 private:
  std::shared_ptr<Pipe> in_, out_;
};

/// Two connected ends: `robot` for the emulator, `client` for the test playing the client.
struct StreamPair {
  std::shared_ptr<Pipe> to_robot = std::make_shared<Pipe>(), to_client = std::make_shared<Pipe>();
  MemoryStream robot{to_robot, to_client};
  MemoryStream client{to_client, to_robot};
};

}  // namespace fastnav::host_sim::test
