// CAN links through ISO-TP: the bus of a can: (SocketCAN) or udpcan: (the UDP stand-in for
// vcan) endpoint, and the byte stream over it (hal/bridge's segmentation).
#include <variant>
#include <vector>

#include "fastnav/posix/socketcan.hpp"
#include "fastnav/posix/udp_can_bus.hpp"
#include "links.hpp"

namespace fastnav::linux_board {
namespace {

bridge::CanStreamOptions can_stream_options(std::uint32_t tx, std::uint32_t rx, bool extended) {
  bridge::CanStreamOptions o;
  o.tx_id = tx;
  o.rx_id = rx;
  o.extended = extended;
  o.isotp.block_size = 16;
  return o;
}

bridge::LinkStats link_stats(const bridge::CanByteStream& s) {
  const bridge::CanStreamStats st = s.stats();
  bridge::LinkStats l;
  l.frames_in = st.rx.frames;
  l.frames_out = st.tx.frames;
  l.messages_in = st.rx.messages;
  l.messages_out = st.tx.messages;
  l.dropped_messages = st.rx.dropped();
  l.duplicates = st.rx.duplicates;
  l.errors = st.bus_errors + st.failed_writes;
  l.error_frames = st.error_frames;
  return l;
}

}  // namespace

/// Opens the CAN bus of a can: or udpcan: link endpoint, receiving only its RX id.
hal::Result<std::unique_ptr<hal::CanBus>> open_link_bus(const bridge::LinkEndpoint& e) {
  using R = hal::Result<std::unique_ptr<hal::CanBus>>;
  if (const auto* c = std::get_if<bridge::CanEndpoint>(&e)) {
    posix::SocketCanOptions o;
    o.filters = std::vector<hal::CanFilter>{hal::CanFilter::exact(c->rx_id, c->extended)};
    o.error_classes = posix::kAllCanErrors;
    auto bus = posix::SocketCanBus::open(c->interface, o);
    if (!bus) return R::failure(bus.error);
    return R::success(std::move(*bus.value));
  }
  const auto& u = std::get<bridge::UdpCanEndpoint>(e);
  auto bus = posix::UdpCanBus::open(u.local_port, u.peer_port, std::vector<hal::CanFilter>{hal::CanFilter::exact(u.rx_id, u.extended)});
  if (!bus) return R::failure(bus.error);
  return R::success(std::move(*bus.value));
}

bool is_can_link(const bridge::LinkEndpoint& e) {
  return std::holds_alternative<bridge::CanEndpoint>(e) || std::holds_alternative<bridge::UdpCanEndpoint>(e);
}

/// Opens a CAN link endpoint as a byte stream (the bus inside).
bridge::StreamResult open_can_link(const bridge::LinkEndpoint& e, const hal::Clock& clock) {
  auto bus = open_link_bus(e);
  if (!bus) return bridge::StreamResult::failure(bus.error, bus.kind);
  bridge::CanStreamOptions o;
  if (const auto* c = std::get_if<bridge::CanEndpoint>(&e)) o = can_stream_options(c->tx_id, c->rx_id, c->extended);
  if (const auto* u = std::get_if<bridge::UdpCanEndpoint>(&e)) o = can_stream_options(u->tx_id, u->rx_id, u->extended);
  auto stream = std::make_unique<bridge::CanByteStream>(std::move(*bus.value), clock, o);
  const bridge::CanByteStream* raw = stream.get();
  return bridge::StreamResult::success({std::move(stream), [raw] { return link_stats(*raw); }});
}

}  // namespace fastnav::linux_board
