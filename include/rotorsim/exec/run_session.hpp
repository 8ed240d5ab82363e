// One `rotorsim run`: loads the configuration, builds the model the config names, wires the input
// latch, scenario or replay, LCM bridge and recorder around the executive, runs it and reports.
// Options mirror the CLI. The aircraft (executive.model: bo105) is built by a factory the caller gives
// (src/flight: exec may not include the physics); the demonstration models are built here.
#pragma once

#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/exec/executive.hpp"
#include "rotorsim/exec/frame_model.hpp"
#include "rotorsim/exec/input_latch.hpp"

#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rotorsim::exec {

struct LcmFaults;  // lcm_bridge.hpp

// What a model factory returns: the model, and what besides the configuration file changes its trajectory
// (command-line model switches, the trim speed), folded into the config fingerprint so that a replay with
// other switches is refused instead of silently flying another aircraft.
struct ModelBuild {
  std::unique_ptr<FrameModel> model;
  std::string fingerprint_key;
};
// Builds the model of `executive.model: bo105` (trims it); progress and timings go to `messages`.
using ModelFactory = std::function<ModelBuild(const config::AircraftConfig& aircraft, std::FILE* messages)>;

struct RunOptions {
  std::string config_path;
  std::optional<double> duration_s;   // default: the replay's length, else the scenario's, else until stopped
  PacingMode mode = PacingMode::Realtime;
  double rate = 1.0;                  // scaled mode: simulated / wall time
  std::optional<std::string> lcm_url; // explicit URL (failure is an error); absent: the config's (failure warns)
  bool lcm_none = false;
  std::string scenario_path, record_path, replay_path, out_path;
  // The longest replay accepted, simulated s (the log's end frame times the frame period): rotorsim run gives
  // 86400 (24 h), or 1e8 with --allow-long, the same bounds as --duration.
  double max_replay_s = 86400.0;
  int rt_priority = 0;                // SCHED_FIFO priority, 0 = leave the scheduler alone
  bool lock_memory = false;
  std::FILE* messages = stderr;       // warnings and the summary
  ModelFactory aircraft_factory;      // executive.model: bo105 (absent: bo105 is refused, InputError)
  // Where a divergence writes its dump (state and the last inputs); empty: <out_path>.divergence.txt with
  // --out, else rotorsim-divergence.txt in the working directory.
  std::string divergence_dump_path;
  LcmFaults* lcm_faults = nullptr;  // test seam of the LCM bridge (lcm_bridge.hpp); production: none
};

struct RunReport {
  RunResult result;
  std::uint64_t config_fingerprint = 0;
  std::uint64_t trajectory_hash = 0;
  std::int64_t trajectory_rows = 0;
  std::int64_t inputs_recorded = 0;
  bool lcm_active = false;
  std::int64_t lcm_malformed = 0, lcm_clamped = 0;
  std::int64_t lcm_lost_events = 0, lcm_recoveries = 0, lcm_publish_failures = 0, lcm_sequence_gaps = 0;
  std::int64_t lcm_published = 0;
  bool lcm_available_at_end = false;
  std::string divergence_dump_path;  // written when result.end == RunEnd::Diverged
};

// Fingerprint of everything in the configuration that changes a simulated trajectory (all resolved
// values except the executive's LCM, rate and overrun settings).
std::uint64_t config_fingerprint(const std::vector<config::ConfigNode::Resolved>& resolved);

class RunSession {
 public:
  // All start-up work; throws InputError on bad options, files or configuration.
  explicit RunSession(const RunOptions& options);
  ~RunSession();
  RunReport run();
  Executive& executive() { return *executive_; }
  // The LCM bridge when LCM is active (in-process injection over memq:// in tests), else null.
  class LcmBridge* bridge();
  const config::AircraftConfig& aircraft() const { return aircraft_; }
  const FrameModel& model() const { return *model_; }
  std::uint64_t fingerprint() const { return fingerprint_; }
  std::int64_t frames_to_run() const { return n_frames_; }

 private:
  struct Impl;
  RunOptions options_;
  std::vector<config::ConfigNode::Resolved> resolved_;  // every configuration value read (fingerprint)
  config::AircraftConfig aircraft_;
  std::uint64_t fingerprint_ = 0;
  std::int64_t n_frames_ = 0;
  std::unique_ptr<FrameModel> model_;
  std::unique_ptr<Clock> clock_;
  std::unique_ptr<InputLatch> latch_;
  std::unique_ptr<Executive> executive_;
  std::unique_ptr<Impl> impl_;
};

// The dump of a diverged run: what diverged, the state value by value (with the model's labels; non-finite
// values listed first) and the last applied inputs. Throws InputError if the file cannot be written.
void write_divergence_dump(const std::string& path, const RunResult& result, const FrameModel& model,
                           const std::vector<AppliedInput>& recent_inputs, std::uint64_t config_fingerprint,
                           double frame_period_s);

// Human-readable end-of-run summary (timing histogram figures, overruns, ratios, inputs).
std::string format_summary(const RunReport& r, PacingMode mode);

}  // namespace rotorsim::exec
