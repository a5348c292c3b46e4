// fastnav-firmware.elf: the navigation controller flashed on the board (mps2-an386 on QEMU; an
// STM32F4-class Cortex-M4F). The composition root of the firmware: the board's UART0 is the
// robot (the Pioneer protocol through the threadless client), UART1 the host link (map upload,
// start, goal, stop, status, telemetry), and the one navigator runs a control cycle per turn
// of the main loop in static storage sized for the paper room. With no host command it drives
// its compiled-in default, the paper room from R to D, once the robot answers.
// No semihosting: the image runs as on a board, and says everything over the host link.
#include <cstdint>
#include <optional>
#include <span>

#include "board.hpp"
#include "fastnav/firmware/host_link_service.hpp"
#include "fastnav/firmware/map_store.hpp"
#include "fastnav/firmware/navigator_control.hpp"
#include "fastnav/mcu/cortex_m/fault.hpp"
#include "fastnav/navigator/navigator.hpp"
#include "fastnav/navigator/storage.hpp"
#include "fastnav/pioneer/packet.hpp"
#include "fastnav/pioneer/ticked_base.hpp"
#include "firmware_sizes.hpp"
#include "paper_room.hpp"
#include "startup.hpp"

namespace {

using namespace fastnav;
using namespace fastnav::cortex_m;

/// The image's version in the hello reply: major * 256 + minor.
constexpr std::uint16_t kFirmwareVersion = 0x0001;
/// A connect attempt's span before it starts over (the robot may be switched on any time).
constexpr hal::Micros kConnectWindowUs = 30 * hal::kMicrosPerSecond;
/// The link's tick while no run goes (keep-alive, handshake): short, so the host link is served.
constexpr hal::Micros kIdleTickUs = 10 * hal::kMicrosPerMilli;

// Everything in .bss: the storage first, since it is most of the image's RAM.
FirmwareStorage storage;
firmware::GridMapStore<kFirmwareMapSide> map_store;
pioneer::Frame robot_stop;  ///< the Pioneer STOP the board writes as its last words

/// The objects that refer to the board's devices, built once the board has started.
struct Firmware {
  pioneer::TickedPioneerBase robot;
  nav::Navigator navigator;
  firmware::NavigatorControl control;
  firmware::HostLinkService host_link;

  explicit Firmware(Board& b) noexcept
      : robot(b.robot_uart(), b.clock()),
        navigator(robot, storage, b.clock()),
        control(navigator, robot, firmware_profile()),
        host_link(b.host_uart(), map_store, control, kFirmwareVersion) {}
};
std::optional<Firmware> firmware_objects;

/// The paper room's known map (no O1, O2) in its frame, and R.
core::GridFrame room_frame() noexcept {
  core::GridFrame f;
  f.resolution_m = kCellM;
  return f;
}
core::Pose2 room_start() noexcept {
  return core::Pose2{core::Vec2{kStartXM, kStartYM}, kStartHeadingRad};
}

}  // namespace

int fastnav_main() noexcept {
  (void)mcu::cortex_m::begin_boot();
  Board& b = board();
  if (b.start(kRobotBaud, kHostBaud) != BoardStart::ok) mcu::cortex_m::system_reset();
  robot_stop = pioneer::encode_command(pioneer::Command::stop);
  b.set_robot_last_words(std::span<const std::uint8_t>(robot_stop.bytes.data(), robot_stop.size));
  Firmware& fw = firmware_objects.emplace(b);
  (void)fw.host_link.load_map(view_of(kKnownRoom), room_frame(), room_start());
  // From here a loop that stops turning for kWatchdogTimeoutUs resets the board, and the
  // watchdog's warning first writes the STOP.
  (void)b.watchdog().start(kWatchdogTimeoutUs);
  fw.robot.begin_connect(kConnectWindowUs);
  bool default_run_pending = true;
  for (;;) {
    b.watchdog().kick();
    fw.host_link.poll(b.clock().now_us());
    if (fw.control.step()) continue;  // a cycle of the run (it waited for the robot's state)
    fw.robot.tick(kIdleTickUs);
    const pioneer::LinkPhase phase = fw.robot.phase();
    if (phase == pioneer::LinkPhase::disconnected || phase == pioneer::LinkPhase::refused) {
      fw.robot.begin_connect(kConnectWindowUs);
    } else if (phase == pioneer::LinkPhase::open && default_run_pending) {
      default_run_pending = false;
      if (fw.host_link.stats().commands == 0) (void)fw.host_link.start_run(core::Vec2{kGoalXM, kGoalYM});
    }
  }
}
