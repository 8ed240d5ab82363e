// Control injector loop (see injector.hpp).
#include "rotorsim/exec/injector.hpp"

#include "rotorsim/core/errors.hpp"
#include "rotorsim/exec/clock.hpp"
#include "rotorsim/exec/lcm_bridge.hpp"
#include "rotorsim/config/lcm_url.hpp"

#include <rotorsim_lcm/rotorsim_controls_t.hpp>
#include <rotorsim_lcm/rotorsim_state_t.hpp>

#include <lcm/lcm-cpp.hpp>

#include <fmt/format.h>

#include <cmath>

namespace rotorsim::exec {
namespace {
struct StateWatch {
  bool have = false;
  rotorsim_lcm::rotorsim_state_t first{};
  void on_state(const lcm::ReceiveBuffer*, const std::string&, const rotorsim_lcm::rotorsim_state_t* s) {
    if (!have) first = *s;
    have = true;
  }
};
}  // namespace

InjectorReport run_injector(const InjectorOptions& o, const std::atomic<bool>* stop) {
  if (const std::string p = config::lcm_url_problem(o.url); !p.empty())
    throw InputError(fmt::format("--lcm '{}': expected {}", o.url, p));
  if (!(o.rate_Hz > 0.0 && o.rate_Hz <= 10000.0))
    throw InputError(fmt::format("--rate-Hz: expected a rate in (0, 10000] Hz, got {:g}", o.rate_Hz));
  lcm::LCM lc(o.url);
  // good() can be true without a usable descriptor (tcpq:// to a closed port), and LCM's select() on -1 then
  // aborted the injector ("bit out of range 0 - FD_SETSIZE"); the bridge of `rotorsim run` checks the same.
  if (!lc.good() || lc.getFileno() < 0) {
    if (o.url.rfind("tcpq://", 0) == 0)
      throw LcmUnavailable(fmt::format("LCM URL '{}': expected to connect to an LCM tcpq server, got no connection (is "
                                       "the server running at that address?)", o.url));
    throw LcmUnavailable(fmt::format("LCM URL '{}': expected LCM to start, got a failure (most often no multicast "
                                     "route; enable loopback multicast with: {})", o.url, kMulticastRouteFix));
  }
  InjectorReport rep;
  rep.base = o.base;
  if (o.base_from_state) {
    StateWatch w;
    lcm::Subscription* sub = lc.subscribe(o.state_channel, &StateWatch::on_state, &w);
    MonotonicClock c;
    const std::int64_t until = c.now_ns() + static_cast<std::int64_t>(o.state_timeout_s * 1e9);
    while (!w.have && c.now_ns() < until && !(stop && stop->load())) lc.handleTimeout(50);
    lc.unsubscribe(sub);
    if (!w.have)
      throw InputError(fmt::format("channel {}: expected a rotorsim_state_t within {:g} s to read the trim controls "
                                   "from (is `rotorsim run` running on {}?), got none; or give --absolute/--base-pct",
                                   o.state_channel, o.state_timeout_s, o.url));
    rep.base = {w.first.controls_pct[0], w.first.controls_pct[1], w.first.controls_pct[2], w.first.controls_pct[3]};
  }
  const double duration = o.duration_s > 0.0 ? o.duration_s : schedule_end_s(o.schedule) + 1.0;
  const auto n = static_cast<std::int64_t>(std::floor(duration * o.rate_Hz)) + 1;
  MonotonicClock clock;
  const std::int64_t t0 = clock.now_ns();
  rotorsim_lcm::rotorsim_controls_t m{};
  m.source_id = o.source_id;
  m.apply_frame = -1;
  m.config_fingerprint = 0;
  for (std::int64_t k = 0; k < n && !(stop && stop->load()); ++k) {
    clock.sleep_until_ns(t0 + std::llround(static_cast<double>(k) * 1e9 / o.rate_Hz));
    const ControlInputs u = schedule_controls(o.schedule, rep.base, static_cast<double>(k) / o.rate_Hz);
    m.sequence = k;
    m.collective_pct = u.collective_pct;
    m.longitudinal_pct = u.longitudinal_pct;
    m.lateral_pct = u.lateral_pct;
    m.pedal_pct = u.pedal_pct;
    if (lc.publish(o.controls_channel, &m) == 0) ++rep.published;
  }
  return rep;
}

}  // namespace rotorsim::exec
