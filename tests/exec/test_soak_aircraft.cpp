// Soak of the aircraft (issue 18, item 6; label soak): the Bo105 (executive.model: bo105, 33 inflow states) flown
// in fast mode from its hover trim under a seeded random schedule of pilot inputs, with the executive's divergence
// guard on, LCM publishing over memq:// and both recordings written; then replayed from the input log.
// Checked: no non-finite value anywhere (the run completes, the CSV holds no nan/inf), the state bounded, the
// resident memory flat (VmRSS of /proc/self/status before and after the flight), every state message published
// (frames 0, 5, 10, ... each seen once, in order, by a subscriber) and the replay's trajectory identical byte for
// byte. Short form (CI): ROTORSIM_SOAK_SECONDS unset = 120 s simulated. Long form: ROTORSIM_SOAK_SECONDS=3600.
//
// A free helicopter is not stable in hover (the Bo105's pitch-roll oscillation grows), so random stick alone
// would end in a tumble long before an hour: a safety pilot inside the model (SafetyPilot below, a fixed linear
// feedback of the attitude and rates, a pure function of the state) holds the trim attitude while the random
// inputs disturb it. The recorded inputs are the random schedule; the replay flies the same piloted model.
#include "rotorsim/exec/input_log.hpp"
#include "rotorsim/exec/lcm_bridge.hpp"
#include "rotorsim/exec/run_session.hpp"
#include "rotorsim/flight/configured_aircraft.hpp"

#include "exec_test_support.hpp"

#include <rotorsim_lcm/rotorsim_state_t.hpp>

#include <lcm/lcm-cpp.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>

using namespace rotorsim;
using namespace rotorsim::exec;

namespace {

double soak_seconds() {
  const char* env = std::getenv("ROTORSIM_SOAK_SECONDS");
  if (!env || !*env) return 120.0;
  char* end = nullptr;
  const double s = std::strtod(env, &end);
  if (*end != '\0' || !(s >= 10.0 && s <= 86400.0)) {
    ADD_FAILURE() << "ROTORSIM_SOAK_SECONDS: expected 10..86400 s, got '" << env << "'";
    return 120.0;
  }
  return s;
}

long rss_kB() {
  std::ifstream in("/proc/self/status");
  std::string key;
  long value = -1;
  while (in >> key) {
    if (key == "VmRSS:") {
      in >> value;
      return value;
    }
    std::getline(in, key);
  }
  return value;
}

// splitmix64: a portable seeded generator (std distributions differ between library versions).
struct SplitMix {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

// The random pilot schedule: every 1-4 s new offsets from trim, uniform in +-2 % (collective, pedal) and +-2 %
// (cyclic), on every axis at once; a relative_to_initial scenario (values added to the trim, clamped to 0..100 %).
std::string write_schedule(double duration_s, std::uint64_t seed, int* n_events) {
  const std::string path = test::temp_path("soak_schedule.yaml");
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fprintf(f, "scenario:\n  description: soak, seeded random pilot inputs (seed %llu)\n  duration_s: %.1f\n"
                  "  controls: relative_to_initial\n  events:\n", static_cast<unsigned long long>(seed), duration_s);
  SplitMix g{seed};
  int n = 0;
  for (double t = 1.0; t < duration_s; t += g.uniform(1.0, 4.0), ++n)
    std::fprintf(f, "    - {time_s: %.3f, collective_pct: %.4f, longitudinal_pct: %.4f, lateral_pct: %.4f, pedal_pct: %.4f}\n",
                 t, g.uniform(-2.0, 2.0), g.uniform(-2.0, 2.0), g.uniform(-2.0, 2.0), g.uniform(-2.0, 2.0));
  std::fclose(f);
  *n_events = n;
  return path;
}

// The safety pilot: controls = the schedule's + a linear feedback holding the trim attitude (and, slowly, the trim
// velocity), clamped to the travel. Gains from the aircraft's measured control power (docs/response_cli.md: 10 % lateral gives a roll rate
// of about 20 deg/s within 0.3 s, so about 0.3 rad/s^2 per %): 20 %/rad on roll attitude puts the roll mode near
// 2.3 rad/s, well damped by the rotor's own roll damping. Signs, measured (+3 % steps from the hover trim, 0.5 s,
// 15 states): lateral +p (0.080 rad/s), longitudinal -q (0.123 rad/s), collective -w (0.50 m/s, climbing), and
// pedal -r (nose left: 0.28 rad/s after 1.8 s), so the yaw damper adds pedal with +r.
class SafetyPilot final : public FrameModel {
 public:
  explicit SafetyPilot(std::unique_ptr<FrameModel> inner) : inner_(std::move(inner)) {
    inner_->reset();
    inner_->outputs(trim_);
  }
  std::string_view name() const override { return inner_->name(); }
  ControlInputs initial_controls() const override { return inner_->initial_controls(); }
  void reset() override { inner_->reset(); }
  void step(const ControlInputs& u, double t, double dt) override {
    VehicleOutputs y;
    inner_->outputs(y);
    const double dphi = y.euler_rad[0] - trim_.euler_rad[0], dtheta = y.euler_rad[1] - trim_.euler_rad[1];
    const double p = y.rates_body_rad_s[0], q = y.rates_body_rad_s[1], r = y.rates_body_rad_s[2];
    const double du = y.velocity_body_m_s[0] - trim_.velocity_body_m_s[0];
    const double dv = y.velocity_body_m_s[1] - trim_.velocity_body_m_s[1];
    const double dw = y.velocity_body_m_s[2] - trim_.velocity_body_m_s[2];
    // Outer loop: a drift to the right (v > 0) asks for a left bank, a drift forward for nose up, 0.02 rad per
    // m/s (g x 0.02 = 0.2 /s: a 5 s velocity time constant, far below the attitude loop).
    const double phi_err = dphi + 0.02 * dv, theta_err = dtheta - 0.02 * du;
    // The % gains below were set on the earlier control spans (22, 22, 14 deg); scaled by old span / new span
    // (config/bo105.yaml since 2026-12-17: 19.6, 15.5, 10 deg) they move the blades as before.
    constexpr double kLat = 14.0 / 10.0, kLon = 22.0 / 15.5, kCol = 22.0 / 19.6;
    ControlInputs c = u;
    c.lateral_pct += kLat * (-20.0 * phi_err - 2.0 * p);
    c.longitudinal_pct += kLon * (40.0 * theta_err + 10.0 * q);
    c.pedal_pct += 20.0 * r;
    c.collective_pct += kCol * 2.0 * dw;
    clamp_controls(c);
    inner_->step(c, t, dt);
  }
  void outputs(VehicleOutputs& y) const override { inner_->outputs(y); }
  std::string state_label(std::size_t i) const override { return inner_->state_label(i); }

 private:
  std::size_t do_state_size() const override { return inner_->state_size(); }
  void do_save_state(std::span<double> x) const override { inner_->save_state(x); }
  void do_restore_state(std::span<const double> x) override { inner_->restore_state(x); }
  std::unique_ptr<FrameModel> inner_;
  VehicleOutputs trim_;
};

ModelFactory piloted_bo105() {
  flight::AircraftRunSettings fs;
  fs.switches.inflow_states = 33;  // the paper's reference configuration (time ratio ~0.013)
  ModelFactory inner = flight::aircraft_model_factory(fs);
  return [inner](const config::AircraftConfig& a, std::FILE* messages) {
    ModelBuild b = inner(a, messages);
    b.model = std::make_unique<SafetyPilot>(std::move(b.model));
    b.fingerprint_key += ";soak safety pilot v1";
    return b;
  };
}

struct StateWatch {
  std::int64_t expected_next = 0, seen = 0, out_of_order = 0;
  int every = 5;
  double max_rate = 0.0, max_tilt = 0.0, max_speed = 0.0;
  std::int64_t nonfinite = 0;
  void on_state(const lcm::ReceiveBuffer*, const std::string&, const rotorsim_lcm::rotorsim_state_t* s) {
    if (s->frame != expected_next) ++out_of_order;
    expected_next = s->frame + every;
    ++seen;
    for (double v : s->rates_body_rad_s) max_rate = std::max(max_rate, std::abs(v));
    max_tilt = std::max({max_tilt, std::abs(s->euler_rad[0]), std::abs(s->euler_rad[1])});
    max_speed = std::max(max_speed, std::hypot(s->velocity_body_m_s[0], s->velocity_body_m_s[1], s->velocity_body_m_s[2]));
    for (double v : s->velocity_body_m_s) nonfinite += std::isfinite(v) ? 0 : 1;
    for (double v : s->rates_body_rad_s) nonfinite += std::isfinite(v) ? 0 : 1;
    for (double v : s->euler_rad) nonfinite += std::isfinite(v) ? 0 : 1;
    nonfinite += std::isfinite(s->main_rotor_thrust_N) ? 0 : 1;
  }
};

std::int64_t count_nonfinite_text(const std::string& text) {
  const std::string s = text.substr(text.find('\n'));  // data rows (the header has ",inflow_mean")
  std::int64_t n = 0;
  for (const char* w : {",nan", ",-nan", ",inf", ",-inf"})
    for (std::size_t p = s.find(w); p != std::string::npos; p = s.find(w, p + 1)) ++n;
  return n;
}

}  // namespace

TEST(SoakAircraft, Bo105HourOfRandomPilotInputsBoundedFlatReplayable) {
  const double duration_s = soak_seconds();
  int n_events = 0;
  const std::string schedule = write_schedule(duration_s, 18, &n_events);
  const std::string cfg = test::write_config(
      "soak_bo105.yaml", [] {
        std::string t = test::read_file(test::aircraft_config());
        const std::string from = "  lcm_url: \"udpm://239.255.76.67:7667?ttl=0\"", to = "  lcm_url: \"memq://\"";
        t.replace(t.find(from), from.size(), to);
        return t;
      }());
  RunOptions o;
  o.config_path = cfg;
  o.mode = PacingMode::Fast;
  o.scenario_path = schedule;
  o.record_path = test::temp_path("soak_inputs.log");
  o.out_path = test::temp_path("soak_traj.csv");
  o.aircraft_factory = piloted_bo105();
  RunSession session(o);
  ASSERT_NE(session.bridge(), nullptr);
  StateWatch watch;
  watch.every = session.aircraft().executive.state_every_frames;
  lcm::Subscription* sub =
      session.bridge()->lcm().subscribe(session.aircraft().executive.channels.state, &StateWatch::on_state, &watch);
  sub->setQueueCapacity(1'000'000);
  const long rss0 = rss_kB();
  const auto t0 = std::chrono::steady_clock::now();
  const RunReport rep = session.run();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const long rss1 = rss_kB();
  std::printf("%s", format_summary(rep, o.mode).c_str());
  const std::int64_t frames = rep.result.frames;
  const std::string traj = test::read_file(o.out_path);
  const std::int64_t nan_count = count_nonfinite_text(traj) + watch.nonfinite;

  // The replay, from the input log alone (same piloted model, LCM off).
  RunOptions r;
  r.config_path = cfg;
  r.mode = PacingMode::Fast;
  r.lcm_none = true;
  r.replay_path = o.record_path;
  r.out_path = test::temp_path("soak_replay.csv");
  r.aircraft_factory = piloted_bo105();
  RunSession replay(r);
  const RunReport rr = replay.run();
  const bool identical = rr.trajectory_hash == rep.trajectory_hash && test::read_file(r.out_path) == traj;

  const std::int64_t expected_states = frames / watch.every + 1;
  std::printf("soak: %.3f h simulated (%lld frames, %d random input events, seed 18) in %.1f s wall; RSS %ld -> %ld kB "
              "(growth %ld kB, tolerance 2048 kB); non-finite values %lld; state messages %lld of %lld, %lld out of "
              "order; max |p,q,r| %.4f rad/s, max |phi|,|theta| %.4f rad, max speed %.3f m/s; replay %s "
              "(hashes %016llx / %016llx)\n",
              static_cast<double>(frames) * 0.002 / 3600.0, static_cast<long long>(frames), n_events, wall_s, rss0, rss1,
              rss1 - rss0, static_cast<long long>(nan_count), static_cast<long long>(watch.seen),
              static_cast<long long>(expected_states), static_cast<long long>(watch.out_of_order), watch.max_rate,
              watch.max_tilt, watch.max_speed, identical ? "IDENTICAL" : "DIFFERENT",
              static_cast<unsigned long long>(rep.trajectory_hash), static_cast<unsigned long long>(rr.trajectory_hash));
  EXPECT_EQ(rep.result.end, RunEnd::Completed) << rep.result.abort_reason;
  EXPECT_EQ(frames, static_cast<std::int64_t>(std::llround(duration_s / 0.002)));
  EXPECT_EQ(nan_count, 0);
  // Bounded: the piloted hover stays within 0.5 rad/s, 0.35 rad (20 deg) of tilt and 15 m/s (a 2 % offset against
  // the pilot's 20 %/rad is 0.1 rad of attitude error, 5 m/s of drift if held; these bounds flag a departure).
  EXPECT_LT(watch.max_rate, 0.5);
  EXPECT_LT(watch.max_tilt, 0.35);
  EXPECT_LT(watch.max_speed, 15.0);
  // Flat memory: a leak of one 64-byte block per frame would add 3.8 MB in the short form, 115 MB in the hour.
  EXPECT_LT(rss1 - rss0, 2048);
  EXPECT_EQ(watch.seen, expected_states);
  EXPECT_EQ(watch.out_of_order, 0);
  EXPECT_EQ(rep.result.stats.publish_drops, 0);
  EXPECT_EQ(rep.lcm_publish_failures, 0);
  EXPECT_EQ(rep.result.stats.record_drops, 0);
  EXPECT_EQ(rep.trajectory_rows, frames / session.aircraft().executive.trajectory_every_frames + 1);
  EXPECT_EQ(rr.result.frames, frames);
  EXPECT_TRUE(identical);
}
