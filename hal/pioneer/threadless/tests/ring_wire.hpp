#pragma once
// Two hal::ByteStream ends joined by fixed rings on a simulated clock: the ticked base's tests
// run whole sessions over it with the heap-use counter on, so it allocates nothing. A client
// read that finds nothing advances time in 1 ms steps, running the robot side at each step,
// until bytes come or its time-out passes (a read with time-out 0 only looks). Damage is
// scripted by the index of the byte the robot sends: flipped, or dropped for a while.
#include <array>
#include <cstddef>
#include <cstdint>

#include "fastnav/hal/byte_stream.hpp"

namespace fastnav::pioneer::test {

class WireClock final : public hal::Clock {
 public:
  hal::Micros now_us() const noexcept override { return now_; }
  void advance(hal::Micros dt) noexcept { now_ += dt; }

 private:
  hal::Micros now_ = 1000;
};

/// What runs on the robot's end of the wire at every simulated millisecond.
class RobotSide {
 public:
  virtual ~RobotSide() = default;
  virtual void step(hal::Micros now_us) noexcept = 0;
};

class RingWire {
 public:
  static constexpr hal::Micros kStep = 1000;
  static constexpr std::size_t kCapacity = 16384;

  struct Ring {
    std::array<std::uint8_t, kCapacity> bytes{};
    std::size_t head = 0, size = 0;
    bool push(std::uint8_t b) noexcept {
      if (size == kCapacity) return false;
      bytes[(head + size++) % kCapacity] = b;
      return true;
    }
    std::uint8_t pop() noexcept {
      const std::uint8_t b = bytes[head];
      head = (head + 1) % kCapacity;
      --size;
      return b;
    }
  };

  class End final : public hal::ByteStream {
   public:
    End(RingWire& wire, bool client) noexcept : wire_(wire), client_(client) {}
    hal::IoResult read(std::span<std::uint8_t> buffer, hal::Micros timeout_us) noexcept override {
      Ring& in = client_ ? wire_.to_client_ : wire_.to_robot_;
      ++wire_.reads_;
      hal::Micros waited = 0;
      while (in.size == 0) {
        if (wire_.closed_) return {hal::IoStatus::closed, 0, 0};
        if (!client_ || waited >= timeout_us) return {hal::IoStatus::timeout, 0, 0};
        wire_.step();
        waited += kStep;
      }
      std::size_t n = 0;
      while (n < buffer.size() && in.size != 0) buffer[n++] = in.pop();
      return {hal::IoStatus::ok, n, 0};
    }
    hal::IoResult write(std::span<const std::uint8_t> data, hal::Micros) noexcept override {
      if (wire_.closed_) return {hal::IoStatus::closed, 0, 0};
      for (std::uint8_t b : data) {
        if (client_) {
          if (!wire_.cut_) (void)wire_.to_robot_.push(b);
        } else {
          wire_.from_robot(b);
        }
      }
      return {hal::IoStatus::ok, data.size(), 0};
    }
    void discard_input() noexcept override {
      Ring& in = client_ ? wire_.to_client_ : wire_.to_robot_;
      in.head = in.size = 0;
    }

   private:
    RingWire& wire_;
    bool client_;
  };

  explicit RingWire(WireClock& clock) noexcept : clock_(clock) {}

  End& client() noexcept { return client_end_; }
  End& robot() noexcept { return robot_end_; }
  void set_robot(RobotSide* robot) noexcept { robot_ = robot; }

  /// Simulated time passes with no client read (the client's loop is busy or hung).
  void run_for(hal::Micros dt) noexcept {
    for (hal::Micros t = 0; t < dt; t += kStep) step();
  }
  /// Drops every byte both ways while true (a dead but open link).
  void set_cut(bool cut) noexcept { cut_ = cut; }
  /// Both ends see closed from now on (a device unplugged).
  void close() noexcept { closed_ = true; }
  /// Flips the low bit of the robot's byte number `index` (counted from 0 over the wire's life).
  void flip_robot_byte(std::uint64_t index) noexcept { flip_at_ = index; }
  /// Drops the robot's bytes from number `index` on, for `duration_us` from when it is sent.
  void drop_robot_bytes_from(std::uint64_t index, hal::Micros duration_us) noexcept {
    drop_from_ = index;
    drop_for_us_ = duration_us;
  }
  std::uint64_t robot_bytes() const noexcept { return robot_bytes_; }
  std::uint64_t reads() const noexcept { return reads_; }

 private:
  void step() noexcept {
    clock_.advance(kStep);
    if (robot_ != nullptr) robot_->step(clock_.now_us());
  }
  void from_robot(std::uint8_t b) noexcept {
    const std::uint64_t index = robot_bytes_++;
    if (index == drop_from_) drop_until_us_ = clock_.now_us() + drop_for_us_;
    if (index >= drop_from_ && clock_.now_us() < drop_until_us_) return;
    if (index == flip_at_) b ^= 0x01;
    if (!cut_) (void)to_client_.push(b);
  }

  WireClock& clock_;
  RobotSide* robot_ = nullptr;
  Ring to_client_{}, to_robot_{};
  End client_end_{*this, true};
  End robot_end_{*this, false};
  bool cut_ = false;
  bool closed_ = false;
  std::uint64_t robot_bytes_ = 0;
  std::uint64_t reads_ = 0;
  std::uint64_t flip_at_ = ~std::uint64_t{0};
  std::uint64_t drop_from_ = ~std::uint64_t{0};
  hal::Micros drop_for_us_ = 0;
  hal::Micros drop_until_us_ = 0;
};

}  // namespace fastnav::pioneer::test
