#include "fastnav/bridge/telemetry_publisher.hpp"

#include <algorithm>
#include <chrono>

#include "fastnav/bridge/stream_can_bus.hpp"

namespace fastnav::bridge {

TelemetryPublisher::TelemetryPublisher(TelemetryOutput output, const hal::Clock& clock, hal::Micros period_us)
    : output_(std::move(output)),
      clock_(clock),
      period_us_(period_us <= 0 ? 0 : std::max<hal::Micros>(period_us, hal::kMicrosPerMilli)) {}

TelemetryPublisher::~TelemetryPublisher() { stop(); }

void TelemetryPublisher::start() {
  if (thread_.joinable()) return;
  stop_.store(false);
  thread_ = std::thread([this] { run(); });
}

void TelemetryPublisher::stop() {
  {
    std::lock_guard lock(mutex_);
    stop_.store(true);
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void TelemetryPublisher::feed(std::span<const std::uint8_t> bytes, bool from_a) noexcept {
  std::lock_guard lock(mutex_);
  (from_a ? from_a_ : from_b_).feed(bytes, clock_.now_us());
}

void TelemetryPublisher::set_navigator(NavigatorState state, bool has_goal, float goal_x_m, float goal_y_m) noexcept {
  std::lock_guard lock(mutex_);
  state_ = state;
  has_goal_ = has_goal;
  goal_x_ = goal_x_m;
  goal_y_ = goal_y_m;
}

void TelemetryPublisher::publish(const hal::TelemetryRecord& record) noexcept {
  {
    std::lock_guard lock(mutex_);
    own_ = true;
    record_ = record;
    pending_ = true;
  }
  wake_.notify_one();
}

void TelemetryPublisher::close() noexcept {
  try {
    stop();
  } catch (...) {  // join() failing: nothing left to do
  }
}

std::uint64_t TelemetryPublisher::sips() const {
  std::lock_guard lock(mutex_);
  return from_a_.sips() + from_b_.sips();
}

Telemetry TelemetryPublisher::snapshot() {
  std::lock_guard lock(mutex_);
  pending_ = false;
  Telemetry t;
  if (own_) {  // the producer's own record: its pose, its navigator
    t = telemetry_from_state(record_.robot, clock_.now_us());
    t.x_m = record_.pose.position.x();
    t.y_m = record_.pose.position.y();
    t.heading_rad = record_.pose.heading;
    t.state = record_.state;
    t.has_goal = record_.has_goal;
    t.goal_x_m = record_.goal.x();
    t.goal_y_m = record_.goal.y();
  } else {
    // The robot's SIPs come from one side only; take the side that has the newest.
    const hal::RobotState& s = from_a_.state().stamp_us >= from_b_.state().stamp_us ? from_a_.state() : from_b_.state();
    t = telemetry_from_state(s, clock_.now_us());
    t.state = state_;
    t.has_goal = has_goal_;
    t.goal_x_m = goal_x_;
    t.goal_y_m = goal_y_;
  }
  t.sequence = sequence_++;
  return t;
}

void TelemetryPublisher::run() {
  hal::Micros next = clock_.now_us();
  while (!stop_.load()) {
    if (!output_.bus && !client_ && output_.accept) {
      // Waits for a client: paces the loop. Records published meanwhile are not sent.
      StreamResult o = output_.accept(period_us_ > 0 ? period_us_ : 100 * hal::kMicrosPerMilli);
      if (o) client_ = std::move(o.value->stream);
      if (!client_) continue;
    }
    if (period_us_ == 0) {  // one record per publish()
      std::unique_lock lock(mutex_);
      wake_.wait_for(lock, std::chrono::milliseconds(100), [this] { return pending_ || stop_.load(); });
      if (!pending_) continue;  // when stopping, the last record still goes out
    } else {
      const hal::Micros now = clock_.now_us();
      if (now < next) {
        std::this_thread::sleep_for(std::chrono::microseconds(std::min<hal::Micros>(next - now, period_us_)));
        continue;
      }
      next = now + period_us_;
    }
    if (!output_.bus && !client_) continue;
    if (output_.producer_only) {
      std::lock_guard lock(mutex_);
      if (!own_) continue;
    }
    send(snapshot());
  }
  // Stopping: a producer's record not sent yet (the final state of a run) still goes out.
  bool last = false;
  {
    std::lock_guard lock(mutex_);
    last = own_ && pending_;
  }
  if (last && (output_.bus || client_)) send(snapshot());
}

void TelemetryPublisher::send(const Telemetry& t) {
  const TelemetryFrames frames = encode_telemetry(t, output_.base_id, output_.extended);
  bool ok = true;
  if (output_.bus) {
    for (const hal::CanFrame& f : frames) ok = ok && output_.bus->send(f, 50 * hal::kMicrosPerMilli).ok();
  } else {
    StreamCanBus bus(*client_);
    for (const hal::CanFrame& f : frames) {
      const hal::IoResult r = bus.send(f, 200 * hal::kMicrosPerMilli);
      ok = ok && r.ok();
      if (r.status == hal::IoStatus::closed) {
        client_.reset();
        break;
      }
    }
  }
  (ok ? records_ : errors_).fetch_add(1);
}

}  // namespace fastnav::bridge
