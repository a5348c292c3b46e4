#pragma once
// A robot base that hands every call to another one: the base class of decorators that watch
// or change one call (a tap that keeps the newest state, a test that alters what the sonars
// say) and pass the rest through unchanged. Each call is the wrapped base's, plus O(1).
#include "fastnav/hal/robot_base.hpp"

namespace fastnav::hal {

class ForwardingBase : public RobotBase {
 public:
  explicit ForwardingBase(RobotBase& base) noexcept : base_(base) {}
  BaseStatus connect(Micros timeout_us) override { return base_.connect(timeout_us); }
  BaseStatus enable_motors(bool on) override { return base_.enable_motors(on); }
  BaseStatus set_velocity(float v_mps, float w_radps) override { return base_.set_velocity(v_mps, w_radps); }
  BaseStatus stop() override { return base_.stop(); }
  BaseStatus emergency_stop() override { return base_.emergency_stop(); }
  BaseStatus poll(RobotState& state, Micros wait_us) override { return base_.poll(state, wait_us); }
  RobotIdentity identity() const override { return base_.identity(); }
  core::RobotDescription description() const override { return base_.description(); }
  void disconnect() override { base_.disconnect(); }

 protected:
  RobotBase& base() noexcept { return base_; }

 private:
  RobotBase& base_;
};

}  // namespace fastnav::hal
