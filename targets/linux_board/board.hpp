#pragma once
// The Linux board (targets/linux_board): what every Linux executable (linux_pc's fastnav,
// linux_arm's fastnav-arm) hands the tool, built from the backends hal/posix, hal/pioneer and
// hal/bridge. The targets choose their commands (app/cli's cli::Tool); the board is the same.
#include "fastnav/cli/platform.hpp"
#include "fastnav/hal/time.hpp"

namespace fastnav::linux_board {

/// The board's clock (CLOCK_MONOTONIC); one for the process.
const hal::Clock& clock();

/// The platform of the robot commands: the clock and sleep; robot links (`--robot`
/// serial:DEVICE[@BAUD], tcp:HOST:PORT, can:IFACE[:TXID:RXID], udpcan:LOCAL:PEER[:TXID:RXID])
/// to a Pioneer with the parameters the user chose; the robot table; the telemetry sinks of
/// `run --telemetry` (can:, udpcan:, tcp-listen:); whether stderr is a terminal. No simulator,
/// bridge or telemetry reader (see add_bridge_tools).
cli::Platform platform();

/// Adds the host bridge's tools to `platform`: `bridge` (a relay between two link endpoints,
/// with telemetry) and `telemetry` (the reader). In its own file: a target that does not offer
/// those commands does not link the relay.
void add_bridge_tools(cli::Platform& platform);

}  // namespace fastnav::linux_board
