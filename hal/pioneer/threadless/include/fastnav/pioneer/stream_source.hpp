#pragma once
// Where the ticked robot base gets the stream it (re)connects on: a board hands it its one
// UART again, a host opens a new TCP connection or reopens a serial device. A small interface,
// not a std::function, so the firmware's source is a plain object with no heap.
#include "fastnav/hal/byte_stream.hpp"

namespace fastnav::pioneer {

class StreamSource {
 public:
  virtual ~StreamSource() = default;
  /// A stream to handshake on, or null when none can be had now (the base asks again after
  /// its retry interval; acquire_error() says why). The stream stays the source's and must
  /// stay valid until release(). May block as long as opening the transport takes.
  virtual hal::ByteStream* acquire() noexcept = 0;
  /// The base is done with the stream acquire() gave (a link fault, disconnect()): it never
  /// touches it again. The source may close it.
  virtual void release(hal::ByteStream& stream) noexcept = 0;
  /// Why the last acquire() gave no stream; valid until the next acquire().
  virtual const char* acquire_error() const noexcept { return "no link could be opened"; }
};

/// The source of a link that is never reopened (a board's UART): the same stream every time,
/// so a reconnect is a new handshake on it.
class SameStream final : public StreamSource {
 public:
  explicit SameStream(hal::ByteStream& stream) noexcept : stream_(stream) {}
  /// O(1), allocates nothing.
  hal::ByteStream* acquire() noexcept override { return &stream_; }
  /// O(1): the stream stays open.
  void release(hal::ByteStream&) noexcept override {}

 private:
  hal::ByteStream& stream_;
};

}  // namespace fastnav::pioneer
