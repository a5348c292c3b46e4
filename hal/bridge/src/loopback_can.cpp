#include "fastnav/bridge/loopback_can.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>

namespace fastnav::bridge {

using hal::IoResult;
using hal::IoStatus;

std::shared_ptr<LoopbackCanNetwork> LoopbackCanNetwork::create() {
  return std::shared_ptr<LoopbackCanNetwork>(new LoopbackCanNetwork());
}

std::unique_ptr<LoopbackCanNode> LoopbackCanNetwork::attach(std::size_t capacity) {
  std::unique_ptr<LoopbackCanNode> node(new LoopbackCanNode(shared_from_this(), std::max<std::size_t>(capacity, 1)));
  std::lock_guard lock(mutex_);
  nodes_.push_back(node.get());
  return node;
}

void LoopbackCanNetwork::set_fate(std::function<WireFate(const hal::CanFrame&)> fate) {
  std::lock_guard lock(mutex_);
  fate_ = std::move(fate);
}

std::uint64_t LoopbackCanNetwork::frames() const {
  std::lock_guard lock(mutex_);
  return frames_;
}

LoopbackCanNode::LoopbackCanNode(std::shared_ptr<LoopbackCanNetwork> network, std::size_t capacity)
    : network_(std::move(network)), capacity_(capacity) {}

LoopbackCanNode::~LoopbackCanNode() {
  std::lock_guard lock(network_->mutex_);
  auto& nodes = network_->nodes_;
  nodes.erase(std::remove(nodes.begin(), nodes.end(), this), nodes.end());
}

void LoopbackCanNode::close() {
  std::lock_guard lock(network_->mutex_);
  closed_ = true;
  queue_.clear();
  arrived_.notify_all();
}

void LoopbackCanNode::set_filters(std::vector<hal::CanFilter> filters) {
  std::lock_guard lock(network_->mutex_);
  filters_ = std::move(filters);
  filtered_ = true;
}

std::uint64_t LoopbackCanNode::dropped() const {
  std::lock_guard lock(network_->mutex_);
  return dropped_;
}

void LoopbackCanNode::deliver(const hal::CanFrame& frame) {
  if (closed_) return;
  if (filtered_ && std::none_of(filters_.begin(), filters_.end(), [&](const hal::CanFilter& f) { return f.passes(frame); })) {
    return;
  }
  if (queue_.size() >= capacity_) {
    ++dropped_;
    return;
  }
  queue_.push_back(frame);
  arrived_.notify_all();
}

IoResult LoopbackCanNode::send(const hal::CanFrame& frame, hal::Micros) noexcept {
  if (!frame.valid() || frame.error) return IoResult{IoStatus::error, 0, EINVAL};
  try {
    std::lock_guard lock(network_->mutex_);
    if (closed_) return IoResult{IoStatus::closed, 0, ENODEV};
    ++network_->frames_;
    const WireFate fate = network_->fate_ ? network_->fate_(frame) : WireFate::deliver;
    if (fate == WireFate::drop) return IoResult{IoStatus::ok, 1, 0};  // the sender cannot tell
    const int copies = fate == WireFate::duplicate ? 2 : 1;
    for (int c = 0; c < copies; ++c) {
      for (LoopbackCanNode* n : network_->nodes_) {
        if (n != this) n->deliver(frame);
      }
    }
    return IoResult{IoStatus::ok, 1, 0};
  } catch (...) {
    return IoResult{IoStatus::error, 0, ENOMEM};
  }
}

IoResult LoopbackCanNode::receive(hal::CanFrame& frame, hal::Micros timeout_us) noexcept {
  std::unique_lock lock(network_->mutex_);
  const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(std::max<hal::Micros>(timeout_us, 0));
  while (queue_.empty() && !closed_) {
    if (arrived_.wait_until(lock, until) == std::cv_status::timeout && queue_.empty()) break;
  }
  if (closed_) return IoResult{IoStatus::closed, 0, ENODEV};
  if (queue_.empty()) return IoResult{IoStatus::timeout, 0, 0};
  frame = queue_.front();
  queue_.pop_front();
  return IoResult{IoStatus::ok, 1, 0};
}

}  // namespace fastnav::bridge
