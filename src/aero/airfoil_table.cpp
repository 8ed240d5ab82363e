// Static aerofoil table: construction checks, bilinear lookup and the analytic flat plate.
#include "rotorsim/aero/airfoil_table.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace rotorsim::aero {

namespace {
void check_increasing(const std::vector<double>& x, const char* what) {
  if (x.size() < 2) throw std::invalid_argument(std::string("AirfoilTable: ") + what + " needs at least 2 values");
  for (std::size_t i = 1; i < x.size(); ++i)
    if (!(x[i] > x[i - 1]))
      throw std::invalid_argument(std::string("AirfoilTable: ") + what + " not strictly increasing");
}
}  // namespace

AirfoilTable::AirfoilTable(std::string name, std::vector<double> alpha_rad, std::vector<double> mach_rows,
                           std::vector<double> cl, std::vector<double> cd, std::vector<double> cm)
    : name_(std::move(name)), mach_(std::move(mach_rows)), cl_(std::move(cl)), cd_(std::move(cd)),
      cm_(std::move(cm)) {
  check_increasing(alpha_rad, "alpha");
  check_increasing(mach_, "Mach");
  // Periodic lookup needs the grid to close the circle exactly.
  if (std::abs(alpha_rad.front() + math::kPi) > 1e-9 || std::abs(alpha_rad.back() - math::kPi) > 1e-9)
    throw std::invalid_argument("AirfoilTable: alpha must run from -pi to pi");
  const std::size_t n = alpha_rad.size() * mach_.size();
  alpha_ = AlphaGrid(std::move(alpha_rad));
  if (cl_.size() != n || cd_.size() != n || cm_.size() != n)
    throw std::invalid_argument("AirfoilTable: value arrays are not n_alpha * n_mach");
  for (std::size_t k = 0; k < n; ++k)
    if (!std::isfinite(cl_[k]) || !std::isfinite(cd_[k]) || !std::isfinite(cm_[k]))
      throw std::invalid_argument("AirfoilTable: non-finite value");
}

AirfoilTable AirfoilTable::flat_plate(double cd0, std::vector<double> mach_rows, double alpha_step_rad) {
  const int n = static_cast<int>(std::lround(math::kTwoPi / alpha_step_rad));
  std::vector<double> alpha(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) alpha[static_cast<std::size_t>(i)] = -math::kPi + math::kTwoPi * i / n;
  alpha.back() = math::kPi;
  std::vector<double> cl, cd, cm;
  for (double M : mach_rows) {
    const double beta = std::sqrt(1.0 - M * M);
    for (double a : alpha) {
      cl.push_back(math::kTwoPi * std::sin(a) / beta);
      cd.push_back(cd0);
      cm.push_back(0.0);
    }
  }
  return AirfoilTable("flat plate (analytic)", std::move(alpha), std::move(mach_rows), std::move(cl),
                      std::move(cd), std::move(cm));
}

StaticCoefficients AirfoilTable::lookup(double alpha_rad, double mach) const noexcept {
  const Bracket a = alpha_.bracket(alpha_rad);
  const Bracket m = bracket_clamped(mach_, mach);
  const std::size_t na = alpha_.nodes().size();
  const std::size_t k00 = m.i * na + a.i, k01 = k00 + 1, k10 = k00 + na, k11 = k10 + 1;
  const double w00 = (1 - m.t) * (1 - a.t), w01 = (1 - m.t) * a.t, w10 = m.t * (1 - a.t), w11 = m.t * a.t;
  return {w00 * cl_[k00] + w01 * cl_[k01] + w10 * cl_[k10] + w11 * cl_[k11],
          w00 * cd_[k00] + w01 * cd_[k01] + w10 * cd_[k10] + w11 * cd_[k11],
          w00 * cm_[k00] + w01 * cm_[k01] + w10 * cm_[k10] + w11 * cm_[k11]};
}

}  // namespace rotorsim::aero
