#include "fastnav/bridge/relay.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <system_error>
#include <vector>

namespace fastnav::bridge {
namespace {

hal::Micros steady_us() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void sleep_for_us(hal::Micros us) {
  if (us > 0) std::this_thread::sleep_for(std::chrono::microseconds(us));
}

std::string reason(const hal::IoResult& r) {
  std::string text = hal::to_string(r.status);
  if (r.sys_errno != 0) text += " (" + std::generic_category().message(r.sys_errno) + ")";
  return text;
}

// A network interface that went down (a CAN link: `ip link set down`): the stream is given up
// and reopened, and opening it waits until the interface is up again.
bool network_down(const hal::IoResult& r) { return r.status == hal::IoStatus::error && r.sys_errno == ENETDOWN; }

std::string seconds_text(hal::Micros us) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", static_cast<double>(us) / 1e6);
  return text;
}

void add(LinkStats& sum, const LinkStats& s) {
  sum.frames_in += s.frames_in;
  sum.frames_out += s.frames_out;
  sum.messages_in += s.messages_in;
  sum.messages_out += s.messages_out;
  sum.dropped_messages += s.dropped_messages;
  sum.duplicates += s.duplicates;
  sum.errors += s.errors;
  sum.error_frames += s.error_frames;
}

// An opener that succeeds without a stream, or fails without a reason, still gets one.
StreamResult checked(StreamResult opened) {
  if (opened && !opened.value->stream) return StreamResult::failure("could not be opened");
  if (!opened && opened.error.empty()) opened.error = "could not be opened";
  return opened;
}

}  // namespace

const char* to_string(EndpointState s) noexcept {
  switch (s) {
    case EndpointState::waiting: return "waiting";
    case EndpointState::up: return "up";
    case EndpointState::listening: return "listening";
  }
  return "unknown";
}

struct Relay::Slot {
  explicit Slot(RelayEndpoint e) : endpoint(std::move(e)) {}
  std::shared_ptr<hal::ByteStream> get() const {
    std::lock_guard lock(mutex);
    return stream;
  }
  RelayEndpoint endpoint;
  mutable std::mutex mutex;
  std::shared_ptr<hal::ByteStream> stream;
  std::function<LinkStats()> stats;
  LinkStats closed_sum{};
  EndpointCounters counters{};
  hal::Micros next_open_us = 0;
  hal::Micros backoff_us = 0;       ///< the wait after the next failed attempt
  std::string last_logged_error;    ///< the waiting reason last logged (each change once)
};

Relay::Relay(RelayEndpoint a, RelayEndpoint b, RelayOptions options)
    : options_(std::move(options)), a_(std::make_unique<Slot>(std::move(a))), b_(std::make_unique<Slot>(std::move(b))) {
  if (options_.chunk == 0) options_.chunk = 1024;
  if (options_.reopen_interval_us <= 0) options_.reopen_interval_us = 1;
  options_.reopen_max_interval_us = std::max(options_.reopen_max_interval_us, options_.reopen_interval_us);
  for (Slot* s : {a_.get(), b_.get()}) {
    s->backoff_us = options_.reopen_interval_us;
    s->counters.state = s->endpoint.listener ? EndpointState::listening : EndpointState::waiting;
  }
}

Relay::~Relay() { stop(); }

void Relay::log(const std::string& line) const {
  if (options_.log) options_.log(line);
}

std::string Relay::failure() const {
  std::lock_guard lock(mutex_);
  return failure_;
}

void Relay::fail(const std::string& why) {
  {
    std::lock_guard lock(mutex_);
    if (failure_.empty()) failure_ = why;
  }
  failed_.store(true);
  log(why);
}

bool Relay::start(hal::Micros open_timeout_us) {
  if (running_.load()) return true;
  for (Slot* s : {a_.get(), b_.get()}) {
    if (s->endpoint.listener || s->endpoint.wait_at_start) continue;
    StreamResult o = checked(s->endpoint.open(open_timeout_us));
    if (!o) {
      std::lock_guard lock(mutex_);
      failure_ = s->endpoint.name + ": " + o.error;
      return false;
    }
    std::lock_guard lock(s->mutex);
    s->stream = std::move(o.value->stream);
    s->stats = std::move(o.value->stats);
    s->counters.up = true;
    s->counters.state = EndpointState::up;
    ++s->counters.opens;
  }
  stop_.store(false);
  failed_.store(false);
  running_.store(true);
  ab_ = std::thread([this] { pump(*a_, *b_, a_to_b_, true); });
  ba_ = std::thread([this] { pump(*b_, *a_, b_to_a_, false); });
  return true;
}

void Relay::stop() {
  stop_.store(true);
  if (ab_.joinable()) ab_.join();
  if (ba_.joinable()) ba_.join();
  for (Slot* s : {a_.get(), b_.get()}) {
    std::lock_guard lock(s->mutex);
    if (s->stream && s->stats) add(s->closed_sum, s->stats());
    s->stats = nullptr;
    s->stream.reset();
    s->counters.up = false;
    s->counters.state = s->endpoint.listener ? EndpointState::listening : EndpointState::waiting;
  }
  running_.store(false);
}

void Relay::close_slot(Slot& slot, const std::shared_ptr<hal::ByteStream>& stream, const std::string& why) {
  {
    std::lock_guard lock(slot.mutex);
    if (slot.stream != stream || !stream) return;  // the other thread got there first
    if (slot.stats) add(slot.closed_sum, slot.stats());
    slot.stats = nullptr;
    slot.stream.reset();
    slot.counters.up = false;
    slot.counters.state = slot.endpoint.listener ? EndpointState::listening : EndpointState::waiting;
    ++slot.counters.closes;
    slot.counters.last_error = why;
    slot.next_open_us = steady_us();  // the first attempt at once, then the back-off
    slot.backoff_us = options_.reopen_interval_us;
    slot.last_logged_error.clear();
  }
  if (!slot.endpoint.reopen && !slot.endpoint.listener) {
    fail(slot.endpoint.name + ": " + why);
    return;
  }
  log(slot.endpoint.name + ": lost: " + why + (slot.endpoint.listener ? "; waiting for the next client" : "; reopening"));
}

bool Relay::reopen(Slot& slot, hal::Micros timeout_us) {
  const RelayEndpoint& e = slot.endpoint;
  if (!e.reopen && !e.listener && !e.wait_at_start) {  // gone for good (the relay has failed); pace the loop
    sleep_for_us(options_.read_timeout_us);
    return false;
  }
  const hal::Micros now = steady_us();
  hal::Micros due = 0;
  {
    std::lock_guard lock(slot.mutex);
    due = slot.next_open_us;
  }
  if (!e.listener && now < due) {
    sleep_for_us(std::min<hal::Micros>(due - now, 50 * hal::kMicrosPerMilli));
    return false;
  }
  StreamResult o = checked(e.open(e.listener ? options_.read_timeout_us : timeout_us));
  if (o) {
    bool again = false;
    {
      std::lock_guard lock(slot.mutex);
      slot.stream = std::move(o.value->stream);
      slot.stats = std::move(o.value->stats);
      slot.counters.up = true;
      slot.counters.state = EndpointState::up;
      again = slot.counters.opens > 0;
      ++slot.counters.opens;
      slot.backoff_us = options_.reopen_interval_us;
      slot.last_logged_error.clear();
    }
    log(e.name + (e.listener ? ": client connected" : again ? ": up again" : ": up"));
    return true;
  }
  if (e.listener && o.kind == hal::Failure::timed_out) return false;  // no client yet: not an error
  if (o.kind == hal::Failure::permanent) {
    {
      std::lock_guard lock(slot.mutex);
      ++slot.counters.open_failures;
      slot.counters.last_error = o.error;
    }
    fail(e.name + ": " + o.error);
    return false;
  }
  bool new_error = false;
  {
    std::lock_guard lock(slot.mutex);
    ++slot.counters.open_failures;
    slot.counters.last_error = o.error;
    slot.next_open_us = steady_us() + slot.backoff_us;
    slot.backoff_us = std::min(2 * slot.backoff_us, options_.reopen_max_interval_us);
    new_error = o.error != slot.last_logged_error;
    slot.last_logged_error = o.error;
  }
  if (new_error) {
    log(e.name + ": waiting: " + o.error + " (retrying after " + seconds_text(options_.reopen_interval_us) +
        ", doubling up to " + seconds_text(options_.reopen_max_interval_us) + ")");
  }
  if (e.listener) sleep_for_us(options_.reopen_interval_us);
  return false;
}

void Relay::pump(Slot& from, Slot& to, DirectionCounters& counters, bool from_a) {
  std::vector<std::uint8_t> buffer(options_.chunk);
  const hal::Micros reopen_timeout = options_.open_timeout_us;
  while (!stop_.load() && !failed_.load()) {
    const std::shared_ptr<hal::ByteStream> source = from.get();
    if (!source) {
      reopen(from, reopen_timeout);
      continue;
    }
    const hal::IoResult r = source->read(buffer, options_.read_timeout_us);
    if (r.ok() && r.bytes > 0) {
      const std::span<const std::uint8_t> chunk(buffer.data(), r.bytes);
      if (options_.tap) options_.tap(chunk, from_a);
      const std::shared_ptr<hal::ByteStream> sink = to.get();
      hal::IoResult w{hal::IoStatus::closed, 0, 0};
      if (sink) w = sink->write(chunk, options_.write_timeout_us);
      {
        std::lock_guard lock(mutex_);
        ++counters.chunks;
        counters.bytes += w.bytes;
        counters.drops += r.bytes - std::min(w.bytes, r.bytes);
        if (sink && w.status == hal::IoStatus::error) ++counters.errors;
      }
      if (sink && (w.status == hal::IoStatus::closed || network_down(w))) close_slot(to, sink, reason(w) + " while writing");
      continue;
    }
    if (r.status == hal::IoStatus::closed || network_down(r)) {
      close_slot(from, source, reason(r));
    } else if (r.status == hal::IoStatus::error) {
      {
        std::lock_guard lock(mutex_);
        ++counters.errors;
      }
      sleep_for_us(10 * hal::kMicrosPerMilli);  // an error that repeats must not spin
    }
  }
}

RelayCounters Relay::counters() const {
  RelayCounters c;
  {
    std::lock_guard lock(mutex_);
    c.a_to_b = a_to_b_;
    c.b_to_a = b_to_a_;
  }
  for (auto [slot, out] : {std::pair{a_.get(), &c.a}, std::pair{b_.get(), &c.b}}) {
    std::lock_guard lock(slot->mutex);
    *out = slot->counters;
    out->link = slot->closed_sum;
    if (slot->stream && slot->stats) add(out->link, slot->stats());
  }
  return c;
}

}  // namespace fastnav::bridge
