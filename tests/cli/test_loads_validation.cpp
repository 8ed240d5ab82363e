// Validation of `rotorsim loads` (issue 16, "Blade loads"; docs/loads_cli.md), label validation.
//  1. The N_b-per-rev filter (math::HarmonicFit::vibratory, what the loads CSV's *_vibratory columns are) against a
//     hand-built signal with known harmonics, sampled as the rotor samples it (70.76 frames per revolution: not
//     uniform in azimuth from one revolution to the next).
//  2. The closed form the vibratory hub loads rest on: sum_i cos(k (psi + 2 pi i / N_b)) = N_b cos(k psi) when N_b
//     divides k, else 0; so the sum over the blades of a blade load keeps only k = m N_b (hand-built signal).
//  3. The Bo105 (config/bo105.yaml, the default model) at the paper's two conditions, without and with the fuselage
//     interaction, targets from the trimmed aircraft: the sum over the four blades of the root flap moment (the
//     other blades' own moments, from the rotor) against N_b times the mean and the k = 4m harmonics of blade 0's
//     series (a plain DFT of the CSV's last revolution here, a second method beside the command's least-squares
//     fit); the blade sum holds only 4P, 8P, ... Then the paper's claims, printed with MET / NOT MET (not
//     asserted: our model is not the paper's): 1P dominates the root flap moment; the fuselage changes the 3P flap
//     and 1P-3P chord harmonics at mu = 0.306 (amplitudes printed); torsion nearly unchanged.
#include "cli_runner.hpp"

#include "../support/test_files.hpp"

#include "rotorsim/math/harmonics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace rotorsim::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A hand-built blade load: mean 500, harmonics k = 1..8 with amplitudes 1000 / k and phases 0.3 k rad.
double signal(double psi, int k_only = 0) {
  double x = k_only ? 0.0 : 500.0;
  for (int k = 1; k <= 8; ++k)
    if (!k_only || k % k_only == 0) x += 1000.0 / k * std::cos(k * psi - 0.3 * k);
  return x;
}

// 1. The fit and its 4/rev filter recover the hand-built 4P + 8P part. Two revolutions at 70.76 frames per
// revolution (the Bo105's 2 ms frame), starting at an odd azimuth. Tolerance 1e-9 N m: the data are exact, a
// least-squares solve of 17 unknowns from 142 samples loses a few digits of 1e3 to round-off only.
TEST(LoadsValidation, VibratoryFilterOfAHandBuiltSignal) {
  std::vector<double> psi, x;
  const double step = 2.0 * kPi / 70.76;
  for (int j = 0; j < 142; ++j) {
    psi.push_back(0.37 + j * step);
    x.push_back(signal(psi.back()));
  }
  const math::HarmonicFit f = math::fit_harmonics(psi, x, 8);
  double worst = 0.0;
  for (int i = 0; i < 360; ++i) {
    const double p = 2.0 * kPi * i / 360.0;
    worst = std::max(worst, std::abs(f.vibratory(p, 4) - signal(p, 4)));
  }
  std::printf("4/rev filter vs the hand-built 4P + 8P part: max error %.3e N m (tolerance 1e-9); 4P amplitude %.6f (exact 250), "
              "phase %.6f rad (exact 1.2)\n",
              worst, f.amplitude[3], f.phase_rad[3]);
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(f.amplitude[3], 250.0, 1e-9);
  EXPECT_NEAR(f.phase_rad[3], 1.2, 1e-12);
  EXPECT_NEAR(f.mean, 500.0, 1e-9);
}

// 2. Sum over four blades at psi + 2 pi i / 4 of the hand-built load = 4 (mean + 4P + 8P part), the closed form
// (trigonometric identity, round-off only: 1e-9 N m of loads of order 1e3).
TEST(LoadsValidation, BladeSumKeepsOnlyMultiplesOfTheBladeCount) {
  double worst = 0.0;
  for (int i = 0; i < 360; ++i) {
    const double p = 2.0 * kPi * i / 360.0;
    double sum = 0.0;
    for (int b = 0; b < 4; ++b) sum += signal(p + 2.0 * kPi * b / 4.0);
    worst = std::max(worst, std::abs(sum - 4.0 * (500.0 + signal(p, 4))));
  }
  std::printf("sum over 4 blades vs 4 (mean + 4P + 8P): max error %.3e N m (tolerance 1e-9)\n", worst);
  EXPECT_LT(worst, 1e-9);
}

// Plain DFT of one revolution sampled uniformly (whole frames per revolution): cosine and sine coefficients per k.
struct Dft {
  double mean = 0;
  std::vector<double> a, b;  // k = 1..kmax
};
Dft dft(const std::vector<double>& psi_rad, const std::vector<double>& x, int kmax) {
  Dft d;
  const double n = static_cast<double>(x.size());
  for (double v : x) d.mean += v / n;
  for (int k = 1; k <= kmax; ++k) {
    double a = 0, b = 0;
    for (std::size_t j = 0; j < x.size(); ++j) {
      a += 2.0 / n * x[j] * std::cos(k * psi_rad[j]);
      b += 2.0 / n * x[j] * std::sin(k * psi_rad[j]);
    }
    d.a.push_back(a);
    d.b.push_back(b);
  }
  return d;
}

struct LoadRun {
  ColumnCsv csv;
  std::map<std::string, std::vector<double>> amp;  // load -> amplitudes 1P..8P
  double wall_s = 0;
};

// 3. The Bo105 at the paper's conditions.
TEST(LoadsValidation, Bo105AtThePaperConditions) {
  const std::string dir = scratch_path("loads_validation", "out");
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = run_cli("loads --config config/bo105.yaml --json --out " + dir);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("exit %d, wall %.1f s\n%s", r.exit_code, wall, r.err.c_str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const char* kLoads[5] = {"flap_0.144", "flap_0.57", "chord_0.144", "chord_0.45", "torsion_0.40"};
  std::map<std::string, LoadRun> runs;  // "<case>_<fuselage>"
  for (const char* c : {"mu0197", "mu0306"})
    for (int ri = 0; ri < 2; ++ri) {
      const std::string fus = ri == 0 ? "off" : "direct";
      LoadRun run;
      run.csv = read_column_csv(dir + "/loads_" + c + "_" + fus + ".csv");
      const int ci = std::string(c) == "mu0197" ? 0 : 1;
      const std::string p = "d['cases'][" + std::to_string(ci) + "]['runs'][" + std::to_string(ri) + "]";
      // One python call per run: the five loads' 8 amplitudes in kLoads order, then the run's wall time.
      const auto v = json_values(r.out, "' '.join(str(a) for l in " + std::string("['flap_0.144', 'flap_0.57', 'chord_0.144', "
                                        "'chord_0.45', 'torsion_0.40']") + " for a in " + p + "['loads'][l]['amplitude_N_m']), " +
                                        p + "['wall_s']");
      ASSERT_EQ(v.size(), 41u);
      for (int l = 0; l < 5; ++l) run.amp[kLoads[l]] = std::vector<double>(v.begin() + 8 * l, v.begin() + 8 * l + 8);
      run.wall_s = v[40];
      const auto t = json_values(r.out, "d['cases'][" + std::to_string(ci) + "]['targets']['thrust_coefficient'], d['cases'][" +
                                            std::to_string(ci) + "]['targets']['roll_moment_N_m'], d['cases'][" +
                                            std::to_string(ci) + "]['targets']['pitch_moment_N_m'], d['cases'][" +
                                            std::to_string(ci) + "]['targets']['aircraft']['shaft_alpha_deg'], d['cases'][" +
                                            std::to_string(ci) + "]['wall_s']");
      if (ri == 0)
        std::printf("\n%s: targets C_T %.6f, hub roll %.1f N m, pitch %.1f N m (aircraft trim: shaft alpha_s %.2f deg; the "
                    "paper's %s); case wall time %.1f s\n",
                    c, t[0], t[1], t[2], t[3], ci == 0 ? "-4.0" : "-7.7", t[4]);
      runs[std::string(c) + "_" + fus] = std::move(run);
    }

  // 3a. The blade sum at the root (r/R 0.144) against N_b (mean + k = 4m part) of blade 0's DFT over the last
  // revolution (71 frames: harmonics to 35P resolved), and the sum's own harmonics that are not multiples of 4 (which
  // the rotor's symmetry removes). Both measured against N_b A_1P, the 1P content the sum must cancel. Tolerance
  // 0.5 % of it: the blades are one blade a quarter revolution apart only as far as the state is 1P-periodic, to the
  // march's 1e-4 rad of the multi-blade coordinates against 1P flapping of about 1e-2 to 2e-2 rad (0.5 to 1 %).
  for (const auto& [name, run] : runs) {
    std::vector<double> psi, flap, sum;
    for (std::size_t j = 0; j < run.csv.rows; ++j)
      if (std::abs(run.csv["r_over_R"][j] - 0.144) < 1e-6) {
        psi.push_back(run.csv["psi_deg"][j] * kPi / 180.0);
        flap.push_back(run.csv["flap_N_m"][j]);
        sum.push_back(run.csv["flap_blade_sum_N_m"][j]);
      }
    ASSERT_EQ(psi.size(), 71u) << name;
    const int K = 35;
    const Dft d = dft(psi, flap, K);
    const double cancel = 4.0 * std::hypot(d.a[0], d.b[0]);  // N_b A_1P
    double worst = 0;
    for (std::size_t j = 0; j < psi.size(); ++j) {
      double v = d.mean;
      for (int k = 4; k <= K; k += 4) v += d.a[k - 1] * std::cos(k * psi[j]) + d.b[k - 1] * std::sin(k * psi[j]);
      worst = std::max(worst, std::abs(sum[j] - 4.0 * v));
    }
    const Dft s = dft(psi, sum, K);
    double other = 0, multiple = 0;
    for (int k = 1; k <= K; ++k) (k % 4 ? other : multiple) += std::hypot(s.a[k - 1], s.b[k - 1]);
    std::printf("%s: root flap, sum of the 4 blades vs 4 (mean + 4P + 8P + ... to 32P) of blade 0: max difference %.2f N m = "
                "%.3f %% of N_b A_1P = %.0f N m (tolerance 0.5 %%); the sum's harmonics not a multiple of 4: %.2f N m = %.3f %% "
                "(tolerance 0.5 %%), beside %.1f N m of 4P, 8P, ...\n",
                name.c_str(), worst, 100.0 * worst / cancel, cancel, other, 100.0 * other / cancel, multiple);
    EXPECT_LT(worst, 5e-3 * cancel) << name;
    EXPECT_LT(other, 5e-3 * cancel) << name;
  }

  // 3b. The paper's claims (printed, not asserted).
  int not_met = 0;
  const auto verdict = [&](bool ok) {
    not_met += !ok;
    return ok ? "MET" : "NOT MET";
  };
  for (const auto& [name, run] : runs) {
    const auto& a = run.amp.at("flap_0.144");
    const double others = *std::max_element(a.begin() + 1, a.end());
    std::printf("%s: root flap 1P %.1f N m, largest other harmonic %.1f N m: 1P dominates: %s\n", name.c_str(), a[0], others,
                verdict(a[0] > others));
  }
  // The fuselage's change at mu = 0.306: "changes" read as a relative change above 5 % (the trim's tolerance is
  // 0.1 %, the march's scatter smaller: 5 % is a change the model makes, not noise).
  const LoadRun& off = runs.at("mu0306_off");
  const LoadRun& with = runs.at("mu0306_direct");
  const auto change = [&](const char* load, int k, const char* what) {
    const double a0 = off.amp.at(load)[static_cast<std::size_t>(k - 1)], a1 = with.amp.at(load)[static_cast<std::size_t>(k - 1)];
    const double rel = (a1 - a0) / a0;
    std::printf("mu0306 %s %dP: off %.1f N m, direct %.1f N m, change %+.1f %%: changes (|change| > 5 %%): %s\n", what, k, a0, a1,
                100.0 * rel, verdict(std::abs(rel) > 0.05));
  };
  change("flap_0.144", 3, "flap r/R 0.144");
  change("flap_0.57", 3, "flap r/R 0.57 ");
  for (int k = 1; k <= 3; ++k) change("chord_0.144", k, "chord r/R 0.144");
  for (int k = 1; k <= 3; ++k) change("chord_0.45", k, "chord r/R 0.45 ");
  // Torsion "nearly unchanged": every 1P-3P amplitude changes by less than 10 % of the 1P torsion amplitude (our
  // reading of Fig. 14 and conclusion 5, which give no number).
  for (const char* c : {"mu0197", "mu0306"}) {
    const auto& a0 = runs.at(std::string(c) + "_off").amp.at("torsion_0.40");
    const auto& a1 = runs.at(std::string(c) + "_direct").amp.at("torsion_0.40");
    double worst = 0;
    for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(a1[static_cast<std::size_t>(k)] - a0[static_cast<std::size_t>(k)]));
    std::printf("%s torsion r/R 0.40: 1P %.1f -> %.1f, 2P %.1f -> %.1f, 3P %.1f -> %.1f N m; largest change %.1f %% of 1P: nearly "
                "unchanged (< 10 %%): %s\n",
                c, a0[0], a1[0], a0[1], a1[1], a0[2], a1[2], 100.0 * worst / a0[0], verdict(worst < 0.1 * a0[0]));
  }
  for (const auto& [name, run] : runs) std::printf("%s: run wall time %.1f s\n", name.c_str(), run.wall_s);
  std::printf("paper claims not met: %d; total wall time %.1f s\n", not_met, wall);
}

}  // namespace
}  // namespace rotorsim::test
