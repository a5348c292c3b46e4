// The receive/transmit ring of the MCU UART: order, capacity, full and empty, index wrap, and
// one producer with one consumer on two threads (as the interrupt and the main loop are).
#include <catch2/catch.hpp>

#include <array>
#include <cstdint>
#include <thread>

#include "fastnav/mcu/byte_ring.hpp"

using fastnav::mcu::ByteRing;

TEST_CASE("a ring keeps bytes in order and holds exactly its capacity") {
  ByteRing<8> ring;
  CHECK(ring.empty());
  for (std::uint8_t i = 0; i < 8; ++i) REQUIRE(ring.push(i));
  CHECK(ring.size() == 8);
  CHECK_FALSE(ring.push(99));  // full: refused, nothing overwritten
  std::array<std::uint8_t, 16> out{};
  REQUIRE(ring.pop(std::span(out)) == 8);
  for (std::uint8_t i = 0; i < 8; ++i) CHECK(out[i] == i);
  std::uint8_t b = 0;
  CHECK_FALSE(ring.pop(b));
  CHECK(ring.empty());
}

TEST_CASE("a ring's span push stores what fits and says how much") {
  ByteRing<4> ring;
  const std::array<std::uint8_t, 6> data{1, 2, 3, 4, 5, 6};
  CHECK(ring.push(std::span<const std::uint8_t>(data)) == 4);
  CHECK(ring.push(std::span<const std::uint8_t>(data)) == 0);
  std::uint8_t b = 0;
  REQUIRE(ring.pop(b));
  CHECK(b == 1);
  CHECK(ring.push(std::span<const std::uint8_t>(data).subspan(4)) == 1);
  std::array<std::uint8_t, 4> out{};
  REQUIRE(ring.pop(std::span(out)) == 4);
  CHECK(out == std::array<std::uint8_t, 4>{2, 3, 4, 5});
}

TEST_CASE("a ring stays right when its free-running indices wrap past 2^32") {
  for (const std::uint32_t start : {0xFFFFFFFFU - 9U, 0xFFFFFFFFU, 0xFFFFFFFFU - 3U}) {
    ByteRing<8> ring(start);
    std::uint8_t next_in = 0, next_out = 0, b = 0;
    for (int round = 0; round < 5; ++round) {  // fill, half-drain, across the wrap
      while (ring.push(next_in)) ++next_in;
      CHECK(ring.size() == 8);
      for (int k = 0; k < 5; ++k) {
        REQUIRE(ring.pop(b));
        CHECK(b == next_out++);
      }
    }
    while (ring.pop(b)) CHECK(b == next_out++);
    CHECK(next_out == next_in);
    CHECK(ring.empty());
  }
}

TEST_CASE("clear drops everything pushed so far and the ring goes on") {
  ByteRing<4> ring;
  REQUIRE(ring.push(1));
  REQUIRE(ring.push(2));
  ring.clear();
  CHECK(ring.empty());
  REQUIRE(ring.push(3));
  std::uint8_t b = 0;
  REQUIRE(ring.pop(b));
  CHECK(b == 3);
}

TEST_CASE("one producer and one consumer on two threads lose and reorder nothing") {
  constexpr std::uint32_t kBytes = 2'000'000;
  ByteRing<64> ring;
  std::thread producer([&] {
    for (std::uint32_t i = 0; i < kBytes;) {
      if (ring.push(static_cast<std::uint8_t>(i * 7U))) ++i;
    }
  });
  std::uint32_t received = 0, wrong = 0;
  std::array<std::uint8_t, 17> chunk{};
  while (received < kBytes) {
    const std::size_t n = ring.pop(std::span(chunk));
    for (std::size_t k = 0; k < n; ++k, ++received)
      if (chunk[k] != static_cast<std::uint8_t>(received * 7U)) ++wrong;
  }
  producer.join();
  CHECK(wrong == 0);
  CHECK(ring.empty());
}
