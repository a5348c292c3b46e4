#pragma once
// Two hal::ByteStream ends joined in memory, thread-safe, on the wall clock; either end can
// be closed (the other then reads closed). Test support only.
#include <chrono>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>

#include "fastnav/hal/byte_stream.hpp"

namespace fastnav::test {

class MemoryPipe {
  struct Shared {
    std::mutex m;
    std::condition_variable cv;
    std::deque<std::uint8_t> to[2];
    bool closed = false;
  };

 public:
  class End final : public hal::ByteStream {
   public:
    End(std::shared_ptr<Shared> s, int side) : s_(std::move(s)), side_(side) {}
    ~End() override { close(); }
    hal::IoResult read(std::span<std::uint8_t> b, hal::Micros timeout_us) noexcept override {
      std::unique_lock lock(s_->m);
      auto& in = s_->to[side_];
      s_->cv.wait_for(lock, std::chrono::microseconds(timeout_us), [&] { return !in.empty() || s_->closed; });
      if (!in.empty()) {
        std::size_t n = 0;
        while (n < b.size() && !in.empty()) {
          b[n++] = in.front();
          in.pop_front();
        }
        return {hal::IoStatus::ok, n, 0};
      }
      return {s_->closed ? hal::IoStatus::closed : hal::IoStatus::timeout, 0, 0};
    }
    hal::IoResult write(std::span<const std::uint8_t> d, hal::Micros) noexcept override {
      std::lock_guard lock(s_->m);
      if (s_->closed) return {hal::IoStatus::closed, 0, 0};
      s_->to[1 - side_].insert(s_->to[1 - side_].end(), d.begin(), d.end());
      s_->cv.notify_all();
      return {hal::IoStatus::ok, d.size(), 0};
    }
    void close() {
      std::lock_guard lock(s_->m);
      s_->closed = true;
      s_->cv.notify_all();
    }

   private:
    std::shared_ptr<Shared> s_;
    int side_;
  };

  MemoryPipe() : s_(std::make_shared<Shared>()) {}
  std::unique_ptr<End> end(int side) { return std::make_unique<End>(s_, side); }

 private:
  std::shared_ptr<Shared> s_;
};

}  // namespace fastnav::test
