// ROBIN body geometry and mesh generator (see robin.hpp). Coefficients: corrected_2021 set.
#include "rotorsim/panel/robin.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace rotorsim::panel {

namespace {

// F(x) = C6 + C7 [C1 + C2 ((x + C3)/C4)^C5]^(1/C8), bracket clamped at 0 (robin_reference.yaml).
struct Axial {
  double x0, x1, C1, C2, C3, C4, C5, C6, C7, C8;
  double operator()(double x) const {
    const double base = (x + C3) / C4;
    const double br = C1 + C2 * (C2 == 0.0 ? 0.0 : std::pow(std::max(0.0, base), C5));
    return C6 + C7 * std::pow(std::max(0.0, br), 1.0 / C8);
  }
};

// robin_coefficients.csv, set corrected_2021: {x_start, x_end, C1..C8} for H, W, Z0, N per segment.
const std::array<std::array<Axial, 4>, 4> kFuselage = {{
    {{{0.0, 0.4, 1.0, -1.0, -0.4, -0.4, 1.8, 0.0, 0.25, 1.8},
      {0.0, 0.4, 1.0, -1.0, -0.4, -0.4, 2.0, 0.0, 0.25, 2.0},
      {0.0, 0.4, 1.0, -1.0, -0.4, -0.4, 1.8, -0.08, 0.08, 1.8},
      {0.0, 0.4, 2.0, 3.0, 0.0, 0.4, 1.0, 0.0, 1.0, 1.0}}},
    {{{0.4, 0.8, 0.0, 0.0, 0.0, 1.0, 0.0, 0.25, 0.0, 1.0},
      {0.4, 0.8, 0.0, 0.0, 0.0, 1.0, 0.0, 0.25, 0.0, 1.0},
      {0.4, 0.8, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0},
      {0.4, 0.8, 0.0, 0.0, 0.0, 1.0, 0.0, 5.0, 0.0, 1.0}}},
    {{{0.8, 1.9, 1.0, -1.0, -0.8, 1.1, 1.5, 0.05, 0.2, 0.6},
      {0.8, 1.9, 1.0, -1.0, -0.8, 1.1, 1.5, 0.05, 0.2, 0.6},
      {0.8, 1.9, 1.0, -1.0, -0.8, 1.1, 1.5, 0.04, -0.04, 0.6},
      {0.8, 1.9, 5.0, -3.0, -0.8, 1.1, 1.0, 0.0, 1.0, 1.0}}},
    {{{1.9, 2.0, 1.0, -1.0, -1.9, 0.1, 2.0, 0.0, 0.05, 2.0},
      {1.9, 2.0, 1.0, -1.0, -1.9, 0.1, 2.0, 0.0, 0.05, 2.0},
      {1.9, 2.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.04, 0.0, 1.0},
      {1.9, 2.0, 0.0, 0.0, 0.0, 1.0, 0.0, 2.0, 0.0, 1.0}}},
}};
const std::array<std::array<Axial, 4>, 2> kPylon = {{
    {{{0.4, 0.8, 1.0, -1.0, -0.8, -0.4, 3.0, 0.0, 0.145, 3.0},
      {0.4, 0.8, 1.0, -1.0, -0.8, -0.4, 3.0, 0.0, 0.166, 3.0},
      {0.4, 0.8, 0.0, 0.0, 0.0, 1.0, 0.0, 0.125, 0.0, 1.0},
      {0.4, 0.8, 0.0, 0.0, 0.0, 1.0, 0.0, 5.0, 0.0, 1.0}}},
    {{{0.8, 1.018, 1.0, -1.0, -0.8, 0.218, 2.0, 0.0, 0.145, 2.0},
      {0.8, 1.018, 1.0, -1.0, -0.8, 0.218, 2.0, 0.0, 0.166, 2.0},
      {0.8, 1.018, 1.0, -1.0, -0.8, 1.1, 1.5, 0.065, 0.06, 0.6},
      {0.8, 1.018, 0.0, 0.0, 0.0, 1.0, 0.0, 5.0, 0.0, 1.0}}},
}};

template <std::size_t S>
RobinSection evaluate(const std::array<std::array<Axial, 4>, S>& segs, double x) {
  std::size_t s = 0;
  while (s + 1 < S && x >= segs[s][0].x1) ++s;
  return {segs[s][0](x), segs[s][1](x), segs[s][2](x), segs[s][3](x)};
}

// Distance from (0, zc) along (sin th, cos th) to the section outline (the centre must be inside).
double ray_to_outline(const RobinSection& s, double zc, double dy, double dz) {
  double lo = 0.0, hi = s.H + s.W + std::abs(zc - s.Z0);
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (s.shape(mid * dy, zc + mid * dz) < 1.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Starboard half of the outline of (fuselage U pylon) at station x, from the bottom (y = 0) to the top
// (y = 0): n_half + 1 points equally spaced in arc length, as (y, z).
std::vector<Eigen::Vector2d> half_ring(double x, int n_half) {
  const RobinSection f = robin_fuselage_section(x);
  std::vector<Eigen::Vector2d> out(static_cast<std::size_t>(n_half) + 1);
  if (!(f.H > 1e-12 && f.W > 1e-12)) {
    for (auto& p : out) p = {0.0, f.Z0};
    return out;
  }
  std::optional<RobinSection> p = robin_pylon_section(x);
  if (p && !(p->H > 1e-12 && p->W > 1e-12)) p.reset();
  double zc = f.Z0;
  if (p) {
    const double zlo = std::max(f.Z0 - 0.5 * f.H, p->Z0 - 0.5 * p->H);
    const double zhi = std::min(f.Z0 + 0.5 * f.H, p->Z0 + 0.5 * p->H);
    if (!(zhi > zlo)) throw std::logic_error("ROBIN: pylon and fuselage sections do not overlap");
    zc = 0.5 * (zlo + zhi);
  }
  // The union of two convex sections that both contain (0, zc) is star-shaped about it: along each ray
  // the outline is the farther of the two.
  const int M = 720;
  std::vector<Eigen::Vector2d> poly(M + 1);
  std::vector<double> arc(M + 1, 0.0);
  for (int j = 0; j <= M; ++j) {
    const double th = M_PI * (1.0 - static_cast<double>(j) / M);
    const double dy = std::sin(th), dz = std::cos(th);
    double t = ray_to_outline(f, zc, dy, dz);
    if (p) t = std::max(t, ray_to_outline(*p, zc, dy, dz));
    poly[j] = {j == 0 || j == M ? 0.0 : t * dy, zc + t * dz};
    if (j) arc[j] = arc[j - 1] + (poly[j] - poly[j - 1]).norm();
  }
  for (int k = 0; k <= n_half; ++k) {
    const double target = arc[M] * k / n_half;
    const int j = std::clamp(static_cast<int>(std::lower_bound(arc.begin(), arc.end(), target) - arc.begin()), 1, M);
    const double t = (target - arc[j - 1]) / std::max(1e-300, arc[j] - arc[j - 1]);
    out[k] = poly[j - 1] + t * (poly[j] - poly[j - 1]);
  }
  out.front().x() = 0.0;
  out.back().x() = 0.0;
  return out;
}

// Stations: three segments (nose to pylon front, pylon, pylon end to tail), each clustered towards both
// ends, where the outline changes fastest (blunt nose and tail, the pylon's steep front and back).
std::vector<double> stations(int n_axial) {
  const double bounds[4] = {0.0, 0.4, 1.018, 2.0};
  int counts[3];
  int used = 0;
  for (int s = 0; s < 3; ++s) {
    counts[s] = std::max(3, static_cast<int>(std::lround(n_axial * (bounds[s + 1] - bounds[s]) / 2.0)));
    used += counts[s];
  }
  counts[2] += n_axial - used;
  if (counts[2] < 3) throw std::invalid_argument("ROBIN mesh: too few axial intervals");
  std::vector<double> x{0.0};
  for (int s = 0; s < 3; ++s)
    for (int k = 1; k <= counts[s]; ++k) {
      const double u = static_cast<double>(k) / counts[s];
      const double g = 0.4 * u + 0.6 * 0.5 * (1.0 - std::cos(M_PI * u));
      x.push_back(bounds[s] + (bounds[s + 1] - bounds[s]) * g);
    }
  x.back() = 2.0;
  return x;
}

}  // namespace

double RobinSection::shape(double y, double z) const {
  return std::pow(std::abs(2.0 * y / W), N) + std::pow(std::abs(2.0 * (z - Z0) / H), N);
}

RobinSection robin_fuselage_section(double x) { return evaluate(kFuselage, std::clamp(x, 0.0, 2.0)); }

std::optional<RobinSection> robin_pylon_section(double x) {
  if (x < 0.4 || x > 1.018) return std::nullopt;
  return evaluate(kPylon, x);
}

SurfaceMesh make_robin_mesh(int target_panels, double scale, RobinMeshInfo* info) {
  if (target_panels < 100 || target_panels > 10000)
    throw std::invalid_argument("ROBIN mesh: panel count must be in 100..10000, got " + std::to_string(target_panels));
  // Square-ish panels: the mean perimeter (~0.85) against the length 2.
  int n_around = 2 * std::max(4, static_cast<int>(std::lround(std::sqrt(target_panels / 2.35) / 2.0)));
  int n_axial = std::max(9, static_cast<int>(std::lround(static_cast<double>(target_panels) / n_around)));
  const std::vector<double> xs = stations(n_axial);
  const int n_half = n_around / 2;
  SurfaceMesh m;
  std::vector<std::vector<int>> ring(xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) {
    if (i == 0 || i + 1 == xs.size()) {
      const RobinSection f = robin_fuselage_section(xs[i]);
      m.vertices.emplace_back(scale * xs[i], 0.0, scale * f.Z0);
      ring[i].assign(n_around, static_cast<int>(m.vertices.size()) - 1);
      continue;
    }
    const auto half = half_ring(xs[i], n_half);
    ring[i].resize(n_around);
    for (int j = 0; j <= n_half; ++j) {
      m.vertices.emplace_back(scale * xs[i], scale * half[j].x(), scale * half[j].y());
      ring[i][j] = static_cast<int>(m.vertices.size()) - 1;
    }
    for (int j = n_half + 1; j < n_around; ++j) {  // port side: exact mirror images
      const Eigen::Vector2d& q = half[n_around - j];
      m.vertices.emplace_back(scale * xs[i], -scale * q.x(), scale * q.y());
      ring[i][j] = static_cast<int>(m.vertices.size()) - 1;
    }
  }
  const int last = static_cast<int>(xs.size()) - 1;
  for (int i = 0; i < last; ++i)
    for (int j = 0; j < n_around; ++j) {
      const int j1 = (j + 1) % n_around;
      if (i == 0)
        m.faces.push_back({ring[0][0], ring[1][j1], ring[1][j], -1});
      else if (i == last - 1)
        m.faces.push_back({ring[i][j], ring[i][j1], ring[last][0], -1});
      else
        m.faces.push_back({ring[i][j], ring[i][j1], ring[i + 1][j1], ring[i + 1][j]});
    }
  // Outward: flip every face if the signed volume is negative.
  double vol = 0.0;
  for (const auto& q : m.faces) {
    const int n = q[3] < 0 ? 3 : 4;
    for (int k = 1; k + 1 < n; ++k) vol += m.vertices[q[0]].dot(m.vertices[q[k]].cross(m.vertices[q[k + 1]]));
  }
  if (vol < 0.0)
    for (auto& q : m.faces) {
      if (q[3] < 0)
        std::swap(q[1], q[2]);
      else
        std::swap(q[1], q[3]);
    }
  if (info) *info = {n_axial, n_around, m.faces.size()};
  return m;
}

SurfaceMesh robin_mesh_in_body_axes(const SurfaceMesh& robin, double scale, const Eigen::Vector3d& hub_body_m) {
  // ROBIN (x aft, y starboard, z up) to body (x forward, y starboard, z down): a half turn about y.
  SurfaceMesh m = robin;
  const Eigen::Vector3d hub_robin = scale * kRobinHubEstimate;
  for (auto& v : m.vertices) {
    const Eigen::Vector3d d = v - hub_robin;
    v = hub_body_m + Eigen::Vector3d(-d.x(), d.y(), -d.z());
  }
  return m;  // a proper rotation: the orientation stays outward
}

}  // namespace rotorsim::panel
