// `rotorsim run` flying the aircraft (RunSession with the flight module's factory), validation:
//  - the trimmed state is an equilibrium of the free flight: p, q, r within 0.5 deg/s for the first second (issue
//    15 item 7, the paper's Fig. 17 remark), from the hover trim and from the mu = 0.04 trim of Fig. 16;
//  - a live session (memq://) with a lateral doublet injected over LCM publishes the aircraft's state and blade
//    loads and replays bit for bit from its --record file (trajectory hashes); a replay with another trim speed is
//    refused (the fingerprint holds the switches);
//  - a divergence inside a step ends the run (RunEnd::Diverged) with the records flushed, nothing non-finite
//    written, and a dump of the state and the last inputs.
#include "test_files.hpp"
#include "rotorsim/exec/lcm_bridge.hpp"
#include "rotorsim/exec/run_session.hpp"

#include "flight_test_support.hpp"
#include "input_error_of.hpp"

#include <rotorsim_lcm/rotorsim_blade_loads_t.hpp>
#include <rotorsim_lcm/rotorsim_controls_t.hpp>
#include <rotorsim_lcm/rotorsim_state_t.hpp>

#include <lcm/lcm-cpp.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

using namespace rotorsim;
using namespace rotorsim::exec;

namespace {

std::string temp_path(const std::string& name) { return rotorsim::test::scratch_path("flight_tmp", name); }
std::string read_file(const std::string& path) { return rotorsim::test::read_whole_file(path); }

struct Csv {
  std::map<std::string, std::size_t> column;
  std::vector<std::vector<double>> rows;
  std::vector<std::string> text_rows;
  double at(std::size_t row, const std::string& name) const { return rows[row][column.at(name)]; }
};

Csv read_csv(const std::string& path) {
  Csv c;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::stringstream hs(line);
  std::string name;
  for (std::size_t i = 0; std::getline(hs, name, ','); ++i) c.column[name] = i;
  while (std::getline(in, line)) {
    c.text_rows.push_back(line);
    std::vector<double> r;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) r.push_back(std::strtod(cell.c_str(), nullptr));
    c.rows.push_back(r);
  }
  return c;
}

RunOptions aircraft_options(double speed_kt) {
  RunOptions o;
  o.config_path = flight::test::bo105_config_path();
  o.aircraft_factory = flight::aircraft_model_factory(flight::test::reference_settings(speed_kt));
  o.lcm_none = true;
  o.mode = PacingMode::Fast;
  o.messages = stdout;
  return o;
}

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

}  // namespace

TEST(RunAircraft, FromTheTrimTheFreeAircraftHoldsItsRatesWithinHalfADegreePerSecondForOneSecond) {
  for (double speed_kt : {0.0, 17.0}) {
    RunOptions o = aircraft_options(speed_kt);
    o.duration_s = 1.0;
    o.out_path = temp_path("equilibrium.csv");
    RunSession s(o);
    const RunReport r = s.run();
    ASSERT_EQ(r.result.end, RunEnd::Completed);
    const Csv c = read_csv(o.out_path);
    ASSERT_EQ(c.rows.size(), 101u);  // frames 0, 5, ..., 500 at 100 Hz
    double p = 0, q = 0, rr = 0, du = 0, dv = 0, dw = 0;
    for (std::size_t k = 0; k < c.rows.size(); ++k) {
      p = std::max(p, std::abs(c.at(k, "p_rad_s")) * kRadToDeg);
      q = std::max(q, std::abs(c.at(k, "q_rad_s")) * kRadToDeg);
      rr = std::max(rr, std::abs(c.at(k, "r_rad_s")) * kRadToDeg);
      du = std::max(du, std::abs(c.at(k, "u_m_s") - c.at(0, "u_m_s")));
      dv = std::max(dv, std::abs(c.at(k, "v_m_s") - c.at(0, "v_m_s")));
      dw = std::max(dw, std::abs(c.at(k, "w_m_s") - c.at(0, "w_m_s")));
    }
    // The trim's rates are zero (straight flight), so the rates are the drift. Tolerance: the 0.5 deg/s.
    std::printf("free flight from the %g kt trim, 1 s in fast mode (33 states, fuselage direct, wake distortion on): "
                "max |p| %.4f, |q| %.4f, |r| %.4f deg/s (tol 0.5); velocity drift u %.2e, v %.2e, w %.2e m/s "
                "(reported); time ratio %.4f\n",
                speed_kt, p, q, rr, du, dv, dw, r.result.stats.time_ratio);
    EXPECT_LT(p, 0.5);
    EXPECT_LT(q, 0.5);
    EXPECT_LT(rr, 0.5);
  }
}

TEST(RunAircraft, InjectedLateralDoubletPublishesTheAircraftAndReplaysBitForBit) {
  RunOptions o = aircraft_options(0.0);
  o.lcm_none = false;
  o.lcm_url = "memq://";
  o.mode = PacingMode::Scaled;
  o.rate = 4.0;  // 2 s simulated in 0.5 s of wall time
  o.duration_s = 2.0;
  o.record_path = temp_path("doublet_inputs.log");
  o.out_path = temp_path("doublet_live.csv");
  RunReport live;
  std::int64_t n_state = 0, n_loads = 0;
  double thrust_mean = 0.0, root_flap_max = 0.0;
  int stations = 0;
  bool all_finite = true;
  double weight_N = 0.0;
  {
    RunSession s(o);
    ASSERT_NE(s.bridge(), nullptr);
    weight_N = s.aircraft().mass.mass_kg * s.aircraft().environment.gravity_m_s2;
    const auto& ch = s.aircraft().executive.channels;
    std::mutex m;
    struct Listener {
      std::mutex* m;
      std::int64_t *n_state, *n_loads;
      double *thrust_sum, *root_flap_max;
      int* stations;
      bool* finite;
      void state(const lcm::ReceiveBuffer*, const std::string&, const rotorsim_lcm::rotorsim_state_t* msg) {
        std::lock_guard<std::mutex> g(*m);
        ++*n_state;
        *thrust_sum += msg->main_rotor_thrust_N;
        for (double v : msg->rates_body_rad_s) *finite = *finite && std::isfinite(v);
        *finite = *finite && std::isfinite(msg->main_rotor_power_W) && std::isfinite(msg->flap_mbc_rad[1]);
      }
      void loads(const lcm::ReceiveBuffer*, const std::string&, const rotorsim_lcm::rotorsim_blade_loads_t* msg) {
        std::lock_guard<std::mutex> g(*m);
        ++*n_loads;
        *stations = msg->n_stations;
        for (int i = 0; i < msg->n_stations; ++i)
          *finite = *finite && std::isfinite(msg->flap_bending_N_m[i]) && std::isfinite(msg->torsion_N_m[i]);
        *root_flap_max = std::max(*root_flap_max, std::abs(msg->flap_bending_N_m[0]));
      }
    } listener{&m, &n_state, &n_loads, &thrust_mean, &root_flap_max, &stations, &all_finite};
    s.bridge()->lcm().subscribe(ch.state, &Listener::state, &listener);
    s.bridge()->lcm().subscribe(ch.blade_loads, &Listener::loads, &listener);
    const ControlInputs trim = s.model().initial_controls();
    std::atomic<bool> done{false};
    std::thread injector([&] {
      rotorsim_lcm::rotorsim_controls_t c{};
      c.source_id = 77;
      c.collective_pct = trim.collective_pct;
      c.longitudinal_pct = trim.longitudinal_pct;
      c.pedal_pct = trim.pedal_pct;
      c.apply_frame = -1;
      const auto t0 = std::chrono::steady_clock::now();
      for (int i = 0; !done.load(); ++i) {
        const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        c.sequence = i;
        // A lateral doublet in wall time: +-5 % of travel about the trim for 0.1 s each (0.4 s simulated).
        c.lateral_pct = trim.lateral_pct + (t < 0.1 ? 0.0 : t < 0.2 ? 5.0 : t < 0.3 ? -5.0 : 0.0);
        s.bridge()->lcm().publish(ch.controls, &c);
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
    });
    live = s.run();
    done.store(true);
    injector.join();
  }
  ASSERT_EQ(live.result.end, RunEnd::Completed);
  thrust_mean /= static_cast<double>(std::max<std::int64_t>(n_state, 1));
  std::printf("live session: %lld frames, %lld inputs received, %lld applied; LCM: %lld state and %lld blade-load "
              "messages, %d stations, all finite: %s; mean main-rotor thrust %.0f N (weight %.0f N), root flap bending "
              "up to %.0f N m\n",
              static_cast<long long>(live.result.frames), static_cast<long long>(live.result.stats.inputs_received),
              static_cast<long long>(live.inputs_recorded), static_cast<long long>(n_state),
              static_cast<long long>(n_loads), stations, all_finite ? "yes" : "NO", thrust_mean, weight_N,
              root_flap_max);
  ASSERT_GT(live.inputs_recorded, 10);
  EXPECT_GT(n_state, 150);  // 100 Hz over 2 s simulated, less what memq drops nothing of: about 200
  EXPECT_GT(n_loads, 15);   // 10 Hz
  EXPECT_EQ(stations, 4);
  EXPECT_TRUE(all_finite);
  // The real aircraft: in a near-hover the mean thrust carries the weight and the downloads, 1.059 W at the hover
  // trim (the tailplane's 1.3 % and the fuselage's 4.6 % in the rotor wake: tests/analysis/
  // test_aircraft_trim_validation.cpp c.), within 5 % over the doublet, and the blades bend (the root flap moment is
  // not zero).
  EXPECT_NEAR(thrust_mean / weight_N, 1.059, 0.05);
  EXPECT_GT(root_flap_max, 100.0);

  RunOptions r = aircraft_options(0.0);
  r.replay_path = o.record_path;
  r.out_path = temp_path("doublet_replay.csv");
  RunSession rs(r);
  const RunReport rep = rs.run();
  const Csv a = read_csv(o.out_path), b = read_csv(r.out_path);
  double lateral_range = 0.0;
  for (std::size_t k = 0; k < a.rows.size(); ++k)
    lateral_range = std::max(lateral_range, std::abs(a.at(k, "lateral_pct") - a.at(0, "lateral_pct")));
  std::printf("replay (fast) of the recorded doublet: traj.csv FNV-1a %016llx vs live %016llx, %lld vs %lld rows, "
              "lateral input range +-%.1f %%\n",
              static_cast<unsigned long long>(rep.trajectory_hash), static_cast<unsigned long long>(live.trajectory_hash),
              static_cast<long long>(rep.trajectory_rows), static_cast<long long>(live.trajectory_rows), lateral_range);
  EXPECT_GT(lateral_range, 4.9);  // the doublet did reach the aircraft
  EXPECT_EQ(rep.trajectory_hash, live.trajectory_hash);
  EXPECT_EQ(read_file(o.out_path), read_file(r.out_path));
  EXPECT_EQ(rep.result.frames, live.result.frames);

  // The same log with the aircraft trimmed elsewhere is another trajectory: refused by the fingerprint.
  RunOptions other = aircraft_options(5.0);
  other.replay_path = o.record_path;
  const std::string msg = rotorsim::test::input_error_message([&] { RunSession x(other); });
  EXPECT_NE(msg.find("fingerprint"), std::string::npos) << msg;
}

namespace {
// Flies the aircraft and, at frame `at`, puts a finite but absurd torsion rate into its state: the real
// aircraft_step then meets non-finite loads and throws DivergenceError.
class PoisonedAt final : public FrameModel {
 public:
  PoisonedAt(std::unique_ptr<FrameModel> inner, std::int64_t at) : inner_(std::move(inner)), at_(at) {}
  std::string_view name() const override { return inner_->name(); }
  ControlInputs initial_controls() const override { return inner_->initial_controls(); }
  void reset() override {
    inner_->reset();
    k_ = 0;
  }
  void step(const ControlInputs& u, double t, double dt) override {
    if (k_++ == at_) {
      std::vector<double> x = inner_->state_snapshot();
      x[26 + 18 * 4 + 12] = 1e200;  // rotor.modal.q_dot[torsion 1, blade 1]
      inner_->restore_state(x);
    }
    inner_->step(u, t, dt);
  }
  void outputs(VehicleOutputs& y) const override { inner_->outputs(y); }
  std::string state_label(std::size_t i) const override { return inner_->state_label(i); }

 private:
  std::size_t do_state_size() const override { return inner_->state_size(); }
  void do_save_state(std::span<double> x) const override { inner_->save_state(x); }
  void do_restore_state(std::span<const double> x) override { inner_->restore_state(x); }
  std::unique_ptr<FrameModel> inner_;
  std::int64_t at_, k_ = 0;
};
}  // namespace

TEST(RunAircraft, ADivergenceStopsTheRunWithFlushedRecordsAndADump) {
  RunOptions o = aircraft_options(0.0);
  const ModelFactory real = o.aircraft_factory;
  o.aircraft_factory = [real](const config::AircraftConfig& c, std::FILE* f) {
    ModelBuild b = real(c, f);
    b.model = std::make_unique<PoisonedAt>(std::move(b.model), 251);
    return b;
  };
  o.duration_s = 2.0;
  o.scenario_path = temp_path("diverge_scenario.yaml");
  std::ofstream(o.scenario_path) << "scenario:\n  description: two lateral steps before the divergence\n"
                                    "  controls: relative_to_initial\n  events:\n"
                                    "    - {time_s: 0.2, lateral_pct: 5.0}\n    - {time_s: 0.4, lateral_pct: 0.0}\n";
  o.record_path = temp_path("diverge_inputs.log");
  o.out_path = temp_path("diverge.csv");
  std::remove((o.out_path + ".divergence.txt").c_str());
  RunSession s(o);
  const RunReport r = s.run();
  std::printf("%s", format_summary(r, o.mode).c_str());
  ASSERT_EQ(r.result.end, RunEnd::Diverged);
  EXPECT_EQ(r.result.frames, 251);  // frames 0..250 completed, frame 251 diverged
  EXPECT_NE(r.result.abort_reason.find("non-finite"), std::string::npos) << r.result.abort_reason;
  EXPECT_EQ(r.divergence_dump_path, o.out_path + ".divergence.txt");
  // Records flushed: the input log is complete (its end line names the frame and the reason) and every trajectory
  // row, up to the last completed frame, is finite.
  const std::string log = read_file(o.record_path);
  EXPECT_NE(log.find("end 251 diverged"), std::string::npos) << log.substr(log.size() > 200 ? log.size() - 200 : 0);
  const Csv c = read_csv(o.out_path);
  ASSERT_FALSE(c.rows.empty());
  EXPECT_EQ(c.at(c.rows.size() - 1, "frame"), 250.0);
  for (const std::string& row : c.text_rows) {
    EXPECT_EQ(row.find("nan"), std::string::npos) << row;
    EXPECT_EQ(row.find("inf"), std::string::npos) << row;
  }
  // The dump: what diverged, the controls of the failed step, the last inputs, the state with its labels.
  const std::string dump = read_file(r.divergence_dump_path);
  std::printf("dump %s: %zu bytes; head:\n%s\n", r.divergence_dump_path.c_str(), dump.size(),
              dump.substr(0, std::min<std::size_t>(dump.size(), 900)).c_str());
  EXPECT_NE(dump.find("diverged_in_frame 251"), std::string::npos);
  EXPECT_NE(dump.find("controls_of_the_failed_step_pct"), std::string::npos);
  EXPECT_NE(dump.find("input 0 "), std::string::npos);        // the trim controls, applied at frame 0
  EXPECT_NE(dump.find("input 100 0 1 "), std::string::npos);  // the scenario's events: frame, sequence, source 1
  EXPECT_NE(dump.find("input 200 1 1 "), std::string::npos);
  EXPECT_NE(dump.find("state 0 "), std::string::npos);
  EXPECT_NE(dump.find("rotor.modal.q_dot[torsion 1, blade 1]"), std::string::npos);
}
