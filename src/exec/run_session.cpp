// `rotorsim run` orchestration (see run_session.hpp): set-up at the boundary, then the frame loop.
#include "rotorsim/exec/run_session.hpp"

#include "rotorsim/config/executive_config.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/exec/demo_models.hpp"
#include "rotorsim/exec/input_log.hpp"
#include "rotorsim/exec/lcm_bridge.hpp"
#include "rotorsim/exec/recorder.hpp"
#include "rotorsim/exec/scenario.hpp"

#include <fmt/format.h>

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>

namespace rotorsim::exec {

std::uint64_t config_fingerprint(const std::vector<config::ConfigNode::Resolved>& resolved) {
  Fnv1a h;
  for (const auto& r : resolved) {
    const std::string& k = r.key_path;
    const bool transport = k.rfind("executive.", 0) == 0 &&
                           (k.rfind("executive.lcm", 0) == 0 || k.rfind("executive.channels", 0) == 0 ||
                            k.rfind("executive.overrun", 0) == 0 || k.find("rate_Hz") != std::string::npos ||
                            k == "executive.input_timeout_s");
    if (transport) continue;
    h.add(k);
    h.add(r.value);
  }
  return h.h;
}

struct RunSession::Impl {
  std::unique_ptr<LcmBridge> bridge;
  std::unique_ptr<Recorder> recorder;
};

RunSession::RunSession(const RunOptions& o)
    : options_(o),
      aircraft_(config::load_aircraft_config(o.config_path, &resolved_)),
      fingerprint_(config_fingerprint(resolved_)),
      impl_(std::make_unique<Impl>()) {
  const config::ExecutiveConfig& ec = aircraft_.executive;
  if (o.mode == PacingMode::Scaled && !(o.rate > 0.0 && std::isfinite(o.rate)))
    throw InputError(fmt::format("--rate: expected a positive factor of real time, got {:g}", o.rate));
  if (!o.scenario_path.empty() && !o.replay_path.empty())
    throw InputError("--scenario and --replay: expected one source of scripted inputs, got both");

  // A replay is read and checked against the model the configuration names before the model is built (the
  // aircraft's trim takes seconds): a log of another model is refused naming both.
  std::optional<InputLog> replay;
  if (!o.replay_path.empty()) {
    replay = is_lcm_log_file(o.replay_path)
                 ? read_lcm_input_log(o.replay_path, ec.channels.applied_controls, ec.channels.state, ec.channels.stats)
                 : read_input_log(o.replay_path);
    const std::string expected_model =
        ec.model == config::RunModel::Bo105 ? aircraft_.name : std::string(config::run_model_name(ec.model));
    check_log_model(*replay, o.replay_path, expected_model, o.config_path);
    const double replay_s = static_cast<double>(replay->end_frame) * static_cast<double>(ec.frame_period_ns) * 1e-9;
    if (!(replay_s <= o.max_replay_s))
      throw InputError(fmt::format("{}: end: expected a recorded run of at most {:g} s simulated{}, got {} frames of "
                                   "{} ns = {:g} s", o.replay_path, o.max_replay_s,
                                   o.max_replay_s <= 86400.0 ? " (24 h; --allow-long for longer)" : "",
                                   replay->end_frame, ec.frame_period_ns, replay_s));
    if (replay->end_reason == "incomplete")
      throw InputError(fmt::format("{}: expected a complete input log, got one that ends 'incomplete' (the recorder "
                                   "fell behind and dropped inputs: a replay would fly other controls)", o.replay_path));
  }

  if (ec.model == config::RunModel::Bo105) {
    if (!o.aircraft_factory)
      throw InputError(fmt::format("{}: executive.model: bo105 needs the aircraft's model factory (rotorsim run gives "
                                   "it); this caller only flies demo_rigid_body or demo_spring_mass", o.config_path));
    ModelBuild b = o.aircraft_factory(aircraft_, o.messages);
    model_ = std::move(b.model);
    if (!b.fingerprint_key.empty()) {
      Fnv1a h;
      h.h = fingerprint_;
      h.add(b.fingerprint_key);
      fingerprint_ = h.h;
    }
  } else {
    model_ = make_configured_model(aircraft_);
  }
  latch_ = std::make_unique<InputLatch>(static_cast<std::size_t>(ec.lcm_queue_capacity), 256);
  latch_->set_initial(model_->initial_controls());

  // Scripted inputs and the run length.
  std::optional<std::int64_t> frames;
  const auto frames_of = [&](double s) { return static_cast<std::int64_t>(std::llround(s * 1e9 / static_cast<double>(ec.frame_period_ns))); };
  if (o.duration_s) {
    if (!(*o.duration_s > 0.0) || !std::isfinite(*o.duration_s))
      throw InputError(fmt::format("--duration: expected a positive number of seconds, got {:g}", *o.duration_s));
    frames = frames_of(*o.duration_s);
  }
  if (replay) {
    const InputLog& log = *replay;
    check_log_model(log, o.replay_path, std::string(model_->name()), o.config_path);
    check_log_matches(log, o.replay_path, fingerprint_, ec.frame_period_ns);
    std::vector<ControlCommand> cmds;
    for (const AppliedInput& a : log.inputs) {
      ControlCommand c;
      c.sequence = a.sequence;
      c.source_id = a.source_id;
      c.values = a.values;
      c.apply_frame = a.frame;
      cmds.push_back(c);
    }
    latch_->set_schedule(std::move(cmds));
    if (!frames) frames = log.end_frame;
  } else if (!o.scenario_path.empty()) {
    Scenario sc = load_scenario(o.scenario_path, model_->initial_controls(), ec.frame_period_ns);
    latch_->set_schedule(std::move(sc.commands));
    if (!frames && sc.duration_s > 0.0) frames = frames_of(sc.duration_s);
  }
  if (!frames && o.mode == PacingMode::Fast)
    throw InputError("--mode fast: expected --duration S (or a --scenario with duration_s, or a --replay), got none");
  n_frames_ = frames.value_or(std::numeric_limits<std::int64_t>::max());

  ExecutiveSettings s;
  s.pacing.mode = o.mode;
  s.pacing.rate = o.mode == PacingMode::Scaled ? o.rate : 1.0;
  s.pacing.frame_period_ns = ec.frame_period_ns;
  s.pacing.overrun = ec.overrun;
  s.state_every_frames = ec.state_every_frames;
  s.blade_loads_every_frames = ec.blade_loads_every_frames;
  s.stats_every_frames = ec.stats_every_frames;
  s.trajectory_every_frames = ec.trajectory_every_frames;
  s.input_timeout_s = ec.input_timeout_s;
  s.record_inputs = !o.record_path.empty();
  s.record_trajectory = !o.out_path.empty();
  s.record_wait_ns = -1;  // automatic: paced frames never wait for the recorder, fast ones up to 5 s
  s.publish = false;
  clock_ = std::make_unique<MonotonicClock>();

  // LCM: an explicit URL must work; the configured default only warns (e.g. no multicast route).
  std::string url = o.lcm_url.value_or(ec.lcm_url);
  const bool want_lcm = !o.lcm_none && url != "none";
  s.publish = want_lcm;
  executive_ = std::make_unique<Executive>(*model_, *clock_, *latch_, s);
  if (want_lcm) {
    LcmBridgeSettings b;
    b.url = url;
    b.channels = ec.channels;
    b.queue_capacity = ec.lcm_queue_capacity;
    b.subscribe_controls = o.replay_path.empty();
    b.config_fingerprint = fingerprint_;
    b.input_timeout_s = ec.input_timeout_s;
    // An explicit --lcm URL must work (LcmUnavailable, exit 2); the configured default flies on without it,
    // warns, and retries: the simulation never waits for the network.
    b.retry_unavailable = !o.lcm_url;
    b.faults = o.lcm_faults;
    b.messages = o.messages;
    impl_->bridge = std::make_unique<LcmBridge>(b, *executive_, *latch_);
  }
  if (impl_->bridge) executive_->set_input_counters(&impl_->bridge->malformed(), &impl_->bridge->clamped());
  if (!o.record_path.empty() || !o.out_path.empty())
    impl_->recorder = std::make_unique<Recorder>(*executive_, o.record_path,
                                                 InputLogHeader{fingerprint_, ec.frame_period_ns, std::string(model_->name())},
                                                 o.out_path);
}

RunSession::~RunSession() {
  if (impl_->bridge) impl_->bridge->stop();
}

LcmBridge* RunSession::bridge() { return impl_->bridge.get(); }

RunReport RunSession::run() {
  RunReport rep;
  rep.config_fingerprint = fingerprint_;
  if (impl_->bridge) impl_->bridge->start();
  if (impl_->recorder) impl_->recorder->start();
  // Real-time settings apply to this (the frame) thread only, after the helper threads exist.
  if (options_.lock_memory && mlockall(MCL_CURRENT | MCL_FUTURE) != 0)
    fmt::print(options_.messages, "rotorsim: warning: --lock-memory: mlockall failed ({}); running unlocked "
               "(needs CAP_IPC_LOCK or a higher RLIMIT_MEMLOCK)\n", std::strerror(errno));
  if (options_.rt_priority > 0) {
    sched_param sp{};
    sp.sched_priority = options_.rt_priority;
    if (const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp); rc != 0)
      fmt::print(options_.messages, "rotorsim: warning: --rt-priority {}: SCHED_FIFO refused ({}); running with the "
                 "default scheduler (needs CAP_SYS_NICE or an rtprio limit)\n", options_.rt_priority, std::strerror(rc));
  }
  rep.result = executive_->run(n_frames_);
  const char* reason = rep.result.end == RunEnd::Completed ? "completed"
                       : rep.result.end == RunEnd::Stopped ? "stopped"
                       : rep.result.end == RunEnd::Diverged ? "diverged" : "aborted";
  if (rep.result.end == RunEnd::Diverged) {
    rep.divergence_dump_path = !options_.divergence_dump_path.empty() ? options_.divergence_dump_path
                               : !options_.out_path.empty()           ? options_.out_path + ".divergence.txt"
                                                                      : std::string("rotorsim-divergence.txt");
    try {
      write_divergence_dump(rep.divergence_dump_path, rep.result, *model_, executive_->recent_inputs(), fingerprint_,
                            static_cast<double>(aircraft_.executive.frame_period_ns) * 1e-9);
    } catch (const InputError& e) {
      fmt::print(options_.messages, "rotorsim: warning: {}\n", e.what());
      rep.divergence_dump_path.clear();
    }
  }
  // A recording that lost entries (a stalled consumer) says so in its end line: it cannot be replayed.
  if (rep.result.stats.record_drops > 0) reason = "incomplete";
  if (impl_->recorder) {
    impl_->recorder->finish(rep.result.frames, reason);
    rep.trajectory_hash = impl_->recorder->trajectory_hash();
    rep.trajectory_rows = impl_->recorder->trajectory_rows();
    rep.inputs_recorded = impl_->recorder->inputs_written();
  }
  if (impl_->bridge) {
    impl_->bridge->stop();
    rep.lcm_active = true;
    rep.lcm_malformed = impl_->bridge->malformed().load();
    rep.lcm_clamped = impl_->bridge->clamped().load();
    rep.lcm_lost_events = impl_->bridge->lost_events();
    rep.lcm_recoveries = impl_->bridge->recoveries();
    rep.lcm_publish_failures = impl_->bridge->publish_failures();
    rep.lcm_sequence_gaps = impl_->bridge->sequence_gaps();
    rep.lcm_published = impl_->bridge->published();
    rep.lcm_available_at_end = impl_->bridge->available() && rep.lcm_lost_events == rep.lcm_recoveries;
    rep.result.stats.inputs_malformed = rep.lcm_malformed;
    rep.result.stats.inputs_clamped = rep.lcm_clamped;
  }
  return rep;
}

void write_divergence_dump(const std::string& path, const RunResult& r, const FrameModel& model,
                           const std::vector<AppliedInput>& recent, std::uint64_t fingerprint, double period_s) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw InputError(fmt::format("{}: cannot write the divergence dump: {}", path, std::strerror(errno)));
  const std::vector<double> x = model.state_snapshot();
  fmt::print(f, "# rotorsim divergence dump\n");
  fmt::print(f, "model {}\nconfig_fingerprint {:016x}\n", model.name(), fingerprint);
  fmt::print(f, "diverged_in_frame {} (t = {:.6f} s to {:.6f} s; frames completed {})\n", r.frames,
             static_cast<double>(r.frames) * period_s, static_cast<double>(r.frames + 1) * period_s, r.frames);
  fmt::print(f, "message {}\n", r.abort_reason);
  const ControlInputs& u = r.diverged_input.values;
  fmt::print(f, "controls_of_the_failed_step_pct collective {:.17g} longitudinal {:.17g} lateral {:.17g} pedal {:.17g} "
             "(sequence {}, source {}, applied at frame {})\n",
             u.collective_pct, u.longitudinal_pct, u.lateral_pct, u.pedal_pct, r.diverged_input.sequence,
             r.diverged_input.source_id, r.diverged_input.frame);
  fmt::print(f, "# the last {} applied inputs, oldest first: frame sequence source collective longitudinal lateral "
             "pedal (%)\n", recent.size());
  for (const AppliedInput& a : recent)
    fmt::print(f, "input {} {} {} {:.17g} {:.17g} {:.17g} {:.17g}\n", a.frame, a.sequence, a.source_id,
               a.values.collective_pct, a.values.longitudinal_pct, a.values.lateral_pct, a.values.pedal_pct);
  std::size_t n_bad = 0;
  for (double v : x) n_bad += std::isfinite(v) ? 0 : 1;
  fmt::print(f, "# state as the failed step left it: {} values, {} not finite (listed first)\n", x.size(), n_bad);
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i])) fmt::print(f, "nonfinite {} {} {}\n", i, x[i], model.state_label(i));
  fmt::print(f, "# index value (17 digits) label\n");
  for (std::size_t i = 0; i < x.size(); ++i) fmt::print(f, "state {} {:.17g} {}\n", i, x[i], model.state_label(i));
  const bool ok = std::fflush(f) == 0;
  std::fclose(f);
  if (!ok) throw InputError(fmt::format("{}: writing the divergence dump failed: {}", path, std::strerror(errno)));
}

std::string format_summary(const RunReport& r, PacingMode mode) {
  const StatsSnapshot& s = r.result.stats;
  const auto us = [](double sec) { return sec * 1e6; };
  std::string out = fmt::format(
      "run: {} frames ({:.3f} s simulated, frame {:.3f} ms), {}\n", r.result.frames,
      static_cast<double>(r.result.frames) * s.frame_period_s, s.frame_period_s * 1e3,
      r.result.end == RunEnd::Completed ? "completed"
      : r.result.end == RunEnd::Stopped ? "stopped"
      : r.result.end == RunEnd::Diverged ? "DIVERGED: " + r.result.abort_reason
                                         : "ABORTED: " + r.result.abort_reason);
  out += fmt::format("  compute per frame  p50 {:.1f} us  p99 {:.1f} us  p99.9 {:.1f} us  max {:.1f} us\n",
                     us(s.compute_p50_s), us(s.compute_p99_s), us(s.compute_p999_s), us(s.compute_max_s));
  if (mode != PacingMode::Fast)
    out += fmt::format("  start lateness     p50 {:.1f} us  p99 {:.1f} us  p99.9 {:.1f} us  max {:.1f} us\n",
                       us(s.lateness_p50_s), us(s.lateness_p99_s), us(s.lateness_p999_s), us(s.lateness_max_s));
  out += fmt::format("  overruns {} (longest streak {}), skipped slots {}, debt clamps {}\n", s.overruns,
                     s.longest_overrun_streak, s.skipped_slots, s.debt_clamps);
  out += fmt::format("  time ratio (compute / simulated) {:.4f}   pacing ratio (wall / simulated) {:.4f}\n",
                     s.time_ratio, s.pacing_ratio);
  out += fmt::format("  inputs: received {}, applied-late {}, coalesced {}, malformed {}, clamped {}, dropped {}{}\n",
                     s.inputs_received, s.inputs_late, s.inputs_coalesced, s.inputs_malformed, s.inputs_clamped,
                     s.inputs_dropped,
                     s.publish_drops ? fmt::format(", LCM publications dropped {}", s.publish_drops) : "");
  if (s.record_drops > 0)
    out += fmt::format("  RECORDING INCOMPLETE: {} records dropped (the recorder fell behind; the frame did not wait)\n",
                       s.record_drops);
  if (r.lcm_active)
    out += fmt::format("  LCM: {} publications, lost {} times, recovered {} times, {} publications failed or dropped "
                       "while down, {} control messages missing from their sequence{}\n",
                       r.lcm_published, r.lcm_lost_events, r.lcm_recoveries, r.lcm_publish_failures, r.lcm_sequence_gaps,
                       r.lcm_available_at_end ? "" : " (DOWN at the end)");
  if (r.trajectory_rows > 0)
    out += fmt::format("  trajectory: {} rows, FNV-1a {:016x}\n", r.trajectory_rows, r.trajectory_hash);
  out += fmt::format("  config fingerprint {:016x}\n", r.config_fingerprint);
  return out;
}

}  // namespace rotorsim::exec
