#include "netpbm_glue.hpp"

#include <cstdio>

extern "C" {
#include <netpbm/pm.h>
}

namespace fastnav::maps::detail {
namespace {

std::mutex netpbm_mutex;
char netpbm_message[256] = {};

void on_netpbm_error(const char* message) { std::snprintf(netpbm_message, sizeof netpbm_message, "%s", message); }
void on_netpbm_message(const char* /*message*/) {}

}  // namespace

std::unique_lock<std::mutex> lock_netpbm() {
  std::unique_lock<std::mutex> lock(netpbm_mutex);
  static bool initialised = false;
  if (!initialised) {
    pm_init("fastnav", 0);
    pm_setusererrormsgfn(on_netpbm_error);
    pm_setusermessagefn(on_netpbm_message);
    initialised = true;
  }
  netpbm_message[0] = '\0';
  return lock;
}

std::string netpbm_error() {
  return netpbm_message[0] != '\0' ? std::string{"libnetpbm: "} + netpbm_message : std::string{"libnetpbm failed"};
}

}  // namespace fastnav::maps::detail
