// REGRESSION (not validation against truth): the whole dynamic-stall loop of the issue-5/13 case, NACA 0012
// (config/airfoils/naca0012*.{csv,yaml}), alpha = 10 + 10 sin(wt) deg, k = 0.1, M = 0.3, chord 0.27 m,
// 4 cycles from the steady state: cn, cm, cc of the last cycle at 36 phases (every 10 deg of wt,
// linear in time between step ends), at the rotor's step of 2 ms and at 0.125 ms. The numbers are the
// model's own output on the day they were pinned; they say nothing about whether the model is right
// (the sub-model tests of test_lb_submodels.cpp do that). What they catch is any change of the loop.
//
// Tolerance: the step-size difference, max over the 36 phases of |2 ms - 0.125 ms| for each coefficient,
// taken from the pinned file (measured when pinned: cn 0.011, cm 0.0081, cc 0.0063; 0.125 ms is within
// 2.4e-4 of 7.8 us). A change of the model smaller than what the step itself changes is not a change
// this test can call; one larger fails. The tolerance must stay below a cap of twice the measured values,
// so that a file regenerated with a coarser discretisation cannot widen the band unseen.
//
// The pin also records a hash of the two aerofoil files; if they changed, the test says so (the
// aerofoil data of issue 13 are being rebuilt). Regenerate after an intended change of the model or the
// data, from the build directory of a Release build, and commit the file with the reason:
//   ROTORSIM_REGENERATE_AERO_REGRESSION=1 build/release/tests/aero/aero_validation_tests --gtest_filter='LbRegression.*'
#include "aero_test_util.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

namespace rotorsim::aero {
namespace {

constexpr double kChord = 0.27, kMach = 0.3, kSpeed = 0.3 * 340.29, kK = 0.1;
constexpr int kCycles = 4, kPhases = 36;
constexpr double kCapCn = 0.022, kCapCm = 0.016, kCapCc = 0.013;  // twice the measured step-size differences

std::string pin_path() { return std::string(ROTORSIM_SOURCE_DIR) + "/tests/data/aero/naca0012_stall_loop_regression.csv"; }

// FNV-1a over a file's bytes: tells whether the aerofoil data behind the pin changed.
std::uint64_t file_hash(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char ch : bytes) h = (h ^ ch) * 1099511628211ull;
  return h;
}
std::string data_hash() {
  std::ostringstream s;
  s << std::hex << file_hash(test::airfoil_path("naca0012.csv")) << "-" << file_hash(test::airfoil_path("naca0012_lb.yaml"));
  return s.str();
}

struct Loop {
  double alpha_deg[kPhases], cn[kPhases], cm[kPhases], cc[kPhases];
};

Loop loop_at(double dt) {
  const LbModel m = test::load_model("naca0012_lb.yaml");
  const double mean = math::deg_to_rad(10.0), amp = math::deg_to_rad(10.0);
  const test::PitchRun r = test::run_pitch(m, mean, amp, kK, kMach, kSpeed, kChord, dt, kCycles);
  const double omega = 2.0 * kK * kSpeed / kChord, period = math::kTwoPi / omega, t0 = (kCycles - 1) * period;
  Loop l;
  for (int j = 0; j < kPhases; ++j) {
    const double t = t0 + j * period / kPhases;
    const double x = t / dt - 1.0;  // sample i ends at t = (i + 1) dt
    const std::size_t i = static_cast<std::size_t>(std::floor(x));
    const double w = x - static_cast<double>(i);
    auto at = [&](const std::vector<double>& v) { return (1.0 - w) * v[i] + w * v[i + 1]; };
    l.alpha_deg[j] = math::rad_to_deg(mean + amp * std::sin(omega * t));
    l.cn[j] = at(r.cn), l.cm[j] = at(r.cm), l.cc[j] = at(r.cc);
  }
  return l;
}

struct Pin {
  std::string hash;
  Loop coarse, fine;  // 2 ms, 0.125 ms
  bool ok = false;
};

Pin read_pin() {
  Pin p;
  std::ifstream f(pin_path());
  if (!f) return p;
  std::string line;
  int j = 0;
  bool header = false;
  while (std::getline(f, line)) {
    if (line.rfind("# data_hash: ", 0) == 0) p.hash = line.substr(13);
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      header = true;  // phase_deg,alpha_deg,cn_2ms,cm_2ms,cc_2ms,cn_0125ms,cm_0125ms,cc_0125ms
      continue;
    }
    std::istringstream s(line);
    double v[8];
    char comma;
    s >> v[0];
    for (int c = 1; c < 8; ++c) s >> comma >> v[c];
    if (!s || j >= kPhases) return p;
    p.coarse.alpha_deg[j] = p.fine.alpha_deg[j] = v[1];
    p.coarse.cn[j] = v[2], p.coarse.cm[j] = v[3], p.coarse.cc[j] = v[4];
    p.fine.cn[j] = v[5], p.fine.cm[j] = v[6], p.fine.cc[j] = v[7];
    ++j;
  }
  p.ok = j == kPhases;
  return p;
}

void write_pin(const Loop& coarse, const Loop& fine) {
  std::ofstream f(pin_path());
  f << "# REGRESSION PIN, not truth: the model's own NACA 0012 dynamic-stall loop (tests/aero/test_lb_regression.cpp).\n"
       "# alpha = 10 + 10 sin(wt) deg, k = 0.1, M = 0.3, chord 0.27 m, V = 0.3 x 340.29 m/s, last of 4 cycles,\n"
       "# 36 phases of wt (linear in time between step ends), steps of 2 ms and 0.125 ms. Regenerate with\n"
       "#   ROTORSIM_REGENERATE_AERO_REGRESSION=1 build/release/tests/aero/aero_validation_tests --gtest_filter='LbRegression.*'\n"
       "# data_hash: "
    << data_hash() << "\n"
    << "phase_deg,alpha_deg,cn_2ms,cm_2ms,cc_2ms,cn_0125ms,cm_0125ms,cc_0125ms\n";
  char buf[256];
  for (int j = 0; j < kPhases; ++j) {
    std::snprintf(buf, sizeof buf, "%d,%.6f,%.9f,%.9f,%.9f,%.9f,%.9f,%.9f\n", 10 * j, coarse.alpha_deg[j], coarse.cn[j],
                  coarse.cm[j], coarse.cc[j], fine.cn[j], fine.cm[j], fine.cc[j]);
    f << buf;
  }
}

double max_diff(const double* a, const double* b) {
  double e = 0.0;
  for (int j = 0; j < kPhases; ++j) e = std::max(e, std::abs(a[j] - b[j]));
  return e;
}

TEST(LbRegression, Naca0012StallLoopStaysWithinTheStepSizeEnvelopeOfItsPin) {
  const Loop coarse = loop_at(0.002), fine = loop_at(0.000125);
  if (const char* env = std::getenv("ROTORSIM_REGENERATE_AERO_REGRESSION"); env && std::string(env) == "1") {
    write_pin(coarse, fine);
    std::printf("REGENERATED %s: step-size difference cn %.4f, cm %.4f, cc %.4f (caps %.3f, %.3f, %.3f)\n", pin_path().c_str(),
                max_diff(coarse.cn, fine.cn), max_diff(coarse.cm, fine.cm), max_diff(coarse.cc, fine.cc), kCapCn, kCapCm,
                kCapCc);
    return;
  }
  const Pin pin = read_pin();
  ASSERT_TRUE(pin.ok) << "cannot read the pin " << pin_path()
                      << "; regenerate: ROTORSIM_REGENERATE_AERO_REGRESSION=1 aero_validation_tests --gtest_filter='LbRegression.*'";
  const bool data_changed = pin.hash != data_hash();
  if (data_changed)
    std::printf("NOTE: config/airfoils/naca0012.csv or naca0012_lb.yaml changed since the pin (hash %s, now %s): if the\n"
                "      change is intended, regenerate the pin (see the file header) and commit it with the reason.\n",
                pin.hash.c_str(), data_hash().c_str());
  const double tol_cn = max_diff(pin.coarse.cn, pin.fine.cn), tol_cm = max_diff(pin.coarse.cm, pin.fine.cm),
               tol_cc = max_diff(pin.coarse.cc, pin.fine.cc);
  struct Row {
    const char* name;
    const double *run2, *pin2, *run0, *pin0;
    double tol, cap;
  };
  const Row rows[] = {{"cn", coarse.cn, pin.coarse.cn, fine.cn, pin.fine.cn, tol_cn, kCapCn},
                      {"cm", coarse.cm, pin.coarse.cm, fine.cm, pin.fine.cm, tol_cm, kCapCm},
                      {"cc", coarse.cc, pin.coarse.cc, fine.cc, pin.fine.cc, tol_cc, kCapCc}};
  for (const Row& r : rows) {
    const double e2 = max_diff(r.run2, r.pin2), e0 = max_diff(r.run0, r.pin0);
    std::printf("regression %s at 36 phases: 2 ms run vs pin max |diff| %.2e, 0.125 ms run vs pin %.2e (tol: the pinned "
                "2 ms vs 0.125 ms difference %.4f, cap %.3f)\n", r.name, e2, e0, r.tol, r.cap);
    EXPECT_LE(r.tol, r.cap) << r.name << ": the pinned step-size difference grew past its cap";
    EXPECT_LE(e2, r.tol) << r.name << (data_changed ? " (the aerofoil data changed since the pin)" : "");
    EXPECT_LE(e0, r.tol) << r.name << (data_changed ? " (the aerofoil data changed since the pin)" : "");
  }
  for (int j = 0; j < kPhases; ++j)
    EXPECT_NEAR(coarse.alpha_deg[j], pin.coarse.alpha_deg[j], 1e-5) << "the pinned case is another case";
}

}  // namespace
}  // namespace rotorsim::aero
