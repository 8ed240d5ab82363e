// Blade-load CSV tables (blade_loads_csv.hpp).
#include "blade_loads_csv.hpp"

#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>

namespace rotorsim::cli {

using analysis::BladeMomentKind;

std::vector<std::array<math::HarmonicFit, 3>> fit_blade_loads(const analysis::BladeLoadRecorder& rec, const std::string& who) {
  const std::size_t need = 2 * kBladeLoadHarmonics + 2;
  if (rec.n_samples() < need)
    throw InputError(fmt::format("{}: expected at least {} frames in the averaging window for {} harmonics, got {}", who, need,
                                 kBladeLoadHarmonics, rec.n_samples()));
  std::vector<std::array<math::HarmonicFit, 3>> fits(static_cast<std::size_t>(rec.n_stations()));
  for (int s = 0; s < rec.n_stations(); ++s)
    for (int q = 0; q < 3; ++q)
      fits[static_cast<std::size_t>(s)][static_cast<std::size_t>(q)] =
          math::fit_harmonics(rec.psi_rad(), rec.series(0, s, static_cast<BladeMomentKind>(q)), kBladeLoadHarmonics);
  return fits;
}

std::string harmonics_path(const std::string& loads_path) {
  const auto dot = loads_path.rfind(".csv");
  return (dot != std::string::npos && dot + 4 == loads_path.size() ? loads_path.substr(0, dot) : loads_path) + "_harmonics.csv";
}

namespace {
std::FILE* open_out(const std::string& path, const std::string& who) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw InputError(fmt::format("{}: expected a writable file, got an error opening '{}'", who, path));
  return f;
}
}  // namespace

void write_blade_loads(const std::string& path, const std::string& who, const analysis::BladeLoadRecorder& rec,
                       const std::vector<std::array<math::HarmonicFit, 3>>& fits, double radius_m) {
  const int nb = rec.n_blades();
  const std::vector<double>& psi = rec.psi_rad();
  std::FILE* f = open_out(path, who);
  std::fprintf(f, "psi_deg,r_over_R,flap_N_m,lag_N_m,torsion_N_m,flap_vibratory_N_m,lag_vibratory_N_m,torsion_vibratory_N_m,"
                  "flap_blade_sum_N_m\n");
  // The table: the last revolution of the window (the fits used the whole window). Half a frame of margin at its
  // start: with a whole number of frames per revolution the sample one revolution before the last is then left
  // out whatever the round-off of its azimuth.
  const double psi_end = psi.back() + 0.5 * (psi[1] - psi[0]);
  for (int s = 0; s < rec.n_stations(); ++s) {
    const auto& fit = fits[static_cast<std::size_t>(s)];
    const std::vector<double> sum = rec.blade_sum(s, BladeMomentKind::Flap);
    for (std::size_t j = 0; j < psi.size(); ++j) {
      if (psi[j] <= psi_end - math::kTwoPi) continue;
      const double p = std::fmod(psi[j], math::kTwoPi);
      std::fprintf(f, "%.4f,%.6g,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e\n", math::rad_to_deg(p), rec.stations_m()[static_cast<std::size_t>(s)] / radius_m,
                   rec.moment(j, 0, s, BladeMomentKind::Flap), rec.moment(j, 0, s, BladeMomentKind::Lag),
                   rec.moment(j, 0, s, BladeMomentKind::Torsion), fit[0].vibratory(psi[j], nb), fit[1].vibratory(psi[j], nb),
                   fit[2].vibratory(psi[j], nb), sum[j]);
    }
  }
  std::fclose(f);
  std::FILE* h = open_out(harmonics_path(path), who);
  std::fprintf(h, "r_over_R,moment,harmonic,amplitude_N_m,phase_deg,vibratory\n");
  static const char* kQ[3] = {"flap", "lag", "torsion"};
  for (int s = 0; s < rec.n_stations(); ++s)
    for (int q = 0; q < 3; ++q) {
      const math::HarmonicFit& fit = fits[static_cast<std::size_t>(s)][static_cast<std::size_t>(q)];
      const double r = rec.stations_m()[static_cast<std::size_t>(s)] / radius_m;
      std::fprintf(h, "%.6g,%s,0,%.9e,0,0\n", r, kQ[q], fit.mean);
      for (int n = 1; n <= kBladeLoadHarmonics; ++n)
        std::fprintf(h, "%.6g,%s,%d,%.9e,%.4f,%d\n", r, kQ[q], n, fit.amplitude[static_cast<std::size_t>(n - 1)],
                     math::rad_to_deg(fit.phase_rad[static_cast<std::size_t>(n - 1)]), n % nb == 0 ? 1 : 0);
    }
  std::fclose(h);
}

}  // namespace rotorsim::cli
