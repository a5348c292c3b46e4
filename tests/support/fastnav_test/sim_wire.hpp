#pragma once
// Two hal::ByteStream ends joined in memory on a simulated clock, for deterministic protocol
// tests without threads. A client read that finds nothing advances simulated time in 1 ms
// ticks and calls `tick(now)` each time (the robot side steps its model and emulator there),
// until bytes arrive or the time-out passes. Test support only.
#include <cstdint>
#include <deque>
#include <functional>
#include <random>

#include "fastnav/hal/byte_stream.hpp"

namespace fastnav::test {

/// A clock the wire advances.
class WireClock final : public hal::Clock {
 public:
  hal::Micros now_us() const noexcept override { return now_; }
  void advance(hal::Micros dt) noexcept { now_ += dt; }

 private:
  hal::Micros now_ = 1000;
};

class SimWire {
 public:
  static constexpr hal::Micros kTick = 1000;

  class End final : public hal::ByteStream {
   public:
    End(SimWire& wire, bool client) : wire_(wire), client_(client) {}
    hal::IoResult read(std::span<std::uint8_t> buffer, hal::Micros timeout_us) noexcept override {
      auto& in = client_ ? wire_.to_client_ : wire_.to_robot_;
      hal::Micros waited = 0;
      while (in.empty()) {
        if (wire_.closed_) return {hal::IoStatus::closed, 0, 0};
        // Only the client side waits: the robot side is serviced from tick() at timeout 0.
        if (!client_ || waited >= timeout_us) return {hal::IoStatus::timeout, 0, 0};
        wire_.clock_.advance(kTick);
        waited += kTick;
        if (wire_.tick) wire_.tick(wire_.clock_.now_us());
      }
      std::size_t n = 0;
      while (n < buffer.size() && !in.empty()) {
        buffer[n++] = in.front();
        in.pop_front();
      }
      return {hal::IoStatus::ok, n, 0};
    }
    hal::IoResult write(std::span<const std::uint8_t> data, hal::Micros) noexcept override {
      if (wire_.closed_) return {hal::IoStatus::closed, 0, 0};
      auto& out = client_ ? wire_.to_robot_ : wire_.to_client_;
      if (!wire_.cut_)
        for (std::uint8_t b : data) wire_.damage_and_push(out, b);
      return {hal::IoStatus::ok, data.size(), 0};
    }
    void discard_input() noexcept override { (client_ ? wire_.to_client_ : wire_.to_robot_).clear(); }

   private:
    SimWire& wire_;
    bool client_;
  };

  explicit SimWire(WireClock& clock) : clock_(clock) {}

  End& client() noexcept { return client_end_; }
  End& robot() noexcept { return robot_end_; }
  WireClock& clock() noexcept { return clock_; }

  /// Runs the robot side for `dt` of simulated time in ticks (the client is busy elsewhere).
  void run_for(hal::Micros dt) {
    for (hal::Micros t = 0; t < dt; t += kTick) {
      clock_.advance(kTick);
      if (tick) tick(clock_.now_us());
    }
  }
  /// Drops every byte both ways while true (a dead but open link).
  void set_cut(bool cut) noexcept { cut_ = cut; }
  /// Flips a bit of each byte with probability p (seeded).
  void set_bit_error_rate(double p, std::uint64_t seed) {
    ber_ = p;
    rng_.seed(seed);
  }
  void close() noexcept { closed_ = true; }

  std::function<void(hal::Micros)> tick;

 private:
  void damage_and_push(std::deque<std::uint8_t>& out, std::uint8_t b) {
    if (ber_ > 0.0 && std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < ber_)
      b = static_cast<std::uint8_t>(b ^ (1U << (rng_() % 8)));
    out.push_back(b);
  }

  WireClock& clock_;
  std::deque<std::uint8_t> to_client_, to_robot_;
  End client_end_{*this, true};
  End robot_end_{*this, false};
  bool cut_ = false;
  bool closed_ = false;
  double ber_ = 0.0;
  std::mt19937_64 rng_{1};
};

}  // namespace fastnav::test
