// `rotorsim bench` as a user runs it, on config/bo105.yaml with a FAST model (modes 2,1,1, 0.1-0.2 s flights): the
// CSV's header (the issue's seven columns exactly, in order), one row per combination in the documented order, the
// frame count of --seconds by hand, finite positive time ratios that agree with the printed compute time and frame
// mean (time ratio = compute / simulated, mean = compute / frames), the start-up equal to the sum of its printed
// stages, the generated mesh's panel count within 20 % of the one asked, the 3-state set ((M, P) = (1, 1)), the JSON
// document, and every bad option refused with exit 2 and the option named. Times themselves are not asserted (the
// machine is shared): the timing figures are docs/performance.md's.
#include "cli_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

using rotorsim::test::run_cli;

namespace {

const std::string kBin = ROTORSIM_BINARY_DIR;
const std::string kFast = "bench --modes 2,1,1 ";

std::string tmp(const std::string& name) { return kBin + "/bench_cli_" + std::to_string(::getpid()) + "_" + name; }

struct Csv {
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  double num(std::size_t i, const std::string& col) const { return std::stod(rows.at(i).at(col)); }
};
std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> cells;
  std::stringstream ss(s);
  for (std::string x; std::getline(ss, x, ',');) cells.push_back(x);
  return cells;
}
Csv read_csv(const std::string& path) {
  Csv c;
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return c;
  c.header = split(line);
  while (std::getline(in, line)) {
    const auto cells = split(line);
    EXPECT_EQ(cells.size(), c.header.size()) << line;
    std::map<std::string, std::string> row;
    for (std::size_t k = 0; k < cells.size() && k < c.header.size(); ++k) row[c.header[k]] = cells[k];
    c.rows.push_back(row);
  }
  return c;
}

TEST(BenchCli, CsvHasOneRowPerCombination) {
  const std::string out = tmp("bench.csv");
  const auto r = run_cli(kFast + "--states 15 --panels 0,100 --speeds-kt 0 --seconds 0.2 --out " + out);
  std::printf("exit %d\n%s%s", r.exit_code, r.out.c_str(), r.err.c_str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Csv c = read_csv(out);
  std::remove(out.c_str());
  const std::vector<std::string> issue = {"states", "panels", "speed_kt", "time_ratio", "frame_p50_us", "frame_p99_us",
                                          "startup_s"};
  ASSERT_GE(c.header.size(), issue.size());
  EXPECT_EQ(std::vector<std::string>(c.header.begin(), c.header.begin() + 7), issue);
  EXPECT_EQ(c.header.back(), "status");
  ASSERT_EQ(c.rows.size(), 2u);  // 1 state count x 2 panel counts x 1 speed, panels inner
  for (std::size_t i = 0; i < 2; ++i) {
    const double panels = i == 0 ? 0.0 : 100.0;
    EXPECT_EQ(c.num(i, "states"), 15.0);
    EXPECT_EQ(c.num(i, "panels"), panels);
    EXPECT_EQ(c.num(i, "speed_kt"), 0.0);
    EXPECT_EQ(c.rows[i].at("status"), "ok");
    EXPECT_EQ(c.num(i, "states_built"), 15.0);  // the model's own Peters-He count
    // 0.2 s at the config's 2 ms frame: 100 frames (by hand), 0.2 s simulated.
    EXPECT_EQ(c.num(i, "frames"), 100.0);
    EXPECT_NEAR(c.num(i, "simulated_s"), 0.2, 1e-9);
    const double ratio = c.num(i, "time_ratio"), p50 = c.num(i, "frame_p50_us"), p99 = c.num(i, "frame_p99_us");
    const double compute = c.num(i, "compute_s"), mean = c.num(i, "frame_mean_us"), max = c.num(i, "frame_max_us");
    std::printf("row %zu: time ratio %.6f, p50 %.3f us, p99 %.3f us, mean %.3f us, max %.3f us, compute %.5f s\n", i, ratio,
                p50, p99, mean, max, compute);
    EXPECT_TRUE(std::isfinite(ratio) && ratio > 0.0) << ratio;
    EXPECT_TRUE(std::isfinite(c.num(i, "cpu_time_ratio")) && c.num(i, "cpu_time_ratio") > 0.0);
    EXPECT_TRUE(p50 > 0.0 && p50 <= p99 && p99 <= max) << p50 << " " << p99 << " " << max;
    // The definitions, from the printed numbers: ratio = compute / 0.2 s, mean = compute / 100 frames (relative
    // tolerance: the 5-6 significant digits printed).
    EXPECT_NEAR(ratio, compute / 0.2, 1e-4 * ratio + 1e-6);
    EXPECT_NEAR(mean, 1e6 * compute / 100.0, 1e-3 * mean + 1e-3);
    // The start-up is the sum of its stages (each printed to 1e-4 s: four roundings of 5e-5 s).
    const double parts = c.num(i, "mesh_s") + c.num(i, "operator_s") + c.num(i, "modes_s") + c.num(i, "trim_s");
    EXPECT_NEAR(c.num(i, "startup_s"), parts, 2.5e-4);
    EXPECT_GT(c.num(i, "trim_s"), 0.0);
    // The same in the process's CPU time.
    const double cpu_parts = c.num(i, "mesh_cpu_s") + c.num(i, "operator_cpu_s") + c.num(i, "modes_cpu_s") + c.num(i, "trim_cpu_s");
    EXPECT_NEAR(c.num(i, "startup_cpu_s"), cpu_parts, 2.5e-4);
    EXPECT_GT(c.num(i, "trim_cpu_s"), 0.0);
    EXPECT_EQ(c.rows[i].at("interleaved_min_frame_us"), "nan");  // without --interleave
    EXPECT_EQ(c.num(i, "interleaved_blocks"), 0.0);
    EXPECT_GE(c.num(i, "cpu_start"), 0.0);
  }
  EXPECT_EQ(c.rows[0].at("fuselage"), "off");
  EXPECT_EQ(c.num(0, "actual_panels"), 0.0);
  EXPECT_EQ(c.rows[1].at("fuselage"), "direct");  // config/bo105.yaml's method
  const double actual = c.num(1, "actual_panels");
  std::printf("100 panels asked: %.0f built (%.1f %% off; tolerance 20 %%)\n", actual, 100.0 * (actual - 100.0) / 100.0);
  EXPECT_NEAR(actual, 100.0, 20.0);
  EXPECT_NE(r.out.find("time_ratio"), std::string::npos);  // the table
  EXPECT_NE(r.err.find("[2/2]"), std::string::npos);       // the progress
}

// --interleave 3: both flights continue 3 blocks of 50 frames each; the fuselage-off row is its own reference (ratio
// exactly 1), the fastest block is at most the median, and the other row's ratio is its fastest block over the off
// row's (the definition, from the printed numbers: 3 + 5 significant digits).
TEST(BenchCli, InterleaveReportsTheFastestBlockAndTheRatioToTheFuselageOff) {
  const std::string out = tmp("bench_ilv.csv");
  const auto r = run_cli(kFast + "--states 15 --panels 0,100 --speeds-kt 0 --seconds 0.1 --interleave 3 --out " + out);
  std::printf("exit %d\n%s%s", r.exit_code, r.out.c_str(), r.err.c_str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Csv c = read_csv(out);
  std::remove(out.c_str());
  ASSERT_EQ(c.rows.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(c.num(i, "interleaved_blocks"), 3.0);
    EXPECT_GT(c.num(i, "interleaved_min_frame_us"), 0.0);
    EXPECT_LE(c.num(i, "interleaved_min_frame_us"), c.num(i, "interleaved_median_frame_us"));
  }
  EXPECT_EQ(c.num(0, "interleaved_ratio_to_off"), 1.0);
  const double expected = c.num(1, "interleaved_min_frame_us") / c.num(0, "interleaved_min_frame_us");
  EXPECT_NEAR(c.num(1, "interleaved_ratio_to_off"), expected, 2e-3 * expected);
  EXPECT_NE(r.out.find("ilv_ratio"), std::string::npos);
}

TEST(BenchCli, ThreeStatesAndJson) {
  const auto r = run_cli(kFast + "--states 3 --panels 0 --speeds-kt 0 --seconds 0.1 --json");
  std::printf("exit %d\n%s%s", r.exit_code, r.out.c_str(), r.err.c_str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string doc = tmp("doc.json"), script = tmp("read.py");
  std::ofstream(doc) << r.out;
  std::ofstream(script) << "import json, sys\nd = json.load(open(sys.argv[1]))\nr = d['runs']\n"
                           "s = r[0]['startup']\nprint(len(r), r[0]['states'], r[0]['states_built'], r[0]['frames'], r[0]['time_ratio'] > 0,\n"
                           "      abs(r[0]['startup_s'] - (s['mesh_s'] + s['operator_s'] + s['modes_s'] + s['trim_s'])) < 1e-6,\n"
                           "      d['model']['modes_per_dof'] == [2, 1, 1], r[0]['status'] == 'ok')\n";
  FILE* p = ::popen(("python3 '" + script + "' '" + doc + "'").c_str(), "r");
  std::string out;
  char buf[512];
  std::size_t n;
  while (p && (n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  ASSERT_EQ(p ? ::pclose(p) : -1, 0) << r.out;
  std::remove(doc.c_str());
  std::remove(script.c_str());
  // One run, 3 states asked and built ((M, P) = (1, 1): N = 1 + 2 x 1), 0.1 s = 50 frames of 2 ms (by hand), a positive ratio, the start-up's breakdown summing to it.
  EXPECT_EQ(out, "1 3 3 50 True True True True\n");
}

TEST(BenchCli, BadOptionsExit2NamingTheOption) {
  const std::string quick = "bench --panels 0 --speeds-kt 0 --seconds 0.1 ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"bench --states ''", "--states"},
      {"bench --states 15,,33", "--states"},
      {"bench --states 16", "--states"},
      {"bench --states abc", "--states"},
      {"bench --states 33.0", "--states"},
      {"bench --panels ''", "--panels"},
      {"bench --panels 5000", "--panels"},
      {"bench --panels 2501", "--panels"},
      {"bench --panels 50", "--panels"},
      {"bench --panels -100", "--panels"},
      {"bench --speeds-kt fast", "--speeds-kt"},
      {"bench --speeds-kt 250", "--speeds-kt"},
      {"bench --speeds-kt 0,", "--speeds-kt"},
      {quick + "--seconds 0", "--seconds"},
      {quick + "--seconds -1", "--seconds"},
      {quick + "--seconds nan", "--seconds"},
      {quick + "--seconds 601", "--seconds"},
      {quick + "--interleave -1", "--interleave"},
      {quick + "--interleave 1.5", "--interleave"},
      {quick + "--interleave 1001", "--interleave"},
      {quick + "--interleave x", "--interleave"},
      {quick + "--json --out " + tmp("x.csv"), "--json"},
      {quick + "--plot " + tmp("x.png"), "--plot"},
      {"bench --panels 0,100 --fuselage off", "--fuselage"},
      {quick + "--out /nonexistent_dir/x.csv", "--out"},
      {quick + "--config /nonexistent.yaml", "nonexistent"},
  };
  for (const auto& [args, option] : cases) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(option), std::string::npos) << args << "\n" << r.err;
    std::printf("%s -> exit %d: %s", args.c_str(), r.exit_code, r.err.c_str());
  }
}

}  // namespace
