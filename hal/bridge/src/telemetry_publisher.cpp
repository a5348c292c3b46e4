#include "fastnav/bridge/telemetry_publisher.hpp"

#include <chrono>

#include "fastnav/bridge/stream_can_bus.hpp"

namespace fastnav::bridge {

TelemetryPublisher::TelemetryPublisher(TelemetryOutput output, const hal::Clock& clock, hal::Micros period_us)
    : output_(std::move(output)), clock_(clock), period_us_(std::max<hal::Micros>(period_us, hal::kMicrosPerMilli)) {}

TelemetryPublisher::~TelemetryPublisher() { stop(); }

void TelemetryPublisher::start() {
  if (thread_.joinable()) return;
  stop_.store(false);
  thread_ = std::thread([this] { run(); });
}

void TelemetryPublisher::stop() {
  stop_.store(true);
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

std::uint64_t TelemetryPublisher::sips() const {
  std::lock_guard lock(mutex_);
  return from_a_.sips() + from_b_.sips();
}

Telemetry TelemetryPublisher::snapshot() {
  std::lock_guard lock(mutex_);
  // The robot's SIPs come from one side only; take the side that has the newest.
  const hal::RobotState& s = from_a_.state().stamp_us >= from_b_.state().stamp_us ? from_a_.state() : from_b_.state();
  Telemetry t = telemetry_from_state(s, clock_.now_us());
  t.state = state_;
  t.has_goal = has_goal_;
  t.goal_x_m = goal_x_;
  t.goal_y_m = goal_y_;
  t.sequence = sequence_++;
  return t;
}

void TelemetryPublisher::run() {
  hal::Micros next = clock_.now_us();
  while (!stop_.load()) {
    if (!output_.bus && !client_ && output_.accept) {
      OpenedStream o = output_.accept(period_us_);  // waits for a client: paces the loop
      client_ = std::move(o.stream);
      if (!client_) continue;
    }
    const hal::Micros now = clock_.now_us();
    if (now < next) {
      std::this_thread::sleep_for(std::chrono::microseconds(std::min<hal::Micros>(next - now, period_us_)));
      continue;
    }
    next = now + period_us_;
    const TelemetryFrames frames = encode_telemetry(snapshot(), output_.base_id, output_.extended);
    bool ok = true;
    if (output_.bus) {
      for (const hal::CanFrame& f : frames) ok = ok && output_.bus->send(f, 50 * hal::kMicrosPerMilli).ok();
    } else if (client_) {
      StreamCanBus bus(*client_);
      for (const hal::CanFrame& f : frames) {
        const hal::IoResult r = bus.send(f, 200 * hal::kMicrosPerMilli);
        ok = ok && r.ok();
        if (r.status == hal::IoStatus::closed) {
          client_.reset();
          break;
        }
      }
    } else {
      continue;
    }
    (ok ? records_ : errors_).fetch_add(1);
  }
}

}  // namespace fastnav::bridge
