// rotorsim-inject: publishes a control schedule (step, doublet, 3211, sweep, hold, csv) to a running
// `rotorsim run` over LCM, in % of travel relative to the trim read from the state channel or absolute.
#include "../rotorsim/option_validators.hpp"
#include "../rotorsim/unknown_words.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/exec/injector.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <vector>

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }
}  // namespace

int main(int argc, char** argv) {
  using namespace rotorsim::exec;
  CLI::App app{"rotorsim-inject: publish pilot-control schedules to a running `rotorsim run` over LCM.\n"
               "Values are % of travel added to the trim read from the state channel (or to --base-pct).",
               "rotorsim-inject"};
  InjectorOptions o;
  o.url = "udpm://239.255.76.67:7667?ttl=0";
  std::string axis = "lateral";
  std::vector<double> base;
  bool absolute = false;
  bool allow_long = false;
  app.add_option("--lcm", o.url, "LCM URL of the running simulation (default udpm://239.255.76.67:7667?ttl=0)");
  app.add_option("--channel", o.controls_channel, "Controls channel (default ROTORSIM_CONTROLS)");
  app.add_option("--state-channel", o.state_channel, "State channel the trim is read from (default ROTORSIM_STATE)");
  app.add_option("--rate-Hz", o.rate_Hz, "Publication rate, Hz (default 50)")->check(rotorsim::cli::finite_in({0.0, 1000.0, true, false}, "Hz"));
  app.add_option("--duration-s", o.duration_s, "How long to publish, s (default: the schedule's end + 1 s)")->check(rotorsim::cli::finite_in({0.0, 86400.0, true, false}, "s"));
  app.add_option("--source-id", o.source_id, "Source id put in every message, 0..2147483647 (default 100)")
      ->check(rotorsim::cli::whole_in(0, 2147483647));
  app.add_option("--base-pct", base, "Base controls collective,longitudinal,lateral,pedal in % of travel instead of the trim "
                 "read from the state channel")->expected(4)->delimiter(',')->check(rotorsim::cli::finite_in({0.0, 100.0}, "% of travel"));
  app.add_flag("--absolute", absolute, "csv: values are absolute % of travel; other schedules: base 50 % unless --base-pct");
  app.add_option("--state-timeout-s", o.state_timeout_s, "How long to wait for the first state message, s (default 5)")->check(rotorsim::cli::finite_in({0.0, 600.0, true, false}, "s"));
  app.require_subcommand(1);
  auto axis_opt = [&](CLI::App* c) {
    c->add_option("--axis", axis, "Control: collective, longitudinal, lateral or pedal (default lateral)");
    c->add_option("--amplitude-pct", o.schedule.amplitude_pct, "Amplitude in % of travel")->required()->check(rotorsim::cli::finite_in({-100.0, 100.0}, "% of travel"));
    c->add_option("--start-s", o.schedule.start_s, "Start time after the injector starts, s (default 0)")->check(rotorsim::cli::finite_in({0.0, 86400.0}, "s"));
  };
  auto* step = app.add_subcommand("step", "Step of --amplitude-pct at --start-s");
  axis_opt(step);
  auto* doublet = app.add_subcommand("doublet", "+A for --pulse-s then -A for --pulse-s");
  axis_opt(doublet);
  doublet->add_option("--pulse-s", o.schedule.pulse_s, "Duration of each half, s (default 0.5)")->check(rotorsim::cli::finite_in({0.0, 600.0, true, false}, "s"));
  auto* s3211 = app.add_subcommand("3211", "+A 3T, -A 2T, +A T, -A T with T = --pulse-s");
  axis_opt(s3211);
  s3211->add_option("--pulse-s", o.schedule.pulse_s, "Unit pulse T, s (default 0.5)")->check(rotorsim::cli::finite_in({0.0, 600.0, true, false}, "s"));
  auto* sweep = app.add_subcommand("sweep", "Linear frequency sweep A sin(2 pi (f0 t + (f1 - f0) t^2 / 2T))");
  axis_opt(sweep);
  sweep->add_option("--f0-Hz", o.schedule.f0_Hz, "Start frequency, Hz (default 0.1)")->check(rotorsim::cli::finite_in({0.0, 100.0, true, false}, "Hz"));
  sweep->add_option("--f1-Hz", o.schedule.f1_Hz, "End frequency, Hz (default 2)")->check(rotorsim::cli::finite_in({0.0, 100.0, true, false}, "Hz"));
  sweep->add_option("--sweep-s", o.schedule.sweep_s, "Sweep duration T, s (default 20)")->check(rotorsim::cli::finite_in({0.0, 3600.0, true, false}, "s"));
  app.add_flag("--allow-long", allow_long, "Accept a csv schedule whose last event is later than 86400 s (24 h)");
  auto* hold = app.add_subcommand("hold", "Publish the base (trim) controls unchanged");
  auto* csv = app.add_subcommand("csv", "Piecewise-constant schedule from a CSV file time_s,control,value_pct");
  std::string csv_path;
  csv->add_option("FILE", csv_path, "CSV file: time in s, control name, value in % of travel")->required();
  if (const std::string m = rotorsim::cli::unknown_command_message(app, argc, argv, "rotorsim-inject"); !m.empty()) {
    std::fprintf(stderr, "%s\n", m.c_str());
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (dynamic_cast<const CLI::RequiredError*>(&e) && std::string(e.what()).find("subcommand") != std::string::npos)
      if (const std::string m = rotorsim::cli::unknown_command_message(app, argc, argv, "rotorsim-inject", true); !m.empty()) {
        std::fprintf(stderr, "%s\n", m.c_str());
        return 2;
      }
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  try {
    o.schedule.absolute = absolute;
    if (app.got_subcommand(step)) o.schedule.kind = ScheduleKind::Step;
    else if (app.got_subcommand(doublet)) o.schedule.kind = ScheduleKind::Doublet;
    else if (app.got_subcommand(s3211)) o.schedule.kind = ScheduleKind::ThreeTwoOneOne;
    else if (app.got_subcommand(sweep)) o.schedule.kind = ScheduleKind::Sweep;
    else if (app.got_subcommand(hold)) o.schedule.kind = ScheduleKind::Hold;
    else {
      o.schedule.kind = ScheduleKind::Csv;
      o.schedule.csv = read_schedule_csv(csv_path);
      // Each event is one more wait of the injector: an event at 1e12 s would keep it publishing for ever.
      constexpr double kMaxEventTimeS = 86400.0;
      if (!allow_long && !o.schedule.csv.empty() && o.schedule.csv.back().time_s > kMaxEventTimeS)
        throw rotorsim::InputError(fmt::format("{}: time_s: expected event times in [0, {:g}] s (24 h; --allow-long for "
                                               "more), got {:g} s", csv_path, kMaxEventTimeS,
                                               o.schedule.csv.back().time_s));
    }
    if (o.schedule.kind != ScheduleKind::Csv && o.schedule.kind != ScheduleKind::Hold)
      o.schedule.axis = parse_axis(axis, "--axis");
    if (!(o.schedule.pulse_s > 0.0)) throw rotorsim::InputError(fmt::format("--pulse-s: expected > 0 s, got {:g}", o.schedule.pulse_s));
    if (!(o.schedule.sweep_s > 0.0) || o.schedule.f0_Hz < 0.0 || o.schedule.f1_Hz < 0.0)
      throw rotorsim::InputError("--sweep-s / --f0-Hz / --f1-Hz: expected a positive duration and non-negative frequencies");
    if (!base.empty()) {
      o.base = {base[0], base[1], base[2], base[3]};
      o.base_from_state = false;
    } else if (absolute) {
      o.base_from_state = false;  // 50 % everywhere
    }
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    const InjectorReport r = run_injector(o, &g_stop);
    std::printf("rotorsim-inject: published %lld messages on %s (base %.3f, %.3f, %.3f, %.3f %%)\n",
                static_cast<long long>(r.published), o.controls_channel.c_str(), r.base.collective_pct,
                r.base.longitudinal_pct, r.base.lateral_pct, r.base.pedal_pct);
    return 0;
  } catch (const rotorsim::InputError& e) {
    std::fprintf(stderr, "rotorsim-inject: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rotorsim-inject: failed: %s\n", e.what());
    return 1;
  }
}
