#include "robot_sim_process.hpp"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <poll.h>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

namespace fastnav::test {

RobotSimProcess::RobotSimProcess(const std::string& exe, const std::vector<std::string>& args) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  std::vector<std::string> argv_text{exe};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid_ == 0) {
    ::dup2(fds[1], STDOUT_FILENO);
    ::close(fds[0]);
    ::close(fds[1]);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  ::close(fds[1]);
  out_fd_ = fds[0];
  // The first line, within 10 s.
  for (int waited_ms = 0; waited_ms < 10000;) {
    pollfd p{out_fd_, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) {
      waited_ms += 100;
      continue;
    }
    char c = 0;
    if (::read(out_fd_, &c, 1) != 1) break;
    if (c == '\n') return;
    line_ += c;
  }
  kill();
  throw std::runtime_error(exe + " printed no start line (got '" + line_ + "')");
}

RobotSimProcess::~RobotSimProcess() {
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
  if (out_fd_ >= 0) ::close(out_fd_);
}

unsigned RobotSimProcess::port() const {
  const std::string::size_type colon = line_.rfind(':');
  if (line_.find("listening on tcp") == std::string::npos || colon == std::string::npos) return 0;
  return static_cast<unsigned>(std::stoul(line_.substr(colon + 1)));
}

void RobotSimProcess::kill() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGKILL);
  int status = 0;
  ::waitpid(pid_, &status, 0);
  pid_ = -1;
}

}  // namespace fastnav::test
