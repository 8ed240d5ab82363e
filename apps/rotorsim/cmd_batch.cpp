// `rotorsim batch` (issue 17 item 5, docs/batch_cli.md): many independent flights at once. Every response scenario
// file of a directory (docs/response_cli.md) is read strictly; each of its variants is one job, built, trimmed and
// flown by `rotorsim response`'s own session (response_scenario.hpp, fly_session.hpp) on a pool of --jobs threads.
// One aircraft per thread: a job owns its model, state, workspace and a copy of its aircraft config; the threads
// share only the read-only scenarios and the atomics of the progress display. The physics holds no mutable global or
// static state (docs/batch_cli.md says how that was checked), so a job's files are those `rotorsim response` writes,
// byte for byte, whatever the job count or the order the jobs finish in.
// A failing case (bad file, refused trim, divergence) does not stop the others; the summary on stdout lists every case
// in file order. Exit 2 if any case had bad input, else 3 if any diverged, else 1 if any failed otherwise, else 0.
#include "command_registry.hpp"
#include "fly_session.hpp"
#include "option_numbers.hpp"
#include "response_scenario.hpp"

#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/config/config_node.hpp"
#include "rotorsim/core/errors.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <sys/resource.h>
#include <unistd.h>

namespace rotorsim::cli {
namespace {

constexpr int kMaxJobs = 256;
constexpr int kDone = 99;  // Live::stage of a finished job

enum class Status { Ok, BadInput, Diverged, Failed, Skipped };

const char* status_name(Status s) {
  switch (s) {
    case Status::Ok: return "ok";
    case Status::BadInput: return "bad input";
    case Status::Diverged: return "diverged";
    case Status::Failed: return "failed";
    case Status::Skipped: return "skipped";
  }
  return "?";
}

// One scenario file of the directory: read (or refused, or skipped) before any flight starts.
struct ScenarioFile {
  std::string path;
  Status status = Status::Ok;  // Ok: read; its variants are jobs
  std::string message;         // why not Ok
  std::optional<Scenario> scenario;
  std::optional<config::AircraftConfig> config;
};

// One flight: a variant of a read scenario.
struct Job {
  std::size_t file, variant;
  std::string label;  // <scenario>/<variant>
};

struct JobResult {
  Status status = Status::Failed;
  std::string message;
  FlightResult flight;
  double wall_s = 0, cpu_s = 0;  // the job's wall time and its thread's CPU time
};

// What the progress display reads while a job runs (written by the job's thread only).
struct Live {
  std::atomic<int> stage{-1};  // -1 queued, kDone finished, else a FlightStage
  std::atomic<int> permille{0};
};

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double process_cpu_s() {  // user + system time of every thread of the process
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const auto s = [](const timeval& v) { return static_cast<double>(v.tv_sec) + 1e-6 * static_cast<double>(v.tv_usec); };
  return s(u.ru_utime) + s(u.ru_stime);
}

struct BatchOptions {
  std::string scenarios, out = ".", jobs;
  bool jobs_given = false;  // an empty --jobs '' is refused, not taken for the default
};

int parse_jobs(const std::string& text) {
  const std::string what = fmt::format("a whole number of threads in [1, {}]", kMaxJobs);
  double v = 0.0;
  if (!parse_double(text, v)) bad_option_of("batch", "--jobs", what, "'" + text + "'");
  if (v != std::floor(v) || v < 1 || v > kMaxJobs) bad_option_of("batch", "--jobs", what, fmt::format("{:g}", v));
  return static_cast<int>(v);
}

// The scenario files of `dir`: *.yaml and *.yml, regular files, not recursive, in name order (the summary's order).
std::vector<std::string> list_scenarios(const std::string& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    bad_option_of("batch", "--scenarios", "a directory of scenario YAML files", fmt::format("'{}' (not a directory)", dir));
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string ext = e.path().extension().string();
    if ((ext == ".yaml" || ext == ".yml") && e.is_regular_file()) files.push_back(e.path().string());
  }
  if (ec) bad_option_of("batch", "--scenarios", "a readable directory", fmt::format("'{}' ({})", dir, ec.message()));
  if (files.empty())
    bad_option_of("batch", "--scenarios", "a directory of scenario YAML files", fmt::format("'{}' (no .yaml or .yml file in it)", dir));
  std::sort(files.begin(), files.end());
  return files;
}

// Reads one file. `rotorsim run`'s executive scenarios (a top-level `scenario:` map, docs/run.md) share
// config/scenarios with the response scenarios: they are skipped, named in the summary; anything else is read as a
// response scenario, strictly.
ScenarioFile read_file(const std::string& path) {
  ScenarioFile f;
  f.path = path;
  try {
    const config::ConfigNode root = config::ConfigNode::load_file(path);
    if (root.is_map() && root.has("scenario")) {
      f.status = Status::Skipped;
      f.message = "an executive scenario for `rotorsim run --scenario` (top-level `scenario:`), not a response scenario";
      return f;
    }
    f.scenario = read_scenario(path, "batch");
    f.config = config::load_aircraft_config(f.scenario->config_path);
  } catch (const InputError& e) {
    f.status = Status::BadInput;
    f.message = e.what();
  } catch (const std::exception& e) {
    f.status = Status::BadInput;  // a file the readers could not take (e.g. a YAML library error)
    f.message = e.what();
  }
  return f;
}

JobResult run_job(const ScenarioFile& file, const Variant& v, const std::string& out, Live& live) {
  JobResult r;
  const double cpu0 = thread_cpu_s();
  const auto wall0 = std::chrono::steady_clock::now();
  try {
    const config::AircraftConfig cfg = *file.config;  // the job's own copy
    FlightSpec spec = variant_flight(*file.scenario, v, out);
    spec.quiet = true;
    spec.on_stage = [&live](FlightStage s, double fraction) {
      live.stage.store(static_cast<int>(s), std::memory_order_relaxed);
      live.permille.store(static_cast<int>(1000.0 * fraction), std::memory_order_relaxed);
    };
    r.flight = trim_and_fly(spec, cfg, v.switches);
    r.status = r.flight.diverged ? Status::Diverged : Status::Ok;
    r.message = r.flight.message;
  } catch (const InputError& e) {
    r.status = Status::BadInput;
    r.message = e.what();
  } catch (const DivergenceError& e) {
    r.status = Status::Diverged;
    r.message = e.what();
  } catch (const std::exception& e) {
    r.status = Status::Failed;
    r.message = e.what();
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.cpu_s = thread_cpu_s() - cpu0;
  return r;
}

std::string bar(std::size_t done, std::size_t total) {
  constexpr std::size_t kWidth = 24;
  const std::size_t filled = total ? done * kWidth / total : kWidth;
  return "[" + std::string(filled, '#') + std::string(kWidth - filled, '.') + "]";
}

void run_batch(const BatchOptions& o) {
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = process_cpu_s();
  const unsigned hw = std::thread::hardware_concurrency();
  const int jobs_asked = !o.jobs_given ? std::clamp(static_cast<int>(hw), 1, kMaxJobs) : parse_jobs(o.jobs);
  const std::vector<std::string> paths = list_scenarios(o.scenarios);
  {
    std::error_code ec;
    std::filesystem::create_directories(o.out, ec);
    if (!std::filesystem::is_directory(o.out))
      bad_option_of("batch", "--out", "a directory (made when missing)", "'" + o.out + "'");
  }

  // 1. Read every file (serially: cheap, and its refusals come out in file order).
  std::vector<ScenarioFile> files;
  for (const std::string& p : paths) files.push_back(read_file(p));
  // Two jobs writing one file would make the outputs depend on the order they finish: the later scenario is refused.
  std::vector<Job> jobs;
  std::set<std::string> csvs;
  for (std::size_t i = 0; i < files.size(); ++i) {
    ScenarioFile& f = files[i];
    if (f.status != Status::Ok) continue;
    for (const Variant& v : f.scenario->variants) {
      const std::string csv = variant_csv(*f.scenario, v, o.out);
      if (csvs.count(csv)) {
        f.status = Status::BadInput;
        f.message = fmt::format("rotorsim batch: {}: variant {} would write {}, which an earlier scenario of --scenarios "
                                "writes (rename the file or the variant)", f.path, v.name, csv);
        break;
      }
    }
    if (f.status != Status::Ok) continue;
    for (std::size_t k = 0; k < f.scenario->variants.size(); ++k) {
      csvs.insert(variant_csv(*f.scenario, f.scenario->variants[k], o.out));
      jobs.push_back({i, k, f.scenario->name + "/" + f.scenario->variants[k].name});
    }
  }
  const int threads = std::max(1, std::min(jobs_asked, static_cast<int>(jobs.size())));
  std::size_t n_ok_files = 0, n_skipped = 0;
  for (const ScenarioFile& f : files) {
    if (f.status == Status::Ok) ++n_ok_files;
    if (f.status == Status::Skipped) ++n_skipped;
  }
  fmt::print(stderr, "rotorsim batch: {} files in {}: {} scenarios read, {} refused, {} skipped; {} flights on {} threads "
             "(--jobs {})\n", files.size(), o.scenarios, n_ok_files, files.size() - n_ok_files - n_skipped, n_skipped,
             jobs.size(), threads, jobs_asked);
  for (const ScenarioFile& f : files)
    if (f.status == Status::BadInput) fmt::print(stderr, "rotorsim batch: refused {}: {}\n", f.path, f.message);

  // 2. Fly: `threads` workers take the next job until none is left.
  std::vector<JobResult> results(jobs.size());
  std::vector<Live> live(jobs.size());
  std::atomic<std::size_t> next{0};
  std::mutex m;
  std::condition_variable cv;
  std::vector<std::size_t> finished;  // job indices in the order they finished (guarded by m)
  std::vector<double> worker_cpu_s(static_cast<std::size_t>(threads), 0.0);  // slot t written by worker t only
  const auto worker = [&](std::size_t t) {
    const double cpu_start = thread_cpu_s();
    for (;;) {
      const std::size_t j = next.fetch_add(1);
      if (j >= jobs.size()) break;
      const ScenarioFile& f = files[jobs[j].file];
      live[j].stage.store(static_cast<int>(FlightStage::Build), std::memory_order_relaxed);
      results[j] = run_job(f, f.scenario->variants[jobs[j].variant], o.out, live[j]);
      live[j].stage.store(kDone, std::memory_order_relaxed);
      {
        const std::lock_guard<std::mutex> lock(m);
        finished.push_back(j);
      }
      cv.notify_one();
    }
    worker_cpu_s[t] = thread_cpu_s() - cpu_start;
  };
  std::vector<std::thread> pool;
  if (!jobs.empty())
    for (int t = 0; t < threads; ++t) pool.emplace_back(worker, static_cast<std::size_t>(t));

  // The progress bar: a line per finished flight; on a terminal also a status line of the running ones, redrawn.
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  std::size_t shown = 0;
  while (shown < jobs.size()) {
    std::vector<std::size_t> news;
    {
      std::unique_lock<std::mutex> lock(m);
      cv.wait_for(lock, std::chrono::milliseconds(250), [&] { return finished.size() > shown; });
      news.assign(finished.begin() + static_cast<std::ptrdiff_t>(shown), finished.end());
    }
    for (const std::size_t j : news) {
      ++shown;
      const JobResult& r = results[j];
      fmt::print(stderr, "{}rotorsim batch: {} {}/{} {}: {} ({:.2f} s)\n", tty ? "\r\033[K" : "", bar(shown, jobs.size()), shown,
                 jobs.size(), jobs[j].label, status_name(r.status), r.wall_s);
    }
    if (tty && shown < jobs.size()) {
      std::string running;
      int listed = 0, more = 0;
      for (std::size_t j = 0; j < jobs.size(); ++j) {
        const int s = live[j].stage.load(std::memory_order_relaxed);
        if (s < 0 || s == kDone) continue;
        if (listed == 3) {
          ++more;
          continue;
        }
        const char* what = s == static_cast<int>(FlightStage::Build) ? "building" : s == static_cast<int>(FlightStage::Trim) ? "trimming" : "flying";
        running += fmt::format("{}{} {}", listed ? ", " : "", jobs[j].label, what);
        if (s == static_cast<int>(FlightStage::Fly)) running += fmt::format(" {} %", live[j].permille.load(std::memory_order_relaxed) / 10);
        ++listed;
      }
      if (more) running += fmt::format(" (+{})", more);
      fmt::print(stderr, "\r\033[Krotorsim batch: {} {}/{} running: {}", bar(shown, jobs.size()), shown, jobs.size(), running);
      std::fflush(stderr);
    }
  }
  for (std::thread& t : pool) t.join();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double cpu_s = process_cpu_s() - cpu0;

  // 3. The summary, in file and variant order (the same text whatever the finishing order, times aside).
  std::size_t count[5] = {0, 0, 0, 0, 0};
  std::size_t w = 24;  // the case column: the longest label
  for (const Job& jb : jobs) w = std::max(w, jb.label.size());
  for (const ScenarioFile& f : files) w = std::max(w, std::filesystem::path(f.path).filename().string().size());
  double jobs_cpu_s = 0, jobs_wall_s = 0;
  fmt::print("rotorsim batch: {} flights of {} files in {} on {} threads (--jobs {}), outputs in {}\n", jobs.size(), files.size(),
             o.scenarios, threads, jobs_asked, o.out);
  fmt::print("{:<{}} {:<10} {:>8} {:>8} {:>7} {:>8} {:>8}\n", "case", w, "status", "rows", "trim_s", "ratio", "wall_s", "cpu_s");
  std::vector<std::string> notes;
  std::size_t j = 0;
  for (const ScenarioFile& f : files) {
    if (f.status != Status::Ok) {
      ++count[static_cast<int>(f.status)];
      fmt::print("{:<{}} {}\n", std::filesystem::path(f.path).filename().string(), w, status_name(f.status));
      notes.push_back(fmt::format("{}: {}: {}", std::filesystem::path(f.path).filename().string(), status_name(f.status), f.message));
      continue;
    }
    for (; j < jobs.size() && jobs[j].file == static_cast<std::size_t>(&f - files.data()); ++j) {
      const JobResult& r = results[j];
      ++count[static_cast<int>(r.status)];
      jobs_cpu_s += r.cpu_s;
      jobs_wall_s += r.wall_s;
      const FlightResult& fr = r.flight;
      if (r.status == Status::Ok)
        fmt::print("{:<{}} {:<10} {:>8} {:>8.2f} {:>7.4f} {:>8.2f} {:>8.2f}\n", jobs[j].label, w, "ok", fr.rows, fr.trim_s,
                   fr.simulated_s > 0 ? fr.compute_s / fr.simulated_s : 0.0, r.wall_s, r.cpu_s);
      else {
        fmt::print("{:<{}} {:<10} {:>8} {:>8} {:>7} {:>8.2f} {:>8.2f}\n", jobs[j].label, w, status_name(r.status),
                   r.status == Status::Diverged ? fmt::format("{}", fr.rows) : "-", "-", "-", r.wall_s, r.cpu_s);
        notes.push_back(fmt::format("{}: {}: {}", jobs[j].label, status_name(r.status), r.message));
      }
    }
  }
  for (const std::string& n : notes) fmt::print("  {}\n", n);
  fmt::print("rotorsim batch: {} ok, {} bad input, {} diverged, {} failed, {} skipped; wall {:.2f} s, CPU {:.2f} s (user + "
             "system of all threads), CPU / wall {:.2f}; the flights' own thread CPU {:.2f} s, their wall times summed {:.2f} s\n",
             count[0], count[1], count[2], count[3], count[4], wall_s, cpu_s, wall_s > 0 ? cpu_s / wall_s : 0.0, jobs_cpu_s,
             jobs_wall_s);
  // With a core per thread the wall time would be about the busiest thread's CPU time: the speed-up the pool allows
  // whatever else shares the machine (the measured wall time depends on it).
  if (!worker_cpu_s.empty()) {
    std::string per;
    double most = 0, sum = 0;
    for (const double c : worker_cpu_s) {
      per += fmt::format("{}{:.2f}", per.empty() ? "" : ", ", c);
      most = std::max(most, c);
      sum += c;
    }
    fmt::print("rotorsim batch: CPU per thread {} s; summed CPU / the busiest thread's {:.2f} (the speed-up over one "
               "thread with a free core per thread)\n", per, most > 0 ? sum / most : 0.0);
  }
  set_exit_code(count[static_cast<int>(Status::BadInput)]   ? kExitBadInput
                : count[static_cast<int>(Status::Diverged)] ? kExitDiverged
                : count[static_cast<int>(Status::Failed)]   ? kExitFailure
                                                            : kExitOk);
}

const CommandRegistration kBatch{"batch", 50, [](CLI::App& app) {
  auto o = std::make_shared<BatchOptions>();
  auto* c = app.add_subcommand("batch", "Fly every response scenario of a directory on all cores: one job per variant, the "
                                        "same CSVs as `rotorsim response` one by one, a summary per case; exit 2 if any case had bad "
                                        "input, else 3 if any diverged (docs/batch_cli.md)");
  c->add_option("--scenarios", o->scenarios, "Directory of response scenario YAML files (*.yaml, *.yml; not recursive; "
                                             "`rotorsim run` scenarios, with a top-level `scenario:`, are skipped), e.g. "
                                             "config/scenarios")->required();
  auto* jobs = c->add_option("--jobs", o->jobs, fmt::format("Flights at once (threads), a whole number in [1, {}] (default the cores: {})",
                                               kMaxJobs, std::max(1u, std::thread::hardware_concurrency())));
  c->add_option("--out", o->out, "Output directory for <scenario>_<variant>.csv and any <scenario>_<variant>_divergence.txt "
                                 "(made when missing; default .)");
  c->callback([o, jobs] {
    o->jobs_given = jobs->count() > 0;
    run_batch(*o);
  });
}};

}  // namespace
}  // namespace rotorsim::cli
