// `rotorsim run`: flies the model the configuration names (executive.model: bo105 = the aircraft, trimmed
// first at --speed-kt; or the executive's demonstration models) at a fixed frame in realtime, scaled or
// fast mode, with LCM state out / controls in, scenario files, input recording and exact replay.
#include "aircraft_cli.hpp"
#include "command_registry.hpp"
#include "option_validators.hpp"

#include "rotorsim/config/config_node.hpp"
#include "rotorsim/config/executive_config.hpp"
#include "rotorsim/config/lcm_url.hpp"
#include "rotorsim/config/text_file.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/exec/run_session.hpp"
#include "rotorsim/flight/configured_aircraft.hpp"

#include <fmt/format.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <memory>
#include <optional>
#include <string>

namespace rotorsim::cli {
namespace {

std::atomic<exec::Executive*> g_running{nullptr};
std::atomic<bool> g_hold{false};
volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_stop_signal(int sig) {
  g_signal = sig;
  if (exec::Executive* e = g_running.load()) e->request_stop();  // lock-free atomic store
}
extern "C" void on_hold_signal(int) {
  const bool h = !g_hold.load();
  g_hold.store(h);
  if (exec::Executive* e = g_running.load()) e->set_hold(h);
}

struct RunArgs {
  std::string config;
  double duration_s = 0.0;
  std::string mode = "realtime";
  double rate = 1.0;
  std::string lcm;
  std::string scenario, record, replay, out;
  int rt_priority = 0;
  bool lock_memory = false;
  double speed_kt = 0.0;
  std::string divergence_dump;
  bool allow_long = false;
};

// Longest simulated run accepted without --allow-long (24 h; the 600 s limit of fly is for offline studies, a lab
// session runs for hours), and with it (about 3 years; the frame count stays far inside int64).
constexpr double kMaxRunS = 86400.0, kMaxLongRunS = 1e8;

// The scenario's length (duration_s, else its last event) is checked before the model is built and trimmed; the
// rest of the file is checked by exec::load_scenario, which reads it again once the trim is known.
void check_scenario_length(const std::string& path, bool allow_long) {
  const config::ConfigNode root = config::ConfigNode::load_file(path);
  const auto s = root.optional_child("scenario");
  if (!s || !s->is_map()) return;  // load_scenario says what is wrong
  const double limit = allow_long ? kMaxLongRunS : kMaxRunS;
  const std::string what = fmt::format("at most {:g} s{}", limit, allow_long ? "" : " (24 h; --allow-long for up to 1e8 s)");
  if (s->has("duration_s") && s->child("duration_s").is_scalar()) {
    const double d = s->number("duration_s", config::Range::positive());
    if (d > limit) s->fail_at("duration_s", what, fmt::format("{:g} s", d));
  }
  const auto events = s->optional_child("events");
  if (!events || !events->is_sequence()) return;
  for (std::size_t i = 0; i < events->size(); ++i) {
    const config::ConfigNode e = events->at(i);
    if (!e.is_map() || !e.has("time_s")) continue;
    const double t = e.number("time_s", config::Range::non_negative());
    if (t > limit) e.fail_at("time_s", what, fmt::format("{:g} s", t));
  }
}

const CommandRegistration kRun{"run", 40, [](CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  auto sw = std::make_shared<AircraftSwitchArgs>();
  auto* run = app.add_subcommand(
      "run",
      "Fly the model the config names at a fixed frame (realtime, scaled or fast; LCM state out / controls in, % of\n"
      "travel). executive.model: bo105 (the default) builds the aircraft of the file with the model switches below,\n"
      "trims it in level flight at --speed-kt and flies it from that trim: the trim's controls hold until\n"
      "rotorsim-inject, a --scenario (absolute % or % added to the trim) or a --replay changes them.\n"
      "demo_rigid_body | demo_spring_mass fly the executive's DEMONSTRATION test models instead.\n"
      "Ctrl-C / SIGTERM stop the run (records are flushed); SIGUSR1 toggles hold (simulated time frozen).\n"
      "A diverged model (non-finite state) stops the run with exit code 3 and a dump of its state and last inputs.");
  run->add_option("--config", a->config, "Aircraft YAML file (its executive: section sets frame, rates, LCM)")->required();
  auto* dur = run->add_option("--duration", a->duration_s,
                              "Simulated time to run, s, (0, 86400] (24 h; --allow-long: up to 1e8) (default: the replay's "
                              "or scenario's length, else until Ctrl-C)")
      ->check(finite_in({0.0, kMaxLongRunS, true, false}, "s"));
  run->add_flag("--allow-long", a->allow_long, "Accept a --duration, a scenario or a --replay longer than 86400 s (24 h simulated)");
  run->add_option("--mode", a->mode, "Pacing: realtime (wall clock), scaled (--rate x real time) or fast (no pacing)")
      ->check(CLI::IsMember({"realtime", "scaled", "fast"}));
  auto* rate = run->add_option("--rate", a->rate, "Scaled mode: simulated seconds per wall-clock second (dimensionless), (0, 1000]")
      ->check(finite_in({0.0, 1000.0, true, false}));
  auto* lcm = run->add_option("--lcm", a->lcm,
                              "LCM URL (e.g. udpm://239.255.76.67:7667?ttl=0, memq://) or 'none'; default: executive.lcm_url")
      ->check(CLI::Validator(
          [](std::string& url) -> std::string {
            const std::string p = url == "none" ? std::string() : config::lcm_url_problem(url);
            return p.empty() ? p : fmt::format("expected {} (in '{}')", p, url);
          },
          "URL"));
  run->add_option("--scenario", a->scenario, "Scenario YAML of timed control events (times in s, controls in %)");
  run->add_option("--record", a->record, "Write the applied-input log (frame-stamped, exact) to this file");
  run->add_option("--replay", a->replay,
                  "Replay an applied-input log (--record file or lcm-logger file); live LCM controls are ignored");
  run->add_option("--out", a->out, "Write the trajectory CSV (SI units, rad, % of travel) at executive.trajectory_rate_Hz");
  run->add_option("--rt-priority", a->rt_priority, "SCHED_FIFO priority 1..99 of the frame thread (warns if not permitted)")
      ->check(whole_in(1, 99));
  run->add_flag("--lock-memory", a->lock_memory, "mlockall the process memory (warns if not permitted)");
  auto* speed = run->add_option("--speed-kt", a->speed_kt,
                                fmt::format("executive.model bo105: trim airspeed, kt (level flight, still air), 0 (hover, "
                                            "the default) to {:g}", flight::kMaxRunSpeedKt))
      ->check(finite_in({0.0, flight::kMaxRunSpeedKt}, "kt"));
  run->add_option("--divergence-dump", a->divergence_dump,
                  "Where a divergence writes the state and the last inputs (default: <--out>.divergence.txt, else "
                  "rotorsim-divergence.txt in the working directory)");
  add_aircraft_switches(run, sw);
  run->callback([a, sw, dur, rate, lcm, speed] {
    exec::RunOptions o;
    o.config_path = a->config;
    if (dur->count()) {
      if (a->duration_s > kMaxRunS && !a->allow_long)
        throw InputError(fmt::format("rotorsim run: --duration: expected at most {:g} s (24 h simulated; --allow-long for "
                                     "up to {:g} s), got {:g}", kMaxRunS, kMaxLongRunS, a->duration_s));
      o.duration_s = a->duration_s;
    }
    if (!a->scenario.empty() && a->replay.empty()) check_scenario_length(a->scenario, a->allow_long);
    // Input files are checked before the model is built and trimmed (a directory, a missing file).
    if (!a->replay.empty())
      if (const std::string p = config::input_file_problem(a->replay); !p.empty())
        throw InputError(fmt::format("rotorsim run: --replay: {}: {}", a->replay, p));
    o.mode = a->mode == "fast" ? exec::PacingMode::Fast
             : a->mode == "scaled" ? exec::PacingMode::Scaled : exec::PacingMode::Realtime;
    if (rate->count() && o.mode != exec::PacingMode::Scaled)
      throw InputError(fmt::format("--rate: expected together with --mode scaled, got --mode {}", a->mode));
    if (o.mode == exec::PacingMode::Scaled && !rate->count())
      throw InputError("--mode scaled: expected --rate K (simulated seconds per wall second), got none");
    o.rate = a->rate;
    if (lcm->count()) {
      if (a->lcm == "none") o.lcm_none = true;
      else o.lcm_url = a->lcm;
    }
    o.scenario_path = a->scenario;
    o.record_path = a->record;
    o.replay_path = a->replay;
    o.max_replay_s = a->allow_long ? kMaxLongRunS : kMaxRunS;
    o.out_path = a->out;
    o.rt_priority = a->rt_priority;
    o.lock_memory = a->lock_memory;
    o.divergence_dump_path = a->divergence_dump;
    flight::AircraftRunSettings fs;
    fs.switches = sw->switches();
    if (speed->count()) {
      if (!std::isfinite(a->speed_kt)) throw InputError(fmt::format("--speed-kt: expected a finite airspeed in kt, got {}", a->speed_kt));
      fs.speed_kt = a->speed_kt;
    }
    o.aircraft_factory = flight::aircraft_model_factory(fs);  // checks --speed-kt before anything is built

    exec::RunSession session(o);
    const auto& ec = session.aircraft().executive;
    const bool aircraft = ec.model == config::RunModel::Bo105;
    if (!aircraft && (speed->count() || !sw->fuselage.empty() || !sw->wake_distortion.empty() || sw->states ||
                      sw->elements || !sw->modes.empty() || !sw->mesh.empty()))
      fmt::print(stderr, "rotorsim run: warning: --speed-kt and the model switches apply to executive.model: bo105 only; "
                 "ignored for {}\n", config::run_model_name(ec.model));
    fmt::print(stderr, "rotorsim run: {}, frame {:g} ms, mode {}{}, {}\n",
               aircraft ? fmt::format("{} (the aircraft, from its trim at {:g} kt)", session.model().name(), fs.speed_kt)
                        : fmt::format("{} (DEMONSTRATION model of the executive, not the aircraft)",
                                      config::run_model_name(ec.model)),
               ec.frame_period_s * 1e3, a->mode, o.mode == exec::PacingMode::Scaled ? fmt::format(" x{:g}", o.rate) : "",
               session.bridge() ? fmt::format("LCM state on {} (controls in on {})", ec.channels.state, ec.channels.controls)
                                : std::string("no LCM"));
    g_running.store(&session.executive());
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    struct sigaction sh {};
    sh.sa_handler = on_hold_signal;
    sigemptyset(&sh.sa_mask);
    sigaction(SIGUSR1, &sh, nullptr);
    const exec::RunReport r = session.run();
    g_running.store(nullptr);
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    signal(SIGUSR1, SIG_DFL);
    fmt::print("{}", exec::format_summary(r, o.mode));
    if (g_signal) fmt::print("  stopped by signal {}; records flushed\n", static_cast<int>(g_signal));
    if (!o.record_path.empty()) fmt::print("  applied inputs: {} entries in {}\n", r.inputs_recorded, o.record_path);
    if (r.result.end == exec::RunEnd::Diverged) {
      fmt::print(stderr, "rotorsim run: the model diverged in frame {} (t = {:.3f} s): {}\n  records flushed; {}\n",
                 r.result.frames, static_cast<double>(r.result.frames) * ec.frame_period_s, r.result.abort_reason,
                 r.divergence_dump_path.empty() ? std::string("the dump could not be written")
                                                : "state and last inputs dumped to " + r.divergence_dump_path);
      set_exit_code(kExitDiverged);
      return;
    }
    set_exit_code(r.result.end == exec::RunEnd::Aborted ? kExitFailure : kExitOk);
  });
}};

}  // namespace
}  // namespace rotorsim::cli
