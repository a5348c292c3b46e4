#pragma once
// fastnav-robot-sim run as a child process, as a user runs it: started with its options,
// its "listening"/"serving" line awaited, killed like a crashed robot or stopped with SIGTERM.
// Test support only.
#include <string>
#include <vector>
#include <sys/types.h>

namespace fastnav::test {

class RobotSimProcess {
 public:
  /// Starts `exe args...` and waits up to 10 s for its first stdout line; `line()` holds it.
  /// Throws std::runtime_error when it does not start (a test failure, with the reason).
  RobotSimProcess(const std::string& exe, const std::vector<std::string>& args);
  ~RobotSimProcess();
  RobotSimProcess(const RobotSimProcess&) = delete;
  RobotSimProcess& operator=(const RobotSimProcess&) = delete;

  const std::string& line() const { return line_; }
  /// The TCP port of a "listening on tcp HOST:PORT" line (0 if not one).
  unsigned port() const;
  /// SIGKILL and wait: the robot is gone at once, with no goodbye on the link.
  void kill();

 private:
  pid_t pid_ = -1;
  int out_fd_ = -1;
  std::string line_;
};

}  // namespace fastnav::test
