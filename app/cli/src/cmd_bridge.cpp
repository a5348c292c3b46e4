// fastnav bridge: relays a robot link between two endpoints (serial, TCP connect or listen,
// a pty, CAN through ISO-TP), like the paper's serial-to-WiFi box, with counters and a
// telemetry channel; fastnav telemetry: reads that channel. The endpoints and the relay are
// built by the composition root (Platform::open_bridge / open_telemetry); this file is the
// command: options, the run loop, signals, what is printed, exit codes.
#include <nlohmann/json.hpp>

#include <csignal>
#include <cstdio>
#include <string>

#include "commands.hpp"

namespace fastnav::cli {
namespace {

volatile std::sig_atomic_t g_stop = 0;
volatile std::sig_atomic_t g_report = 0;
extern "C" void on_stop_signal(int) { g_stop = 1; }
extern "C" void on_report_signal(int) { g_report = 1; }

/// SIGINT/SIGTERM end the loop cleanly; SIGHUP/SIGUSR1 ask for the counters (the bridge
/// only: `report_signals`); SIGPIPE is ignored (a vanished TCP peer is a value).
class StopSignals {
 public:
  explicit StopSignals(bool report_signals = false) : report_(report_signals) {
    g_stop = 0;
    g_report = 0;
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
    if (report_) {
      struct sigaction report {};
      report.sa_handler = on_report_signal;
      sigemptyset(&report.sa_mask);
      sigaction(SIGHUP, &report, &old_hup_);
      sigaction(SIGUSR1, &report, &old_usr1_);
    }
    old_pipe_ = std::signal(SIGPIPE, SIG_IGN);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
    if (report_) {
      sigaction(SIGHUP, &old_hup_, nullptr);
      sigaction(SIGUSR1, &old_usr1_, nullptr);
    }
    std::signal(SIGPIPE, old_pipe_);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  bool stopped() const { return g_stop != 0; }
  /// True once per SIGHUP/SIGUSR1 received.
  bool report_asked() const {
    if (g_report == 0) return false;
    g_report = 0;
    return true;
  }

 private:
  bool report_ = false;
  struct sigaction old_int_ {}, old_term_ {}, old_hup_ {}, old_usr1_ {};
  void (*old_pipe_)(int) = SIG_DFL;
};

nlohmann::json to_json(const BridgeDirection& d) {
  return {{"bytes", d.bytes}, {"chunks", d.chunks}, {"drops", d.drops}, {"errors", d.errors}};
}

nlohmann::json to_json(const BridgeEndpointStatus& e) {
  nlohmann::json j{{"address", e.address},         {"up", e.up},
                   {"state", e.state},
                   {"opens", e.opens},             {"closes", e.closes},
                   {"open_failures", e.open_failures}, {"frames_in", e.frames_in},
                   {"frames_out", e.frames_out},   {"messages_in", e.messages_in},
                   {"messages_out", e.messages_out}, {"dropped_messages", e.dropped_messages},
                   {"duplicates", e.duplicates},   {"link_errors", e.link_errors},
                   {"error_frames", e.error_frames}};
  if (!e.last_error.empty()) j["last_error"] = e.last_error;
  return j;
}

nlohmann::json to_json(const BridgeStatus& s, double seconds, bool final_report) {
  nlohmann::json j{{"seconds", seconds},
                   {"final", final_report},
                   {"running", s.running},
                   {"a_to_b", to_json(s.a_to_b)},
                   {"b_to_a", to_json(s.b_to_a)},
                   {"a", to_json(s.a)},
                   {"b", to_json(s.b)},
                   {"telemetry_records", s.telemetry_records},
                   {"telemetry_errors", s.telemetry_errors},
                   {"sips_seen", s.sips_seen}};
  if (!s.failure.empty()) j["failure"] = s.failure;
  return j;
}

void print_text(std::FILE* out, const BridgeStatus& s, double seconds, const char* what) {
  const auto side = [&](const char* name, const BridgeEndpointStatus& e) {
    std::fprintf(out, "  %s %s: %s, opened %llu, closed %llu, failed opens %llu", name, e.address.c_str(),
                 e.state.empty() ? (e.up ? "up" : "down") : e.state.c_str(), static_cast<unsigned long long>(e.opens),
                 static_cast<unsigned long long>(e.closes), static_cast<unsigned long long>(e.open_failures));
    if (e.frames_in + e.frames_out > 0) {
      std::fprintf(out, "; CAN frames in %llu out %llu, messages in %llu out %llu, dropped %llu, duplicates %llu, "
                        "link errors %llu, error frames %llu",
                   static_cast<unsigned long long>(e.frames_in), static_cast<unsigned long long>(e.frames_out),
                   static_cast<unsigned long long>(e.messages_in), static_cast<unsigned long long>(e.messages_out),
                   static_cast<unsigned long long>(e.dropped_messages), static_cast<unsigned long long>(e.duplicates),
                   static_cast<unsigned long long>(e.link_errors), static_cast<unsigned long long>(e.error_frames));
    }
    if (!e.last_error.empty()) std::fprintf(out, "; last error: %s", e.last_error.c_str());
    std::fprintf(out, "\n");
  };
  const auto dir = [&](const char* name, const BridgeDirection& d) {
    std::fprintf(out, "  %s: %llu bytes in %llu chunks, %llu dropped, %llu errors\n", name,
                 static_cast<unsigned long long>(d.bytes), static_cast<unsigned long long>(d.chunks),
                 static_cast<unsigned long long>(d.drops), static_cast<unsigned long long>(d.errors));
  };
  std::fprintf(out, "fastnav bridge: %s after %.1f s\n", what, seconds);
  dir("a -> b", s.a_to_b);
  dir("b -> a", s.b_to_a);
  side("a", s.a);
  side("b", s.b);
  if (s.telemetry_records + s.telemetry_errors > 0 || s.sips_seen > 0) {
    std::fprintf(out, "  telemetry: %llu records sent, %llu not sent, %llu SIPs seen\n",
                 static_cast<unsigned long long>(s.telemetry_records),
                 static_cast<unsigned long long>(s.telemetry_errors), static_cast<unsigned long long>(s.sips_seen));
  }
  if (!s.failure.empty()) std::fprintf(out, "  failure: %s\n", s.failure.c_str());
  std::fflush(out);
}

}  // namespace

int bridge_command(const BridgeArgs& args, const Platform& p) {
  if (!p.open_bridge) {
    std::fprintf(stderr, "fastnav bridge: not available on this platform\n");
    return 1;
  }
  StopSignals signals(true);
  BridgeRequest request;
  request.a = args.a;
  request.b = args.b;
  request.telemetry = args.telemetry;
  request.telemetry_hz = args.telemetry_hz;
  request.exit_on_loss = args.exit_on_loss;
  auto opened = p.open_bridge(request);
  if (!opened) {
    std::fprintf(stderr, "fastnav bridge: %s\n", opened.error.c_str());
    return exit_status(opened.kind);
  }
  BridgeSession& session = **opened.value;
  // The line scripts wait for before they connect to a listening endpoint.
  std::fprintf(stderr, "fastnav bridge: relaying %s <-> %s%s%s\n", args.a.c_str(), args.b.c_str(),
               args.telemetry.empty() ? "" : ", telemetry on ", args.telemetry.c_str());
  std::fflush(stderr);

  const hal::Micros start = p.clock->now_us();
  hal::Micros next_report = start + static_cast<hal::Micros>(args.interval_s * 1e6);
  const hal::Micros end = args.seconds > 0 ? start + static_cast<hal::Micros>(args.seconds * 1e6) : -1;
  BridgeStatus s;
  for (;;) {
    s = session.status();
    const hal::Micros now = p.clock->now_us();
    const double elapsed = static_cast<double>(now - start) / 1e6;
    if (!s.running || signals.stopped() || (end >= 0 && now >= end)) break;
    const bool asked = signals.report_asked();  // SIGHUP or SIGUSR1: the counters now
    if (asked || (args.interval_s > 0 && now >= next_report)) {
      if (!asked) next_report = now + static_cast<hal::Micros>(args.interval_s * 1e6);
      if (args.json) {
        std::printf("%s\n", to_json(s, elapsed, false).dump().c_str());
        std::fflush(stdout);
      } else {
        print_text(stderr, s, elapsed, "running");
      }
    }
    p.sleep(50 * hal::kMicrosPerMilli);
  }
  const bool failed = !s.running && !s.failure.empty();
  session.stop();
  s = session.status();
  if (failed && s.failure.empty()) s.failure = "stopped";
  const double elapsed = static_cast<double>(p.clock->now_us() - start) / 1e6;
  if (args.json) {
    std::printf("%s\n", to_json(s, elapsed, true).dump().c_str());
  } else {
    print_text(stdout, s, elapsed, failed ? "failed" : "stopped");
  }
  std::fflush(stdout);
  if (failed) std::fprintf(stderr, "fastnav bridge: %s\n", s.failure.c_str());
  return failed ? 1 : 0;
}

int telemetry_command(const TelemetryArgs& args, const Platform& p) {
  if (!p.open_telemetry) {
    std::fprintf(stderr, "fastnav telemetry: not available on this platform\n");
    return 1;
  }
  StopSignals signals;
  auto opened = p.open_telemetry(args.from);
  if (!opened) {
    std::fprintf(stderr, "fastnav telemetry: %s\n", opened.error.c_str());
    return exit_status(opened.kind);
  }
  TelemetrySource& source = **opened.value;
  const hal::Micros start = p.clock->now_us();
  const hal::Micros end = args.seconds > 0 ? start + static_cast<hal::Micros>(args.seconds * 1e6) : -1;
  std::uint64_t records = 0;
  TelemetrySample t;
  while (!signals.stopped() && (args.count == 0 || records < args.count)) {
    const hal::Micros now = p.clock->now_us();
    if (end >= 0 && now >= end) break;
    const hal::Micros wait = end >= 0 ? std::min<hal::Micros>(end - now, 200 * hal::kMicrosPerMilli) : 200 * hal::kMicrosPerMilli;
    const hal::IoStatus st = source.read(t, wait);
    if (st == hal::IoStatus::timeout) continue;
    if (st != hal::IoStatus::ok) {
      std::fprintf(stderr, "fastnav telemetry: %s: %s\n", args.from.c_str(), source.error().c_str());
      return 1;
    }
    ++records;
    if (args.json) {
      nlohmann::json j{{"sequence", t.sequence}, {"x_m", t.x_m}, {"y_m", t.y_m}, {"heading_rad", t.heading_rad},
                       {"v_mps", t.v_mps}, {"w_radps", t.w_radps}, {"battery_v", t.battery_v},
                       {"motors", t.motors}, {"emergency_stop", t.emergency_stop}, {"left_stall", t.left_stall},
                       {"right_stall", t.right_stall}, {"moving", t.moving}, {"link_up", t.link_up},
                       {"bumped", t.bumped}, {"sip_age_s", t.sip_age_s}, {"state", t.state}};
      if (t.has_goal) {
        j["goal"] = {t.goal_x_m, t.goal_y_m};
      } else {
        j["goal"] = nullptr;
      }
      std::printf("%s\n", j.dump().c_str());
    } else {
      std::printf("#%u pose %.3f %.3f %.1f deg  v %.3f m/s w %.3f rad/s  %s%s%s%s state %s goal ", t.sequence, t.x_m, t.y_m,
                  t.heading_rad * 57.29577951308232, t.v_mps, t.w_radps, t.link_up ? "link up" : "link down",
                  t.motors ? ", motors on" : "", t.left_stall || t.right_stall ? ", stalled" : "",
                  t.emergency_stop ? ", E-stop" : "", t.state.c_str());
      if (t.has_goal) {
        std::printf("%.3f %.3f\n", t.goal_x_m, t.goal_y_m);
      } else {
        std::printf("none\n");
      }
    }
    std::fflush(stdout);
  }
  if (records == 0) {
    std::fprintf(stderr, "fastnav telemetry: %s: no record received\n", args.from.c_str());
    return 1;
  }
  return 0;
}

}  // namespace fastnav::cli
