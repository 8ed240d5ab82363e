// Rayleigh–Ritz assembly and solution of the uncoupled flap, lag and torsion eigenproblems of a rotating
// nonuniform blade (paper §2.1; energies in modal_analysis.hpp). Quadrature: Gauss–Legendre with n + 8 points
// on every sub-interval of the basis (table rows, split where the stiffness doubles), where the integrands
// are smooth.
#include "rotorsim/blade/modal_analysis.hpp"

#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/gauss_legendre.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rotorsim::blade {

namespace {

double lerp(const std::vector<double>& y, std::size_t i, double t) { return y[i] + t * (y[i + 1] - y[i]); }

// ∫_r^R m ρ dρ at every Gauss point is built from the exact tail integral at the row radii.
struct Tension {
  std::vector<double> tail;  // ∫_{r_i}^R m ρ dρ
  explicit Tension(const BladeStations& s) : tail(s.r_m.size(), 0.0) {
    for (std::size_t i = s.r_m.size() - 1; i-- > 0;) tail[i] = tail[i + 1] + segment(s, i, s.r_m[i]);
  }
  // ∫_r^{r_{i+1}} m ρ dρ: the integrand is quadratic, 2 Gauss points are exact.
  static double segment(const BladeStations& s, std::size_t i, double r) {
    const double a = r, b = s.r_m[i + 1], h = s.r_m[i + 1] - s.r_m[i];
    const double half = 0.5 * (b - a), mid = 0.5 * (a + b), g = 1.0 / std::sqrt(3.0);
    double sum = 0.0;
    for (double sgn : {-1.0, 1.0}) {
      const double rho = mid + sgn * g * half;
      sum += lerp(s.mass_kg_per_m, i, (rho - s.r_m[i]) / h) * rho;
    }
    return half * sum;
  }
  double at(const BladeStations& s, std::size_t i, double r) const { return tail[i + 1] + segment(s, i, r); }
};

BasisKind basis_for(Dof dof, const BladeRoot& root) {
  switch (dof) {
    case Dof::Flap: return root.flap.clamped ? BasisKind::BendingClamped : BasisKind::BendingHinged;
    case Dof::Lag: return root.lag.clamped ? BasisKind::BendingClamped : BasisKind::BendingHinged;
    case Dof::Torsion:
      return std::isinf(root.torsion_spring_N_m_per_rad) ? BasisKind::TorsionFixed : BasisKind::TorsionFree;
  }
  return BasisKind::BendingClamped;
}

// Index of the table interval holding r (rows strictly increasing).
std::size_t interval_of(const std::vector<double>& r_m, double r) {
  const auto it = std::upper_bound(r_m.begin(), r_m.end(), r);
  const auto i = static_cast<std::ptrdiff_t>(it - r_m.begin()) - 1;
  return static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(i, 0, static_cast<std::ptrdiff_t>(r_m.size()) - 2));
}

const std::vector<double>& stiffness_of(Dof dof, const BladeStations& s) {
  switch (dof) {
    case Dof::Flap: return s.flap_EI_N_m2;
    case Dof::Lag: return s.lag_EI_N_m2;
    case Dof::Torsion: return s.torsion_GJ_N_m2;
  }
  return s.flap_EI_N_m2;
}

ModalAnalysis::DofMatrices assemble(Dof dof, const BladeDescription& b, int n, const Tension& tension) {
  const BladeStations& s = b.stations;
  const double L = b.span_m(), e = b.root_offset_m;
  auto basis = std::make_shared<const AssumedFunctions>(basis_for(dof, b.root), n, s.r_m, stiffness_of(dof, s));
  ModalAnalysis::DofMatrices d{basis, Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, n),
                               Eigen::MatrixXd::Zero(n, n), Eigen::VectorXd::Ones(n), Eigen::VectorXd(n),
                               Eigen::MatrixXd()};
  Eigen::VectorXd v(n), d1(n), d2(n);
  const math::GaussLegendreRule unit = math::gauss_legendre(n + 8, 0.0, 1.0);
  const std::vector<double>& edges = basis->edges();
  for (std::size_t j = 0; j + 1 < edges.size(); ++j) {
    const double h_xi = edges[j + 1] - edges[j];
    for (Eigen::Index g = 0; g < unit.nodes.size(); ++g) {
      const double xi = edges[j] + unit.nodes(g) * h_xi;
      const double w = unit.weights(g) * h_xi * L;  // dr weight
      const double r = e + xi * L;
      const std::size_t i = interval_of(s.r_m, r);
      const double t = (r - s.r_m[i]) / (s.r_m[i + 1] - s.r_m[i]);
      basis->evaluate(xi, v.data(), d1.data(), d2.data());
      // Chain rule: d/dr = (1/L) d/dξ.
      const Eigen::VectorXd slope = d1 / L;
      if (dof == Dof::Torsion) {
        const double I = lerp(s.polar_inertia_kg_m, i, t);
        const double I_prop = I - 2.0 * lerp(s.thickness_inertia_kg_m, i, t);  // ∫(η² − ζ²) dm per metre
        d.mass.noalias() += (w * I) * v * v.transpose();
        d.stiffness0.noalias() += (w * lerp(s.torsion_GJ_N_m2, i, t)) * slope * slope.transpose();
        d.stiffness2.noalias() += (w * I_prop) * v * v.transpose();
      } else {
        const double m = lerp(s.mass_kg_per_m, i, t);
        const double EI = lerp(dof == Dof::Flap ? s.flap_EI_N_m2 : s.lag_EI_N_m2, i, t);
        const Eigen::VectorXd curv = d2 / (L * L);
        d.mass.noalias() += (w * m) * v * v.transpose();
        d.stiffness0.noalias() += (w * EI) * curv * curv.transpose();
        d.stiffness2.noalias() += (w * tension.at(s, i, r)) * slope * slope.transpose();
        // In-plane centrifugal softening −½Ω²∫m v²: the lag deflection moves the element towards the axis.
        if (dof == Dof::Lag) d.stiffness2.noalias() -= (w * m) * v * v.transpose();
      }
    }
  }
  // Root springs act on the root slope (bending hinge) or the root twist (pitch control).
  basis->evaluate(0.0, v.data(), d1.data(), d2.data());
  if (basis->kind() == BasisKind::BendingHinged) {
    const double K = (dof == Dof::Flap ? b.root.flap : b.root.lag).spring_N_m_per_rad;
    const Eigen::VectorXd slope0 = d1 / L;
    d.stiffness0.noalias() += K * slope0 * slope0.transpose();
  } else if (basis->kind() == BasisKind::TorsionFree) {
    d.stiffness0.noalias() += b.root.torsion_spring_N_m_per_rad * v * v.transpose();
  }
  // Jacobi scaling keeps the generalised eigenproblem well conditioned as the functions shrink with order.
  for (int k = 0; k < n; ++k) d.scale(k) = 1.0 / std::sqrt(d.mass(k, k));
  const Eigen::MatrixXd S = d.scale.asDiagonal();
  d.mass = S * d.mass * S;
  d.stiffness0 = S * d.stiffness0 * S;
  d.stiffness2 = S * d.stiffness2 * S;
  // Values for the normalisation, Ω-independent, so each solve only combines them.
  basis->evaluate(1.0, v.data(), d1.data(), d2.data());
  d.tip = v;
  constexpr int kScan = 201;
  d.scan.resize(kScan, n);
  for (int q = 0; q < kScan; ++q) {
    basis->evaluate(static_cast<double>(q) / (kScan - 1), v.data(), d1.data(), d2.data());
    d.scan.row(q) = v.transpose();
  }
  return d;
}

}  // namespace

namespace {

// The message of a failed eigen solve names the blade property behind the singular or non-finite matrix, with the
// range of its station values. K = K0 + Omega^2 K2: K0 from EI (GJ for torsion), K2 from the centrifugal tension
// (the mass); the mass matrix from the mass (the polar inertia for torsion).
std::string solver_failure(Dof dof, const BladeDescription& b, const Eigen::MatrixXd& mass, const Eigen::MatrixXd& k0,
                           const Eigen::MatrixXd& k2, double omega_rad_s) {
  const BladeStations& s = b.stations;
  const bool torsion = dof == Dof::Torsion;
  const char* inertia_key = torsion ? "polar_inertia_kg_m" : "mass_kg_per_m";
  const std::vector<double>& inertia = torsion ? s.polar_inertia_kg_m : s.mass_kg_per_m;
  const char* stiffness_key = dof == Dof::Flap ? "flap_EI_N_m2" : dof == Dof::Lag ? "lag_EI_N_m2" : "torsion_GJ_N_m2";
  const std::vector<double>& stiffness = dof == Dof::Flap ? s.flap_EI_N_m2 : dof == Dof::Lag ? s.lag_EI_N_m2 : s.torsion_GJ_N_m2;
  const auto range = [](const std::vector<double>& v) {
    if (v.empty()) return std::string("no values");
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    const auto g = [](double x) {
      char buf[32];
      const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 6);
      return std::string(buf, r.ptr);
    };
    return "values from " + g(*lo) + " to " + g(*hi);
  };
  // A property whose span integral overflows is the cause whatever the (scaled) matrices show.
  const auto integral = [&](const std::vector<double>& v) {
    double sum = 0.0;
    for (std::size_t i = 1; i < v.size() && i < s.r_m.size(); ++i) sum += 0.5 * (v[i] + v[i - 1]) * (s.r_m[i] - s.r_m[i - 1]);
    return sum;
  };
  const Eigen::MatrixXd k2w = (omega_rad_s * omega_rad_s) * k2;
  std::string key, matrix, why;
  if (!std::isfinite(integral(inertia))) {
    key = inertia_key, matrix = "mass and centrifugal stiffness", why = "not finite (overflow)";
  } else if (!std::isfinite(integral(stiffness))) {
    key = stiffness_key, matrix = "stiffness", why = "not finite (overflow)";
  } else if (!mass.allFinite() || mass.llt().info() != Eigen::Success) {
    key = inertia_key, matrix = "mass", why = mass.allFinite() ? "not positive definite" : "not finite (overflow)";
  } else if (!k0.allFinite()) {
    key = stiffness_key, matrix = "stiffness", why = "not finite (overflow)";
  } else if (!k2w.allFinite()) {
    key = "mass_kg_per_m", matrix = "centrifugal stiffness", why = "not finite (overflow)";
  } else {  // all finite: the dominant term is the likely cause
    const bool elastic = k0.norm() >= k2w.norm();
    key = elastic ? stiffness_key : "mass_kg_per_m", matrix = elastic ? "stiffness" : "centrifugal stiffness",
    why = "ill-conditioned";
  }
  const std::vector<double>& values = key == stiffness_key ? stiffness : key == inertia_key ? inertia : s.mass_kg_per_m;
  return std::string("modal analysis: the ") + to_string(dof) + " eigen problem is singular or not finite: blade property " +
         "stations." + key + " (" + range(values) + ") gives a " + matrix + " matrix that is " + why +
         "; expected physical section properties (kg/m, N m^2)";
}

}  // namespace

ModalAnalysis::ModalAnalysis(const BladeDescription& blade, int n_functions)
    : blade_(blade), n_functions_(n_functions) {
  validate(blade_);
  if (n_functions < 1 || n_functions > kMaxAssumedFunctions)
    throw std::invalid_argument("modal analysis: the number of assumed functions must be in 1.." +
                                std::to_string(kMaxAssumedFunctions) + ", got " + std::to_string(n_functions));
  const Tension tension(blade_.stations);
  for (Dof dof : {Dof::Flap, Dof::Lag, Dof::Torsion})
    dofs_[static_cast<std::size_t>(dof)] = assemble(dof, blade_, n_functions_, tension);
}

BladeModes ModalAnalysis::solve(double omega_rad_s, int n_modes) const {
  return solve(omega_rad_s, n_modes, blade_.omega_rad_s);
}

BladeModes ModalAnalysis::solve(double omega_rad_s, int n_modes, double reference_omega_rad_s) const {
  return {omega_rad_s, reference_omega_rad_s,
          {solve(Dof::Flap, omega_rad_s, n_modes, reference_omega_rad_s),
           solve(Dof::Lag, omega_rad_s, n_modes, reference_omega_rad_s),
           solve(Dof::Torsion, omega_rad_s, n_modes, reference_omega_rad_s)}};
}

ModeSet ModalAnalysis::solve(Dof dof, double omega_rad_s, int n_modes, double reference_omega_rad_s) const {
  if (!(omega_rad_s >= 0.0) || !std::isfinite(omega_rad_s))
    throw std::invalid_argument("modal analysis: rotor speed must be finite and >= 0, got " +
                                std::to_string(omega_rad_s));
  if (!(reference_omega_rad_s > 0.0) || !std::isfinite(reference_omega_rad_s))
    throw std::invalid_argument("modal analysis: reference rotor speed must be finite and > 0");
  if (n_modes < 1 || n_modes > n_functions_)
    throw std::invalid_argument("modal analysis: " + std::to_string(n_modes) + " modes requested but only " +
                                std::to_string(n_functions_) + " assumed functions (need modes <= functions)");
  const DofMatrices& d = matrices(dof);
  const Eigen::MatrixXd K = d.stiffness0 + (omega_rad_s * omega_rad_s) * d.stiffness2;
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, d.mass);
  if (es.info() != Eigen::Success) throw InputError(solver_failure(dof, blade_, d.mass, d.stiffness0, d.stiffness2, omega_rad_s));
  const Eigen::VectorXd& lambda = es.eigenvalues();  // ascending; eigenvectors are M-orthonormal
  const double round_off = 1e-10 * lambda.cwiseAbs().maxCoeff();

  const int n = n_functions_;
  const Eigen::VectorXd& tip_basis = d.tip;
  const Eigen::MatrixXd& scan = d.scan;  // shapes on a fine grid: a mode with a (near) node at the tip is scaled by its peak

  Eigen::MatrixXd coefficients(n, n_modes);
  std::vector<Mode> modes;
  modes.reserve(static_cast<std::size_t>(n_modes));
  for (int i = 0; i < n_modes; ++i) {
    double w2 = lambda(i);
    // ω² >= 0 holds exactly: in lag ∫T v'² >= Ω²∫m v² (Cauchy–Schwarz, v(e·R) = 0), and the propeller
    // term is >= 0 since I_ζζ <= I_θ/2. A tiny negative is the rounding of a zero mode (free hinge, Ω = 0).
    if (w2 < 0.0) {
      if (w2 < -round_off)
        throw std::runtime_error("modal analysis: negative eigenvalue " + std::to_string(w2) + " for " +
                                 to_string(dof) + " mode " + std::to_string(i + 1));
      w2 = 0.0;
    }
    Eigen::VectorXd c = d.scale.cwiseProduct(es.eigenvectors().col(i));
    const double tip = tip_basis.dot(c);
    const Eigen::VectorXd values = scan * c;
    Eigen::Index jmax;
    const double peak = values.cwiseAbs().maxCoeff(&jmax);
    Normalisation norm = Normalisation::TipUnity;
    double factor = 1.0 / tip;
    if (std::abs(tip) < 1e-3 * peak) {
      norm = Normalisation::MaxUnity;
      factor = 1.0 / values(jmax);
    }
    c *= factor;
    coefficients.col(i) = c;
    const double omega_i = std::sqrt(w2);
    // The unscaled eigenvector has unit generalised mass; scaling the shape by f scales it by f².
    modes.push_back({dof, i + 1, omega_i, omega_i / reference_omega_rad_s, factor * factor, norm});
  }
  return ModeSet(dof, d.basis, blade_.root_offset_m, blade_.span_m(), std::move(coefficients), std::move(modes));
}

}  // namespace rotorsim::blade
