#pragma once
// The pieces TCP client and listener share: name resolution and per-socket options.
#include <netdb.h>

#include <cstdint>
#include <memory>
#include <string>

namespace fastnav::posix::detail {

struct AddrInfoDeleter {
  void operator()(addrinfo* list) const noexcept { ::freeaddrinfo(list); }
};
using AddrInfoList = std::unique_ptr<addrinfo, AddrInfoDeleter>;

/// Resolves `host` (empty: the wildcard address, for `passive` use) and a numeric port for
/// TCP. Returns 0 and fills `out`, or a getaddrinfo code for resolve_error_text.
int resolve_tcp(const std::string& host, std::uint16_t port, bool passive, AddrInfoList& out);

/// The reason a resolve_tcp code stands for ("Name or service not known").
std::string resolve_error_text(int code);

/// "HOST:PORT", with an IPv6 literal in brackets.
std::string host_port_text(const std::string& host, std::uint16_t port);

/// Turns Nagle off: Pioneer packets are small and must leave at once.
void set_no_delay(int fd) noexcept;

}  // namespace fastnav::posix::detail
