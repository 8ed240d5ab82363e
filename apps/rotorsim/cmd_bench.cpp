// `rotorsim bench` (issue 17 item 1, docs/bench_cli.md): the time ratio of the trimmed aircraft for every
// combination of inflow states x fuselage panels x airspeed (our Fig. 18 of the paper). Per combination: the ROBIN
// fuselage mesh of that panel count generated (panel::make_robin_mesh, in body axes as meshes/bo105_fuselage.obj
// was made), the aircraft built (config::build_aircraft_options: the fuselage operator; AircraftModel: the blade
// modes), trimmed (analysis::trim_aircraft), then flown in fast mode with aircraft_step for --seconds from the
// trim with the trimmed controls held, each frame's aircraft_step timed with steady_clock. time_ratio = the summed
// frame times / the simulated time; the start-up (mesh, operator, modes, trim) is timed apart from it.
// Pinning the process to one core is the user's job (taskset -c 0): the command says on which CPU it ran.
#include "aircraft_cli.hpp"
#include "command_registry.hpp"
#include "data_paths.hpp"
#include "python_tools.hpp"

#include "rotorsim/aircraft/aircraft_model.hpp"
#include "rotorsim/analysis/aircraft_trim.hpp"
#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/config/aircraft_options.hpp"
#include "rotorsim/config/fuselage_flow_build.hpp"
#include "rotorsim/config/mesh_file.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"
#include "rotorsim/panel/robin.hpp"

#include <fmt/format.h>

#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace rotorsim::cli {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The generator's range (panel::make_robin_mesh: 100..2500 faces); 0 = the fuselage interaction off.
constexpr int kMinPanels = 100, kMaxPanels = 2500;
constexpr double kMaxSpeed_kt = 200.0, kMaxSeconds = 600.0;
constexpr std::size_t kMaxListItems = 20;
constexpr int kMaxInterleaveRounds = 1000;
// The Peters-He presets of inflow/state_set.hpp, and 3 = (M, P) = (1, 1) (the three Pitt-Peters-like states
// lambda_0, lambda_1c, lambda_1s: N(1, 1) = 1 + 2 x 1), which is not a preset: the bench builds the aircraft
// with the 15-state preset and sets M = P = 1 in its options before the model is made.
constexpr int kStateCounts[] = {3, 15, 33, 47, 62, 96};

[[noreturn]] void bad_option(const std::string& option, const std::string& expected, const std::string& got) {
  throw InputError(fmt::format("rotorsim bench: {}: expected {}, got {}", option, expected, got));
}

bool parse_double(const std::string& text, double& v) {
  const char* s = text.c_str();
  char* end = nullptr;
  errno = 0;
  v = std::strtod(s, &end);
  return !text.empty() && end != s && *end == '\0' && errno != ERANGE && std::isfinite(v);
}

// A comma-separated list: at least one item, no empty item, at most kMaxListItems.
std::vector<std::string> split_list(const std::string& option, const std::string& text, const std::string& what) {
  std::vector<std::string> items;
  std::size_t from = 0;
  while (true) {
    const auto comma = text.find(',', from);
    items.push_back(text.substr(from, comma == std::string::npos ? std::string::npos : comma - from));
    if (comma == std::string::npos) break;
    from = comma + 1;
  }
  for (const std::string& s : items)
    if (s.empty()) bad_option(option, "a comma-separated list of " + what, "'" + text + "' (an empty item)");
  if (items.size() > kMaxListItems)
    bad_option(option, fmt::format("at most {} items of {}", kMaxListItems, what), fmt::format("{} items", items.size()));
  return items;
}

std::vector<int> parse_int_list(const std::string& option, const std::string& text, const std::string& what,
                                bool (*allowed)(int)) {
  std::vector<int> v;
  for (const std::string& s : split_list(option, text, what)) {
    double d = 0.0;
    if (!parse_double(s, d) || std::floor(d) != d || std::abs(d) > 1e6 || s.find_first_not_of("0123456789") != std::string::npos)
      bad_option(option, "a comma-separated list of " + what, "'" + s + "' in '" + text + "'");
    if (!allowed(static_cast<int>(d))) bad_option(option, "a comma-separated list of " + what, "'" + s + "' in '" + text + "'");
    v.push_back(static_cast<int>(d));
  }
  return v;
}

std::vector<double> parse_speed_list(const std::string& text) {
  const std::string what = fmt::format("airspeeds in kt, each a finite number in [0, {:g}]", kMaxSpeed_kt);
  std::vector<double> v;
  for (const std::string& s : split_list("--speeds-kt", text, what)) {
    double d = 0.0;
    if (!parse_double(s, d) || d < 0.0 || d > kMaxSpeed_kt) bad_option("--speeds-kt", "a comma-separated list of " + what,
                                                                      "'" + s + "' in '" + text + "'");
    v.push_back(d);
  }
  return v;
}

bool allowed_states(int n) { return std::find(std::begin(kStateCounts), std::end(kStateCounts), n) != std::end(kStateCounts); }
bool allowed_panels(int n) { return n == 0 || (n >= kMinPanels && n <= kMaxPanels); }

// ---- the machine ----------------------------------------------------------------------------------------------
struct Machine {
  std::string cpu_model;
  int cpus_allowed = 0;  // in the process's affinity mask: 1 when pinned (taskset -c N)
  int cpu_at_start = -1;
  double load_1min = -1.0;
};

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  return "unknown";
}

double load_average() {
  double l[1] = {-1.0};
  return ::getloadavg(l, 1) == 1 ? l[0] : -1.0;
}

Machine probe_machine() {
  Machine m;
  m.cpu_model = cpu_model();
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof set, &set) == 0) m.cpus_allowed = CPU_COUNT(&set);
  m.cpu_at_start = ::sched_getcpu();
  m.load_1min = load_average();
  return m;
}

// ---- one combination ------------------------------------------------------------------------------------------
struct Row {
  int states = 0, panels = 0;
  double speed_kt = 0.0;
  std::string fuselage;  // off | direct | neumann: what was built
  std::size_t actual_panels = 0;  // after the loader's checks (warped quads split into triangles)
  double mesh_s = 0, operator_s = 0, modes_s = 0, trim_s = 0;  // start-up stages, wall clock
  double startup_s = std::numeric_limits<double>::quiet_NaN();
  // The same stages in the process's CPU time (steady under load, where the wall clock waits for the core).
  double mesh_cpu_s = 0, operator_cpu_s = 0, modes_cpu_s = 0, trim_cpu_s = 0;
  double startup_cpu_s = std::numeric_limits<double>::quiet_NaN();
  // --interleave: the flight continued in blocks alternating with the other panel counts' (see interleave()).
  double ilv_min_us = std::numeric_limits<double>::quiet_NaN(), ilv_median_us = ilv_min_us, ilv_ratio = ilv_min_us;
  int ilv_blocks = 0;
  long frames = 0;
  double simulated_s = 0, compute_s = 0;
  double time_ratio = std::numeric_limits<double>::quiet_NaN();
  // The thread's CPU time over the flight loop / simulated: what the loop cost when it ran, without the time other
  // processes held the core (on an idle pinned core the two ratios agree).
  double cpu_time_ratio = std::numeric_limits<double>::quiet_NaN();
  double p50_us = std::numeric_limits<double>::quiet_NaN(), p99_us = p50_us, mean_us = p50_us, max_us = p50_us;
  int trim_iterations = 0;
  int states_built = 0;  // the Peters-He state count of the model as built (set.total())
  int cpu_start = -1, cpu_end = -1;
  double load_1min = -1.0;
  std::string status = "ok";  // ok | trim_failed | diverged
  std::string message;
};

double thread_cpu_s() {
  timespec ts{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
// The process's CPU time (all threads: the operator build runs on every core the mask allows).
double process_cpu_s() {
  timespec ts{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Nearest-rank percentile of sorted values: the smallest value with at least p % of them at or below it.
double percentile(const std::vector<double>& sorted, double p) {
  const auto n = sorted.size();
  const auto rank = static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(n)));
  return sorted[std::min(n - 1, rank == 0 ? 0 : rank - 1)];
}

// A trimmed aircraft kept after its row for --interleave (the workspace refers to the model: stable addresses).
struct Flight {
  std::unique_ptr<aircraft::AircraftModel> model;
  std::unique_ptr<aircraft::AircraftState> state;
  std::unique_ptr<aircraft::AircraftWorkspace> ws;
  aircraft::PilotControls controls;
  std::size_t row = 0;  // its row in the results
};

// The trim of every combination: KINSOL with the Jacobian re-formed every 10 iterations (modified Newton; KINSOL
// re-forms it earlier when the line search fails) instead of at each: the same convergence test (every scaled
// residual below the tolerance at a periodic march), about 20 % fewer frames at 80 kt.
// tests/analysis/test_trim_jacobian_reuse.cpp shows the result within the trim tolerance of the full Newton's.
constexpr int kBenchTrimJacobianReuse = 10;

struct Plan {
  const config::AircraftConfig* cfg = nullptr;
  config::AircraftSwitches switches;
  std::string fuselage_method;  // for panels > 0
  double robin_scale_m = 0.0;   // metres per ROBIN unit
  Eigen::Vector3d hub_body_m = Eigen::Vector3d::Zero();
  std::filesystem::path mesh_dir;
  double seconds = 5.0;
  bool keep_flights = false;  // --interleave: keep each trimmed aircraft (run_combination's `kept`)
};

// The temporary mesh directory, removed however the command ends.
struct TempDir {
  std::filesystem::path path;
  ~TempDir() {
    std::error_code ec;
    if (!path.empty()) std::filesystem::remove_all(path, ec);
  }
};

Row run_combination(const Plan& plan, int states, int panels, double speed_kt, std::vector<double>& frame_s,
                    std::unique_ptr<Flight>* kept) {
  Row row;
  row.states = states;
  row.panels = panels;
  row.speed_kt = speed_kt;
  row.load_1min = load_average();
  config::AircraftConfig cfg = *plan.cfg;
  config::AircraftSwitches sw = plan.switches;
  sw.inflow_states = states == 3 ? 15 : states;

  // 1. The mesh: the ROBIN body of about `panels` faces in body axes, written to a temporary OBJ that replaces the
  //    file's mesh (its transform made the identity: the mesh is already in body axes and metres).
  auto t = Clock::now();
  double c = process_cpu_s();
  const auto cpu_since = [&c] {
    const double now = process_cpu_s(), d = now - c;
    c = now;
    return d;
  };
  if (panels == 0) {
    sw.fuselage = "off";
  } else {
    sw.fuselage = plan.fuselage_method;
    panel::RobinMeshInfo info;
    const panel::SurfaceMesh robin = panel::make_robin_mesh(panels, plan.robin_scale_m, &info);
    const panel::SurfaceMesh body = panel::robin_mesh_in_body_axes(robin, plan.robin_scale_m, plan.hub_body_m);
    const std::filesystem::path obj = plan.mesh_dir / fmt::format("robin_{}.obj", panels);
    config::write_obj(body, obj.string(),
                      {fmt::format("rotorsim bench: the ROBIN body, {} faces ({} x {}), {} m per unit R, hub estimate at "
                                   "({}, {}, {}) m, body axes", info.n_faces, info.n_axial, info.n_around, plan.robin_scale_m,
                                   plan.hub_body_m.x(), plan.hub_body_m.y(), plan.hub_body_m.z())});
    cfg.fuselage_mesh.mesh_path = obj.string();
    cfg.fuselage_mesh.scale = 1.0;
    cfg.fuselage_mesh.rotation_rad.setZero();
    cfg.fuselage_mesh.translation_m.setZero();
  }
  row.mesh_s = seconds_since(t);
  row.mesh_cpu_s = cpu_since();

  // 2. The options: the fuselage operator is built here (mesh read, checks, source body, rotor-plane operator).
  t = Clock::now();
  cpu_since();
  config::AircraftBuild build = config::build_aircraft_options(cfg, sw);
  if (states == 3) {
    build.options.main_rotor.peters_he.max_harmonic = 1;
    build.options.main_rotor.peters_he.max_power = 1;
  }
  row.operator_s = seconds_since(t);
  row.operator_cpu_s = cpu_since();
  row.fuselage = build.fuselage_method;
  row.actual_panels = build.fuselage_panels;

  // 3. The model: the blade modes are solved here (and the L-B and Peters-He constants made).
  t = Clock::now();
  cpu_since();
  auto flight = std::make_unique<Flight>();
  flight->model = std::make_unique<aircraft::AircraftModel>(build.options);
  const aircraft::AircraftModel& model = *flight->model;
  row.modes_s = seconds_since(t);
  row.modes_cpu_s = cpu_since();
  row.states_built = model.rotor->peters_he ? model.rotor->peters_he->set.total() : 0;
  const double dt = model.dt_s();
  row.frames = std::max(1L, std::lround(std::ceil(plan.seconds / dt - 1e-9)));
  row.simulated_s = static_cast<double>(row.frames) * dt;

  // 4. The trim, then the flight from it with the trimmed controls held, in still air.
  flight->state = std::make_unique<aircraft::AircraftState>(aircraft::make_aircraft_state(model, {}));
  flight->ws = std::make_unique<aircraft::AircraftWorkspace>(model);
  aircraft::AircraftState& state = *flight->state;
  aircraft::AircraftWorkspace& ws = *flight->ws;
  analysis::FlightCondition condition;
  condition.airspeed_m_s = math::kt_to_m_s(speed_kt);
  analysis::AircraftTrimOptions trim_options;
  trim_options.max_setup_calls = kBenchTrimJacobianReuse;
  t = Clock::now();
  cpu_since();
  analysis::AircraftTrimResult trim;
  try {
    trim = analysis::trim_aircraft(model, condition, trim_options, {}, state, ws);
  } catch (const InputError& e) {
    row.trim_s = seconds_since(t);
    row.trim_cpu_s = cpu_since();
    row.status = "trim_failed";
    row.message = e.what();
    return row;
  } catch (const DivergenceError& e) {
    row.trim_s = seconds_since(t);
    row.trim_cpu_s = cpu_since();
    row.status = "diverged";
    row.message = std::string("in the trim: ") + e.what();
    return row;
  }
  row.trim_s = seconds_since(t);
  row.trim_cpu_s = cpu_since();
  row.trim_iterations = trim.iterations;
  row.startup_s = row.mesh_s + row.operator_s + row.modes_s + row.trim_s;
  row.startup_cpu_s = row.mesh_cpu_s + row.operator_cpu_s + row.modes_cpu_s + row.trim_cpu_s;

  const aircraft::PilotControls controls = trim.point.controls;
  const Eigen::Vector3d still_air = Eigen::Vector3d::Zero();
  frame_s.assign(static_cast<std::size_t>(row.frames), 0.0);  // before the loop: nothing allocated in it
  row.cpu_start = ::sched_getcpu();
  const double cpu0 = thread_cpu_s();
  long n = 0;
  try {
    for (; n < row.frames; ++n) {
      const auto t0 = Clock::now();
      aircraft::aircraft_step(model, controls, still_air, dt, state, ws);
      frame_s[static_cast<std::size_t>(n)] = std::chrono::duration<double>(Clock::now() - t0).count();
    }
  } catch (const DivergenceError& e) {
    row.status = "diverged";
    row.message = fmt::format("at t = {:.4f} s (frame {}): {}", static_cast<double>(n) * dt, n, e.what());
    return row;
  }
  const double cpu_loop_s = thread_cpu_s() - cpu0;
  row.cpu_end = ::sched_getcpu();
  row.cpu_time_ratio = cpu_loop_s / row.simulated_s;
  double sum = 0.0;
  for (double s : frame_s) sum += s;
  row.compute_s = sum;
  row.time_ratio = sum / row.simulated_s;
  row.mean_us = 1e6 * sum / static_cast<double>(row.frames);
  std::sort(frame_s.begin(), frame_s.end());
  row.p50_us = 1e6 * percentile(frame_s, 50.0);
  row.p99_us = 1e6 * percentile(frame_s, 99.0);
  row.max_us = 1e6 * frame_s.back();
  if (plan.keep_flights && kept != nullptr) {
    flight->controls = controls;
    *kept = std::move(flight);
  }
  return row;
}

// --interleave ROUNDS: the kept flights of one state count and speed (every panel count) continue in turn, a block
// of kInterleaveFrames frames each per round, the starting flight rotated each round, each block timed by the
// thread's CPU time. Load raises a block's time and never lowers it, and whatever load there is falls on all the
// panel counts alike (they alternate every 0.1 s of flight), so the minimum over the rounds per frame is the
// figure compared; the ratio is that of the panel count over that of the panels-0 flight (the fuselage interaction
// off). The flights keep their trimmed controls in still air, continuing from the end of their timed flight.
constexpr int kInterleaveFrames = 50;
void interleave(std::vector<Flight*>& group, std::vector<Row>& rows, int rounds) {
  const std::size_t n = group.size();
  std::vector<std::vector<double>> block_us(n);
  std::vector<char> alive(n, 1);
  const Eigen::Vector3d still_air = Eigen::Vector3d::Zero();
  for (auto& b : block_us) b.reserve(static_cast<std::size_t>(rounds));
  for (int r = 0; r < rounds; ++r)
    for (std::size_t q = 0; q < n; ++q) {
      const std::size_t i = (q + static_cast<std::size_t>(r)) % n;
      if (!alive[i]) continue;
      Flight& f = *group[i];
      const double dt = f.model->dt_s();
      const double c0 = thread_cpu_s();
      try {
        for (int k = 0; k < kInterleaveFrames; ++k) aircraft::aircraft_step(*f.model, f.controls, still_air, dt, *f.state, *f.ws);
      } catch (const DivergenceError& e) {
        alive[i] = 0;
        Row& row = rows[f.row];
        row.status = "diverged";
        row.message = std::string("in the interleaved flight: ") + e.what();
        continue;
      }
      block_us[i].push_back(1e6 * (thread_cpu_s() - c0) / kInterleaveFrames);
    }
  double off_us = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < n; ++i) {
    Row& row = rows[group[i]->row];
    if (!alive[i] || block_us[i].empty()) continue;
    std::vector<double> b = block_us[i];
    std::sort(b.begin(), b.end());
    row.ilv_blocks = static_cast<int>(b.size());
    row.ilv_min_us = b.front();
    row.ilv_median_us = percentile(b, 50.0);
    if (row.panels == 0) off_us = row.ilv_min_us;
  }
  for (std::size_t i = 0; i < n; ++i) {
    Row& row = rows[group[i]->row];
    if (std::isfinite(row.ilv_min_us)) row.ilv_ratio = row.ilv_min_us / off_us;
  }
}

// ---- outputs --------------------------------------------------------------------------------------------------
std::string num(double v, const char* format) { return std::isfinite(v) ? fmt::format(fmt::runtime(format), v) : "nan"; }
std::string json_number(double v) { return std::isfinite(v) ? fmt::format("{:.8g}", v) : "null"; }
std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    if (c == '\n') {
      o += "\\n";
      continue;
    }
    o += c;
  }
  return o + "\"";
}

// The seven columns first (exactly), then ours.
constexpr const char* kCsvHeader =
    "states,panels,speed_kt,time_ratio,frame_p50_us,frame_p99_us,startup_s,actual_panels,fuselage,mesh_s,operator_s,"
    "modes_s,trim_s,trim_iterations,frames,simulated_s,compute_s,frame_mean_us,frame_max_us,cpu_time_ratio,cpu_start,cpu_end,load_1min,"
    "states_built,mesh_cpu_s,operator_cpu_s,modes_cpu_s,trim_cpu_s,startup_cpu_s,interleaved_min_frame_us,"
    "interleaved_median_frame_us,interleaved_ratio_to_off,interleaved_blocks,status";

std::string csv_line(const Row& r) {
  return fmt::format("{},{},{:g},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}", r.states, r.panels, r.speed_kt,
                     num(r.time_ratio, "{:.6f}"), num(r.p50_us, "{:.3f}"), num(r.p99_us, "{:.3f}"), num(r.startup_s, "{:.4f}"),
                     r.actual_panels, r.fuselage, num(r.mesh_s, "{:.4f}"), num(r.operator_s, "{:.4f}"),
                     num(r.modes_s, "{:.4f}"), num(r.trim_s, "{:.4f}"), r.trim_iterations, r.frames,
                     num(r.simulated_s, "{:.4f}"), num(r.compute_s, "{:.7g}"), num(r.mean_us, "{:.3f}"),
                     num(r.max_us, "{:.3f}"), num(r.cpu_time_ratio, "{:.6f}"), r.cpu_start, r.cpu_end, num(r.load_1min, "{:.2f}"), r.states_built,
                     num(r.mesh_cpu_s, "{:.4f}"), num(r.operator_cpu_s, "{:.4f}"), num(r.modes_cpu_s, "{:.4f}"),
                     num(r.trim_cpu_s, "{:.4f}"), num(r.startup_cpu_s, "{:.4f}"), num(r.ilv_min_us, "{:.3f}"),
                     num(r.ilv_median_us, "{:.3f}"), num(r.ilv_ratio, "{:.5f}"), r.ilv_blocks, r.status);
}

struct Header {
  std::string config;
  const Machine* machine;
  const aircraft::AircraftOptions* options;  // of the first combination built (the switches' common part)
  double seconds;
  double total_s;
  int interleave_rounds;
};

void print_table(const Header& h, const std::vector<Row>& rows) {
  const Machine& m = *h.machine;
  fmt::print("rotorsim bench: {} on {} (CPU {} at the start, {} CPU{} allowed{}), load average {:.2f} at the start\n", h.config,
             m.cpu_model, m.cpu_at_start, m.cpus_allowed, m.cpus_allowed == 1 ? "" : "s",
             m.cpus_allowed == 1 ? ": pinned" : ": NOT pinned, use taskset -c 0", m.load_1min);
  fmt::print("  fast mode, aircraft_step alone timed per frame (steady_clock), {:g} s flown from each trim; time ratio = "
             "compute / simulated (cpu_ratio: the thread's CPU time instead); start-up = mesh + operator + modes + trim\n", h.seconds);
  if (h.interleave_rounds > 0)
    fmt::print("  interleaved: per state count and speed, the flights of every panel count continued in turn, {} rounds of {} "
               "frames each, each block timed by the thread's CPU time; ilv_us = the fastest block per frame, ilv_ratio = "
               "that / the same with the fuselage off (panels 0)\n", h.interleave_rounds, kInterleaveFrames);
  fmt::print("  {:>6} {:>6} {:>8} {:>10} {:>10} {:>9} {:>9} {:>9} {:>9} {:>7} {:>7} {:>8} {:>7} {:>7} {:>8} {:>9} {:>5} {:>5} {}\n",
             "states", "panels", "speed_kt", "time_ratio", "cpu_ratio", "p50_us", "p99_us", "startup_s", "start_cpu", "actual",
             "mesh_s", "operator", "modes_s", "trim_s", "ilv_us", "ilv_ratio", "cpu", "load", "status");
  for (const Row& r : rows)
    fmt::print("  {:>6} {:>6} {:>8g} {:>10} {:>10} {:>9} {:>9} {:>9} {:>9} {:>7} {:>7} {:>8} {:>7} {:>7} {:>8} {:>9} {:>5} {:>5} {}\n",
               r.states, r.panels, r.speed_kt, num(r.time_ratio, "{:.5f}"), num(r.cpu_time_ratio, "{:.5f}"), num(r.p50_us, "{:.2f}"),
               num(r.p99_us, "{:.2f}"), num(r.startup_s, "{:.3f}"), num(r.startup_cpu_s, "{:.3f}"), r.actual_panels,
               num(r.mesh_s, "{:.3f}"), num(r.operator_s, "{:.3f}"), num(r.modes_s, "{:.3f}"), num(r.trim_s, "{:.3f}"),
               num(r.ilv_min_us, "{:.2f}"), num(r.ilv_ratio, "{:.4f}"),
               r.cpu_start == r.cpu_end ? std::to_string(r.cpu_start) : fmt::format("{}>{}", r.cpu_start, r.cpu_end),
               num(r.load_1min, "{:.2f}"), r.status == "ok" ? r.status : r.status + ": " + r.message);
  fmt::print("  (panels: asked; actual: after the loader split the warped quads; start_cpu: the start-up in the process's CPU "
             "time; {:.1f} s in all)\n", h.total_s);
}

void print_json(const Header& h, const std::vector<Row>& rows) {
  const Machine& m = *h.machine;
  const aircraft::AircraftOptions& o = *h.options;
  std::string s = "{\n";
  s += fmt::format("  \"config\": {}, \"seconds\": {}, \"total_s\": {}, \"interleave_rounds\": {}, \"interleave_frames\": {},\n",
                   json_string(h.config), json_number(h.seconds), json_number(h.total_s), h.interleave_rounds, kInterleaveFrames);
  s += fmt::format("  \"machine\": {{\"cpu_model\": {}, \"cpus_allowed\": {}, \"pinned\": {}, \"cpu_at_start\": {}, "
                   "\"load_1min\": {}}},\n", json_string(m.cpu_model), m.cpus_allowed, m.cpus_allowed == 1 ? "true" : "false",
                   m.cpu_at_start, json_number(m.load_1min));
  s += fmt::format("  \"model\": {{\"elements\": {}, \"blades\": {}, \"modes_per_dof\": [{}, {}, {}], \"wake_distortion\": {}, "
                   "\"dt_s\": {}}},\n", o.main_rotor.n_elements, o.main_rotor.peters_he.n_blades, o.main_rotor.modes_per_dof[0],
                   o.main_rotor.modes_per_dof[1], o.main_rotor.modes_per_dof[2],
                   o.main_rotor.peters_he.distortion.enabled ? "true" : "false", json_number(o.main_rotor.dt_s));
  s += "  \"runs\": [";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    s += i ? ",\n    {" : "\n    {";
    s += fmt::format("\"states\": {}, \"panels\": {}, \"speed_kt\": {}, \"time_ratio\": {}, \"frame_p50_us\": {}, "
                     "\"frame_p99_us\": {}, \"startup_s\": {}, ", r.states, r.panels, json_number(r.speed_kt),
                     json_number(r.time_ratio), json_number(r.p50_us), json_number(r.p99_us), json_number(r.startup_s));
    s += fmt::format("\"startup\": {{\"mesh_s\": {}, \"operator_s\": {}, \"modes_s\": {}, \"trim_s\": {}}}, ",
                     json_number(r.mesh_s), json_number(r.operator_s), json_number(r.modes_s), json_number(r.trim_s));
    s += fmt::format("\"startup_cpu_s\": {}, \"startup_cpu\": {{\"mesh_s\": {}, \"operator_s\": {}, \"modes_s\": {}, \"trim_s\": {}}}, ",
                     json_number(r.startup_cpu_s), json_number(r.mesh_cpu_s), json_number(r.operator_cpu_s),
                     json_number(r.modes_cpu_s), json_number(r.trim_cpu_s));
    s += fmt::format("\"interleaved\": {{\"min_frame_us\": {}, \"median_frame_us\": {}, \"ratio_to_off\": {}, \"blocks\": {}}}, ",
                     json_number(r.ilv_min_us), json_number(r.ilv_median_us), json_number(r.ilv_ratio), r.ilv_blocks);
    s += fmt::format("\"actual_panels\": {}, \"fuselage\": {}, \"trim_iterations\": {}, \"frames\": {}, \"simulated_s\": {}, "
                     "\"compute_s\": {}, \"frame_mean_us\": {}, \"frame_max_us\": {}, \"cpu_time_ratio\": {}, \"cpu_start\": {}, \"cpu_end\": {}, "
                     "\"load_1min\": {}, \"states_built\": {}, \"status\": {}, \"message\": {}}}",
                     r.actual_panels, json_string(r.fuselage), r.trim_iterations, r.frames, json_number(r.simulated_s),
                     json_number(r.compute_s), json_number(r.mean_us), json_number(r.max_us), json_number(r.cpu_time_ratio), r.cpu_start, r.cpu_end,
                     json_number(r.load_1min), r.states_built, json_string(r.status), json_string(r.message));
  }
  s += "\n  ]\n}\n";
  std::fputs(s.c_str(), stdout);
  std::fflush(stdout);
}

// ---- the command ----------------------------------------------------------------------------------------------
struct BenchOptions {
  std::string config, states = "3,15,33,47,62,96", panels = "0,100,300,625,900,1600", speeds_kt = "0,80", seconds = "5";
  std::string interleave = "0";
  std::string out, plot;
  bool json = false;
  std::shared_ptr<AircraftSwitchArgs> switches = std::make_shared<AircraftSwitchArgs>();
};

void run_bench(const BenchOptions& o) {
  const auto t_all = Clock::now();
  // 1. Options that need no model.
  const std::vector<int> states = parse_int_list("--states", o.states, "inflow state counts, each 3, 15, 33, 47, 62 or 96",
                                                 allowed_states);
  const std::vector<int> panels = parse_int_list(
      "--panels", o.panels, fmt::format("panel counts, each 0 (fuselage off) or an integer in [{}, {}]", kMinPanels, kMaxPanels),
      allowed_panels);
  const std::vector<double> speeds = parse_speed_list(o.speeds_kt);
  Plan plan;
  {
    const std::string what = fmt::format("a finite time in (0, {:g}] s", kMaxSeconds);
    double s = 0.0;
    if (!parse_double(o.seconds, s)) bad_option("--seconds", what, "'" + o.seconds + "'");
    if (!(s > 0.0 && s <= kMaxSeconds)) bad_option("--seconds", what, fmt::format("{:g}", s));
    plan.seconds = s;
  }
  int interleave_rounds = 0;
  {
    const std::string what = fmt::format("a whole number of rounds in [0, {}] (0: off)", kMaxInterleaveRounds);
    double r = 0.0;
    if (!parse_double(o.interleave, r) || o.interleave.find_first_not_of("0123456789") != std::string::npos)
      bad_option("--interleave", what, "'" + o.interleave + "'");
    if (!(r >= 0.0 && r <= kMaxInterleaveRounds)) bad_option("--interleave", what, fmt::format("{:g}", r));
    interleave_rounds = static_cast<int>(r);
    plan.keep_flights = interleave_rounds > 0;
  }
  if (o.json && !o.out.empty())
    throw InputError("rotorsim bench: --json and --out: expected at most one of them (JSON on stdout or a CSV file), got both");
  if (!o.plot.empty() && o.out.empty())
    throw InputError("rotorsim bench: --plot: expected with --out (the CSV it plots), got it alone");
  plan.switches = o.switches->switches();
  const bool any_body = std::any_of(panels.begin(), panels.end(), [](int p) { return p > 0; });
  if (plan.switches.fuselage == "off" && any_body)
    bad_option("--fuselage", "direct or neumann (the method of the panel counts > 0; --panels 0 is the fuselage off)",
               fmt::format("off with --panels {}", o.panels));
  if (!o.out.empty()) {
    std::FILE* f = std::fopen(o.out.c_str(), "a");  // refused now, not after the runs; kept until the end
    if (!f) bad_option("--out", "a writable file", fmt::format("'{}' (cannot open it for writing)", o.out));
    std::fclose(f);
  }
  const std::string config_path = o.config.empty() ? shipped_data("config/bo105.yaml").string() : o.config;

  // 2. The configuration and the machine.
  const config::AircraftConfig cfg = config::load_aircraft_config(config_path);
  plan.cfg = &cfg;
  plan.fuselage_method = plan.switches.fuselage.empty() ? cfg.fuselage_mesh.method : plan.switches.fuselage;
  if (plan.fuselage_method == "off") plan.fuselage_method = "direct";  // the file's "off" (panels > 0 ask for a body)
  plan.hub_body_m = cfg.main_rotor.hub_position_m;
  if (any_body) {
    // The generated body has the length of the file's fuselage mesh (ROBIN: 2 units of R long): 8.56 m, 4.28 m per
    // unit, for config/bo105.yaml, i.e. meshes/bo105_fuselage.obj's generator settings (meshes/README.md).
    const panel::SurfaceMesh m = config::load_mesh(cfg.fuselage_mesh.mesh_path, config::mesh_transform(cfg.fuselage_mesh));
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Eigen::Vector3d& v : m.vertices) {
      lo = std::min(lo, v.x());
      hi = std::max(hi, v.x());
    }
    plan.robin_scale_m = 0.5 * (hi - lo);
    if (!(plan.robin_scale_m > 0.0 && std::isfinite(plan.robin_scale_m)))
      throw InputError(fmt::format("rotorsim bench: {}: fuselage_mesh: expected a mesh of positive length along body x, got {:g} m",
                                   config_path, hi - lo));
  }
  TempDir tmp;
  tmp.path = std::filesystem::temp_directory_path() / fmt::format("rotorsim_bench_{}", ::getpid());
  std::filesystem::create_directories(tmp.path);
  plan.mesh_dir = tmp.path;

  const Machine machine = probe_machine();
  fmt::print(stderr, "rotorsim bench: {} ({}), CPU {} of {} allowed, load average {:.2f}\n", config_path, machine.cpu_model,
             machine.cpu_at_start, machine.cpus_allowed, machine.load_1min);
  if (machine.cpus_allowed != 1)
    fmt::print(stderr, "rotorsim bench: note: not pinned to one core ({} CPUs allowed): run it as `taskset -c 0 rotorsim bench "
               "...` for the one-core figures\n", machine.cpus_allowed);
  if (machine.load_1min > 1.0)
    fmt::print(stderr, "rotorsim bench: WARNING: the load average is {:.2f} (> 1): other work shares the CPUs and the times "
               "will be high and noisy\n", machine.load_1min);
  if (any_body)
    fmt::print(stderr, "rotorsim bench: ROBIN bodies at {:.4g} m per unit R (the file's fuselage length {:.4g} m), hub estimate "
               "at ({:g}, {:g}, {:g}) m, fuselage flow {}\n", plan.robin_scale_m, 2.0 * plan.robin_scale_m, plan.hub_body_m.x(),
               plan.hub_body_m.y(), plan.hub_body_m.z(), plan.fuselage_method);

  // 3. Every combination, states outermost.
  std::vector<Row> rows;
  std::vector<double> frame_s;
  std::vector<std::unique_ptr<Flight>> flights;  // --interleave only
  const std::size_t count = states.size() * panels.size() * speeds.size();
  for (int n_states : states)
    for (int n_panels : panels)
      for (double v : speeds) {
        fmt::print(stderr, "rotorsim bench: [{}/{}] {} states, {} panels, {:g} kt: building, trimming, flying {:g} s...\n",
                   rows.size() + 1, count, n_states, n_panels, v, plan.seconds);
        std::unique_ptr<Flight> kept;
        rows.push_back(run_combination(plan, n_states, n_panels, v, frame_s, &kept));
        if (kept) {
          kept->row = rows.size() - 1;
          flights.push_back(std::move(kept));
        }
        const Row& r = rows.back();
        if (r.status == "ok")
          fmt::print(stderr, "rotorsim bench: [{}/{}] time ratio {:.5f} (CPU time {:.5f}), frame p50 {:.2f} us, p99 {:.2f} us; start-up {:.3f} s "
                     "(mesh {:.3f}, operator {:.3f}, modes {:.3f}, trim {:.3f}: {} iterations; CPU time {:.3f} s: {:.3f}, {:.3f}, {:.3f}, "
                     "{:.3f}){}\n", rows.size(), count, r.time_ratio, r.cpu_time_ratio, r.p50_us, r.p99_us, r.startup_s, r.mesh_s,
                     r.operator_s, r.modes_s, r.trim_s, r.trim_iterations, r.startup_cpu_s, r.mesh_cpu_s, r.operator_cpu_s,
                     r.modes_cpu_s, r.trim_cpu_s, r.panels ? fmt::format("; {} panels built", r.actual_panels) : std::string());
        else
          fmt::print(stderr, "rotorsim bench: [{}/{}] FAILED ({}): {}\n", rows.size(), count, r.status, r.message);
      }
  if (interleave_rounds > 0)
    for (int n_states : states)
      for (double v : speeds) {
        std::vector<Flight*> group;
        for (auto& f : flights)
          if (rows[f->row].states == n_states && rows[f->row].speed_kt == v) group.push_back(f.get());
        if (group.empty()) continue;
        fmt::print(stderr, "rotorsim bench: interleaved: {} states, {:g} kt, {} flights, {} rounds of {} frames...\n", n_states, v,
                   group.size(), interleave_rounds, kInterleaveFrames);
        interleave(group, rows, interleave_rounds);
        for (const Flight* f : group) {
          const Row& r = rows[f->row];
          fmt::print(stderr, "rotorsim bench: interleaved: {} panels: fastest block {} us per frame (median {}), {} of the "
                     "fuselage off{}\n", r.panels, num(r.ilv_min_us, "{:.3f}"), num(r.ilv_median_us, "{:.3f}"),
                     num(r.ilv_ratio, "{:.4f}"), r.status == "ok" ? "" : " (" + r.status + ")");
        }
      }
  flights.clear();

  // 4. Outputs. The model data of the header (elements, modes, step) are the switches' and the file's (one build).
  config::AircraftSwitches sw0 = plan.switches;
  sw0.fuselage = "off";
  const config::AircraftBuild b0 = config::build_aircraft_options(cfg, sw0);
  Header h{config_path, &machine, &b0.options, plan.seconds, seconds_since(t_all), interleave_rounds};
  if (o.json) print_json(h, rows);
  else print_table(h, rows);
  if (!o.out.empty()) {
    std::FILE* f = std::fopen(o.out.c_str(), "w");
    if (!f) bad_option("--out", "a writable file", fmt::format("'{}' (cannot open it for writing)", o.out));
    std::fprintf(f, "%s\n", kCsvHeader);
    for (const Row& r : rows) std::fprintf(f, "%s\n", csv_line(r).c_str());
    std::fclose(f);
    fmt::print(stderr, "rotorsim bench: wrote {} ({} rows)\n", o.out, rows.size());
  }
  const long failed = std::count_if(rows.begin(), rows.end(), [](const Row& r) { return r.status != "ok"; });
  if (!o.plot.empty()) {
    if (run_python_tool("plot_bench.py", {o.out, o.plot}) != 0) {
      set_exit_code(kExitFailure);
      return;
    }
    fmt::print(stderr, "rotorsim bench: wrote {}\n", o.plot);
  }
  if (failed > 0) {
    fmt::print(stderr, "rotorsim bench: {} of {} combinations failed (status column)\n", failed, rows.size());
    set_exit_code(kExitFailure);
    return;
  }
  set_exit_code(kExitOk);
}

const CommandRegistration kBench{"bench", 48, [](CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  auto* c = app.add_subcommand(
      "bench", "Time ratio (compute / simulated) of the trimmed aircraft for inflow states x fuselage panels x airspeed; "
               "the paper's Fig. 18 (docs/bench_cli.md). Pin it to one core yourself: taskset -c 0 rotorsim bench ...");
  c->add_option("--config", o->config, "Aircraft YAML (default the shipped config/bo105.yaml)");
  c->add_option("--states", o->states, "Comma-separated Peters-He state counts: 15, 33, 47, 62, 96 (the presets) or 3 "
                                       "((M, P) = (1, 1)) (default 3,15,33,47,62,96)");
  c->add_option("--panels", o->panels, fmt::format("Comma-separated fuselage panel counts: 0 = the fuselage interaction off, "
                                                   "else {}..{} (the ROBIN body generated with about that many faces, the "
                                                   "length of the config's fuselage) (default 0,100,300,625,900,1600)",
                                                   kMinPanels, kMaxPanels));
  c->add_option("--speeds-kt", o->speeds_kt, "Comma-separated trim airspeeds in kt, level flight in still air, each in [0, 200] "
                                             "(default 0,80)");
  c->add_option("--seconds", o->seconds, "Simulated seconds flown from each trim, (0, 600] s (default 5), whole 2 ms frames "
                                         "(rounded up)");
  c->add_option("--interleave", o->interleave,
                fmt::format("Rounds, [0, {}] (default 0: off): after the sweep, per state count and speed, the trimmed "
                            "aircraft of every panel count fly on in turn, {} frames each per round, each block timed by "
                            "the thread's CPU time; reports the fastest block per frame and its ratio to the fuselage off "
                            "(--panels 0 in the list): the panel-count comparison robust to the machine's load",
                            kMaxInterleaveRounds, kInterleaveFrames));
  add_aircraft_switches(c, o->switches, {.states = false, .mesh = false});
  c->add_flag("--json", o->json, "Write the results as one JSON document on stdout (instead of the table)");
  c->add_option("--out", o->out, "Also write a CSV: states, panels, speed_kt, time_ratio, frame_p50_us, frame_p99_us, "
                                 "startup_s, then actual_panels, the start-up stages (s), the frame statistics (us), the "
                                 "CPU, the load and a status");
  c->add_option("--plot", o->plot, "With --out: a PNG (tools/plot_bench.py: numpy, matplotlib) of the time ratio against "
                                   "the panel count, one line per state count and speed (our Fig. 18)");
  c->footer("Timing: aircraft_step alone, per frame, on the CPU the OS chose: pin the process (taskset -c 0) and keep the "
            "machine idle (a load average above 1 is warned about). Exit 1 when a combination failed to trim or diverged "
            "(its row says so), 2 for bad options.");
  c->callback([o] { run_bench(*o); });
}};

}  // namespace
}  // namespace rotorsim::cli
