#include "fastnav/pioneer/pioneer_base.hpp"

#include <chrono>
#include <utility>

namespace fastnav::pioneer {
namespace {
// How often the service thread ticks the base. SIPs come every 100 ms; 5 ms keeps their
// latency small without holding the lock while waiting.
constexpr auto kServicePeriod = std::chrono::milliseconds(5);
}  // namespace

/// The base's StreamSource over the LinkOpener. Opening can take as long as a TCP connect, so
/// the lock the tick runs under is let go meanwhile: the controller's calls go on (the base is
/// between sessions then, so they answer link_fault or not_connected at once).
class PioneerBase::OpenerSource final : public StreamSource {
 public:
  explicit OpenerSource(LinkOpener& opener) : opener_(opener) {}

  hal::ByteStream* acquire() noexcept override {
    if (lock_ != nullptr) lock_->unlock();
    LinkOpener::result_type opened = opener_();
    if (lock_ != nullptr) lock_->lock();
    // An opener that succeeds with no stream is a failure too.
    if (opened && *opened.value) {
      stream_ = std::move(*opened.value);
    } else {
      stream_.reset();
      error_ = opened ? "the link opener gave no stream" : opened.error;
    }
    return stream_.get();
  }
  void release(hal::ByteStream&) noexcept override { stream_.reset(); }
  const char* acquire_error() const noexcept override { return error_.c_str(); }

  std::unique_lock<std::mutex>* lock_ = nullptr;  ///< held by the caller of tick()

 private:
  LinkOpener& opener_;
  std::unique_ptr<hal::ByteStream> stream_;
  std::string error_;
};

PioneerBase::PioneerBase(LinkOpener opener, const hal::Clock& clock, BaseConfig config)
    : opener_(std::move(opener)), config_(std::move(config)), source_(std::make_unique<OpenerSource>(opener_)) {
  config_.session.params = config_.model ? &*config_.model : nullptr;
  config_.session.params_file = config_.params_file_text;
  base_.emplace(*source_, clock, static_cast<const LinkTiming&>(config_));
}

PioneerBase::~PioneerBase() { disconnect(); }

void PioneerBase::tick_locked(std::unique_lock<std::mutex>& lock) {
  source_->lock_ = &lock;
  base_->tick(0);
  source_->lock_ = nullptr;
}

hal::BaseStatus PioneerBase::connect(hal::Micros timeout_us) {
  if (thread_.joinable()) return hal::BaseStatus::ok;
  // The link and the handshake are retried until the time-out (a robot, a bridge or a serial
  // adapter that comes up after the controller is waited for); a robot of an unknown model is
  // refused at once. The base does both; this loop only paces it.
  std::unique_lock lock(mutex_);
  base_->begin_connect(timeout_us);
  for (;;) {
    tick_locked(lock);
    if (base_->phase() != LinkPhase::connecting) break;
    lock.unlock();
    std::this_thread::sleep_for(kServicePeriod);
    lock.lock();
  }
  if (base_->phase() != LinkPhase::open) return base_->connect_status();
  returned_sequence_ = 0;
  stopping_ = false;
  thread_ = std::thread([this] { run(); });
  return hal::BaseStatus::ok;
}

void PioneerBase::run() {
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      if (stopping_) return;
      const LinkPhase phase = base_->phase();
      const std::uint32_t sequence = base_->latest_state().sequence;
      tick_locked(lock);
      if (base_->phase() != phase || base_->latest_state().sequence != sequence) changed_.notify_all();
    }
    std::this_thread::sleep_for(kServicePeriod);
  }
}

hal::BaseStatus PioneerBase::enable_motors(bool on) {
  std::lock_guard lock(mutex_);
  return base_->enable_motors(on);
}

hal::BaseStatus PioneerBase::set_velocity(float v_mps, float w_radps) {
  std::lock_guard lock(mutex_);
  return base_->set_velocity(v_mps, w_radps);
}

hal::BaseStatus PioneerBase::stop() {
  std::lock_guard lock(mutex_);
  return base_->stop();
}

hal::BaseStatus PioneerBase::emergency_stop() {
  std::lock_guard lock(mutex_);
  return base_->emergency_stop();
}

hal::BaseStatus PioneerBase::poll(hal::RobotState& state, hal::Micros wait_us) {
  std::unique_lock lock(mutex_);
  const bool fresh = changed_.wait_for(lock, std::chrono::microseconds(wait_us > 0 ? wait_us : 0), [&] {
    return stopping_ || base_->phase() == LinkPhase::reconnecting || base_->latest_state().sequence != returned_sequence_;
  });
  state = base_->latest_state();
  if (base_->phase() == LinkPhase::reconnecting) return hal::BaseStatus::link_fault;
  if (base_->phase() != LinkPhase::open) return hal::BaseStatus::not_connected;
  if (!fresh || state.sequence == returned_sequence_) return hal::BaseStatus::timeout;
  returned_sequence_ = state.sequence;
  return hal::BaseStatus::ok;
}

hal::RobotIdentity PioneerBase::identity() const {
  std::lock_guard lock(mutex_);
  return base_->identity();
}

core::RobotDescription PioneerBase::description() const {
  std::lock_guard lock(mutex_);
  return base_->description();
}

RobotParams PioneerBase::params() const {
  std::lock_guard lock(mutex_);
  return base_->params();
}

std::vector<std::uint8_t> PioneerBase::config_packet() const {
  std::lock_guard lock(mutex_);
  const auto p = base_->config_packet();
  return {p.begin(), p.end()};
}

BaseHealth PioneerBase::health() const {
  std::lock_guard lock(mutex_);
  const LinkHealth h = base_->health();
  return {h.faults, h.reconnects, h.last_error, h.session, h.reader};
}

void PioneerBase::disconnect() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    changed_.notify_all();
  }
  if (thread_.joinable()) thread_.join();
  std::lock_guard lock(mutex_);
  base_->disconnect();
}

}  // namespace fastnav::pioneer
