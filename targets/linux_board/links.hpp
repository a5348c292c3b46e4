#pragma once
// The Linux board's pieces, shared by its files (not by the targets: they see board.hpp):
// the CAN links through ISO-TP (a robot over can:/udpcan:, a bridge endpoint), the bridge's
// telemetry output, and the Pioneer robot on any of the board's links.
#include <memory>
#include <string>

#include "fastnav/bridge/can_byte_stream.hpp"
#include "fastnav/bridge/endpoint.hpp"
#include "fastnav/bridge/relay.hpp"
#include "fastnav/bridge/telemetry_publisher.hpp"
#include "fastnav/cli/platform.hpp"
#include "fastnav/hal/can_bus.hpp"
#include "fastnav/hal/result.hpp"
#include "fastnav/hal/time.hpp"
#include "fastnav/posix/tcp_listener.hpp"

namespace fastnav::linux_board {

/// How long a TCP connection, a bridge's endpoint or a telemetry output may take to open.
inline constexpr hal::Micros kOpenTimeout = 3 * hal::kMicrosPerSecond;

/// Opens the CAN bus of a can: or udpcan: link endpoint, receiving only its RX id.
hal::Result<std::unique_ptr<hal::CanBus>> open_link_bus(const bridge::LinkEndpoint& e);
/// Whether `e` is a can: or udpcan: endpoint.
bool is_can_link(const bridge::LinkEndpoint& e);
/// Opens a CAN link endpoint as a byte stream (the bus inside), with its link counters.
bridge::StreamResult open_can_link(const bridge::LinkEndpoint& e, const hal::Clock& clock);

/// The next client of `listener` within `timeout_us`, or Failure::timed_out.
bridge::StreamResult next_client(posix::TcpListener& listener, hal::Micros timeout_us);

/// The bridge's telemetry output from its address (can:, udpcan:, tcp-listen:); `who` names
/// the program in the "listening" line. A malformed address is a Failure::bad_input.
hal::Result<bridge::TelemetryOutput> make_telemetry_output(const std::string& text, const char* who);

/// `--robot ADDRESS`: the Pioneer client over serial:, tcp:, can: or udpcan: (ISO-TP), with
/// the parameters `choice` names. Does not connect yet. A malformed address, model or
/// parameter file is a Failure::bad_input.
hal::Result<cli::RobotHandle> open_pioneer(const std::string& text, const cli::RobotChoice& choice,
                                           const hal::Clock& clock);

/// `run --telemetry`: the bridge's publisher as the controller's telemetry sink.
hal::Result<std::unique_ptr<hal::TelemetrySink>> open_telemetry_sink(const cli::TelemetrySinkRequest& r,
                                                                     const hal::Clock& clock);

}  // namespace fastnav::linux_board
