#pragma once
// The relay engine of `fastnav bridge`: endpoint A <-> endpoint B, each a hal::ByteStream
// (serial port, TCP connection, pty, or CanByteStream over a CAN bus), with counters per
// direction (bytes, chunks, drops, errors) and per endpoint (opens, closes; frames, dropped
// messages and error frames of a CAN link). Two threads, one per direction: each reads its
// source and writes to the other side, so one stream is read by one thread and written by the
// other, as every hal::ByteStream allows.
//
// A vanished endpoint (it read or wrote `closed`, or its network is down, ENETDOWN): if it may
// be reopened (`reopen`; a listener takes the next client), its reading thread reopens it with
// a bounded back-off (at once, then after reopen_interval_us, doubling up to
// reopen_max_interval_us) while the other side stays up; bytes meant for it meanwhile are
// dropped and counted, never kept for the next stream (so nothing is reordered or repeated
// across a reconnect). Otherwise the relay stops with failure() naming the endpoint and the
// reason. An endpoint that `wait_at_start` is not opened by start(): its thread opens it the
// same way, so the relay runs before its peers are up. Each state change (waiting, up, lost)
// is logged once, not every retry; an error that is Failure::permanent ends the relay.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <thread>

#include "fastnav/hal/byte_stream.hpp"
#include "fastnav/hal/result.hpp"
#include "fastnav/hal/time.hpp"

namespace fastnav::bridge {

/// Counters of a framed link under a stream (a CAN endpoint); zero for a plain stream.
struct LinkStats {
  std::uint64_t frames_in = 0, frames_out = 0;
  std::uint64_t messages_in = 0, messages_out = 0;
  std::uint64_t dropped_messages = 0;  ///< lost, duplicated-away, timed out, refused (both ways)
  std::uint64_t duplicates = 0;
  std::uint64_t errors = 0;            ///< bus errors and messages the peer did not take
  std::uint64_t error_frames = 0;
};

/// A stream an endpoint opened, with the counters of the framed link under it.
struct LinkStream {
  std::unique_ptr<hal::ByteStream> stream;  ///< never null in an open that succeeded
  std::function<LinkStats()> stats;         ///< a CAN link's counters, valid while `stream` lives; empty: none
};
/// Opening an endpoint: its stream, or why not. Failure::permanent: retrying cannot help (a bad
/// baud, no AF_CAN), the relay fails; Failure::timed_out: a listener had no client yet (no error).
using StreamResult = hal::Result<LinkStream>;

/// A stream with no link under it (serial, TCP, pty) as an endpoint's open; a failure keeps
/// its message and kind.
template <class Stream>
StreamResult plain_stream(hal::Result<std::unique_ptr<Stream>> opened) {
  if (!opened) return StreamResult::failure(std::move(opened.error), opened.kind);
  return StreamResult::success({std::move(*opened.value), {}});
}

/// Where an endpoint is: opened (up), not (yet or again) opened and retrying (waiting), or a
/// listener without a client (listening).
enum class EndpointState { waiting, up, listening };
const char* to_string(EndpointState s) noexcept;

struct RelayEndpoint {
  std::string name;  ///< the address as given, for messages
  /// Opens (again), waiting at most `timeout_us` (a listener: for a client).
  std::function<StreamResult(hal::Micros timeout_us)> open;
  bool reopen = false;    ///< after it closes: open again, else the relay fails
  bool listener = false;  ///< it waits for a client: not opened at start(), no client is no error
  bool wait_at_start = false;  ///< not opened by start(): its thread opens it, retrying until it can
};

struct DirectionCounters {
  std::uint64_t bytes = 0;   ///< delivered to the other side
  std::uint64_t chunks = 0;  ///< reads that carried bytes
  std::uint64_t drops = 0;   ///< bytes read but not delivered (the other side down or not taking them)
  std::uint64_t errors = 0;  ///< read or write failures (not time-outs)
};

struct EndpointCounters {
  bool up = false;
  EndpointState state = EndpointState::waiting;
  std::uint64_t opens = 0, closes = 0, open_failures = 0;
  LinkStats link{};  ///< summed over every stream it had
  std::string last_error;
};

struct RelayCounters {
  DirectionCounters a_to_b, b_to_a;
  EndpointCounters a, b;
};

struct RelayOptions {
  hal::Micros read_timeout_us = 100 * hal::kMicrosPerMilli;
  hal::Micros write_timeout_us = 1000 * hal::kMicrosPerMilli;
  /// The back-off between open attempts: the first at once, then this, doubling each failure
  /// up to reopen_max_interval_us; a successful open starts it over.
  hal::Micros reopen_interval_us = 250 * hal::kMicrosPerMilli;
  hal::Micros reopen_max_interval_us = 2 * hal::kMicrosPerSecond;
  /// How long one connect attempt may take (a TCP peer that does not answer).
  hal::Micros open_timeout_us = 1 * hal::kMicrosPerSecond;
  std::size_t chunk = 1024;
  /// Sees every chunk read, before it is written (from A when from_a), from the relay's
  /// threads: keep it short and thread-safe.
  std::function<void(std::span<const std::uint8_t> bytes, bool from_a)> tap;
  /// One line per event (opened, closed, reconnecting), from the relay's threads.
  std::function<void(const std::string& line)> log;
};

class Relay {
 public:
  Relay(RelayEndpoint a, RelayEndpoint b, RelayOptions options = {});
  ~Relay();
  Relay(const Relay&) = delete;
  Relay& operator=(const Relay&) = delete;

  /// Opens the endpoints that are neither listeners nor wait_at_start (each at most
  /// `open_timeout_us`), then starts the two threads. false, with failure(), if one cannot be
  /// opened.
  bool start(hal::Micros open_timeout_us);
  /// Stops both threads and closes the endpoints, in any state (waiting, up). Returns within
  /// about a read time-out or an open attempt's time-out.
  void stop();
  /// False after stop() or after an endpoint that may not be reopened went away.
  bool running() const noexcept { return running_.load() && !failed_.load(); }
  /// Why the relay stopped by itself (empty if it did not).
  std::string failure() const;
  RelayCounters counters() const;

 private:
  struct Slot;
  void pump(Slot& from, Slot& to, DirectionCounters& counters, bool from_a);
  bool reopen(Slot& slot, hal::Micros timeout_us);
  void close_slot(Slot& slot, const std::shared_ptr<hal::ByteStream>& stream, const std::string& why);
  void fail(const std::string& why);
  void log(const std::string& line) const;

  RelayOptions options_;
  std::unique_ptr<Slot> a_, b_;
  mutable std::mutex mutex_;  // counters and failure
  DirectionCounters a_to_b_{}, b_to_a_{};
  std::string failure_;
  std::atomic<bool> running_{false}, failed_{false}, stop_{false};
  std::thread ab_, ba_;
};

}  // namespace fastnav::bridge
