// The interpolation of a Leishman-Beddoes parameter set in Mach (the file reader is in src/config).
#include "rotorsim/aero/lb_parameters.hpp"

namespace rotorsim::aero {

LbMachPoint LbParameters::at_mach(double mach) const noexcept {
  if (by_mach.size() == 1 || !(mach > by_mach.front().mach)) return by_mach.front();
  if (mach >= by_mach.back().mach) return by_mach.back();
  std::size_t i = 0;
  while (by_mach[i + 1].mach < mach) ++i;  // a handful of points: a linear scan beats bisection
  const LbMachPoint& a = by_mach[i];
  const LbMachPoint& b = by_mach[i + 1];
  const double t = (mach - a.mach) / (b.mach - a.mach);
  auto l = [t](double x, double y) { return x + t * (y - x); };
  return {mach, l(a.cn_alpha_per_rad, b.cn_alpha_per_rad), l(a.alpha0_rad, b.alpha0_rad), l(a.cn1, b.cn1),
          l(a.cn2, b.cn2), l(a.Tp, b.Tp), l(a.Tf, b.Tf), l(a.Tv, b.Tv), l(a.Tvl, b.Tvl), l(a.eta, b.eta),
          l(a.K0, b.K0), l(a.K1, b.K1), l(a.K2, b.K2)};
}

}  // namespace rotorsim::aero
