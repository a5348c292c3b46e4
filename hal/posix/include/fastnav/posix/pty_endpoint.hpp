#pragma once
// The robot side of a pseudo-terminal, for the robot emulator's `--pty LINK`: the app opens
// LINK with open_serial exactly as it opens a USB serial adapter, and cannot tell.
#include <memory>
#include <string>

#include "fastnav/posix/fd_stream.hpp"
#include "fastnav/hal/result.hpp"

namespace fastnav::posix {

class PtyEndpoint final : public FdStream {
 public:
  /// Creates a pty pair, puts the slave in raw 8N1 mode and, unless `link` is empty, makes
  /// `link` a symlink to the slave (an existing symlink is replaced; any other file is left
  /// alone and refused). Never blocks. Errors: "pty LINK: REASON".
  static hal::Result<std::unique_ptr<PtyEndpoint>> open(const std::string& link) noexcept;

  /// Takes ownership of a non-blocking master and an open slave descriptor (use open). Never
  /// blocks.
  PtyEndpoint(int master_fd, int slave_fd, std::string slave_path, std::string link) noexcept;
  /// Closes both ends (a client's serial port then reads closed) and removes the symlink if
  /// it still points at this pty. Never blocks.
  ~PtyEndpoint() override;

  /// Drops bytes the client sent that were not read yet (tcflush TCIFLUSH). Never blocks.
  void discard_input() noexcept override;

  /// The slave device, e.g. "/dev/pts/7". O(1).
  const std::string& slave_path() const noexcept { return slave_path_; }
  /// The symlink made to the slave; empty if none. O(1).
  const std::string& link_path() const noexcept { return link_; }

 private:
  // Held open so the master never sees a hang-up (EIO) while no client has the slave open:
  // like a serial line, it then just stays silent. Bytes written meanwhile queue in the
  // slave (the kernel holds tens of KiB) until a client's open_serial flushes them.
  int slave_fd_ = -1;
  std::string slave_path_;
  std::string link_;
};

}  // namespace fastnav::posix
