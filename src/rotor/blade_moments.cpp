// Blade moments at any station: the curvature form (eq 79 generalised) and the force-integration form
// (eq 80 generalised). Frames, signs and the modal terms: rotor/blade_moments.hpp.
#include "rotorsim/rotor/blade_moments.hpp"

#include "rotorsim/blade/modal_analysis.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/rotor/elastic_rates.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace rotorsim::rotor {
namespace {

// Linear in a blade table, clamped at its ends (the blade module's reading of the tables).
double table_at(const std::vector<double>& r, const std::vector<double>& v, double x) {
  if (v.empty()) return 0.0;
  if (x <= r.front()) return v.front();
  for (std::size_t i = 1; i < r.size(); ++i)
    if (x <= r[i]) return v[i - 1] + (v[i] - v[i - 1]) * (x - r[i - 1]) / (r[i] - r[i - 1]);
  return v.back();
}

blade::ShapeTable first_columns(const blade::ModeSet& set, int count, const std::vector<double>& r) {
  blade::ShapeTable t = set.sample(r);
  t.value = t.value.leftCols(count).eval();
  t.slope_per_m = t.slope_per_m.leftCols(count).eval();
  t.curvature_per_m2 = t.curvature_per_m2.leftCols(count).eval();
  return t;
}

blade::ShapeTable empty_table(const std::vector<double>& r) {
  blade::ShapeTable t;
  t.r_m = r;
  t.value = t.slope_per_m = t.curvature_per_m2 = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(r.size()), 0);
  return t;
}

double largest_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return HUGE_VAL;
  return a.size() == 0 ? 0.0 : (a - b).cwiseAbs().maxCoeff();
}

void fail(const std::string& what) { throw InputError("blade moments: " + what); }

// One set of load points at centres r (widths w; point j covers [r_j - w_j/2, r_j + w_j/2]) and the quadrature
// outboard of each station.
BladeMomentModel::LoadPoints load_points(const std::vector<double>& r, const std::vector<double>& w, const SectionModel& sec,
                                         const blade::ShapeTable& flap, const blade::ShapeTable& lag,
                                         const blade::ShapeTable& torsion, const blade::BladeDescription* desc,
                                         const std::vector<double>& stations_m, double radius_m) {
  BladeMomentModel::LoadPoints lp;
  lp.n = static_cast<int>(r.size());
  lp.width_m = w;
  lp.flap = flap;
  lp.lag = lag;
  lp.torsion = torsion;
  for (std::size_t j = 0; j < r.size(); ++j) {
    lp.mass_kg_m.push_back(sec.mass_per_length_kg_m()[j]);
    lp.polar_kg_m.push_back(sec.polar_inertia_per_length_kg_m()[j]);
    // The modal analysis' propeller inertia, integral of (eta^2 - zeta^2) dm = I_theta - 2 I_zeta (modal_analysis.cpp).
    lp.propeller_kg_m.push_back(desc ? table_at(desc->stations.r_m, desc->stations.polar_inertia_kg_m, r[j]) -
                                           2.0 * table_at(desc->stations.r_m, desc->stations.thickness_inertia_kg_m, r[j])
                                     : 0.0);
  }
  const int n = lp.n;
  for (const double s : stations_m) {
    int first = n, cut = -1;
    double cut_width = 0.0;
    for (int j = 0; j < n; ++j) {
      const double inner = r[static_cast<std::size_t>(j)] - 0.5 * w[static_cast<std::size_t>(j)];
      const double outer = r[static_cast<std::size_t>(j)] + 0.5 * w[static_cast<std::size_t>(j)];
      if (inner >= s - 1e-12 * radius_m) {
        first = j;
        break;
      }
      if (outer > s) {
        cut = j;
        cut_width = outer - s;
      }
    }
    lp.first_outboard.push_back(first);
    lp.straddled.push_back(cut);
    lp.straddled_width_m.push_back(cut_width);
    // The centroid of the straddled part, at radius c, between the point centres a and b that bracket c.
    int a = 0, b = 0;
    double t = 0.0;
    if (cut >= 0 && n > 1) {
      const double c = s + 0.5 * cut_width;
      a = 0;
      while (a + 2 < n && r[static_cast<std::size_t>(a + 1)] < c) ++a;
      b = a + 1;
      t = (c - r[static_cast<std::size_t>(a)]) / (r[static_cast<std::size_t>(b)] - r[static_cast<std::size_t>(a)]);
    }
    lp.centroid_a.push_back(a);
    lp.centroid_b.push_back(b);
    lp.centroid_t.push_back(t);
  }
  return lp;
}

// (80) at every station over one set of points, added to out (n_blades x n_stations).
void add_outboard(const BladeMomentModel::LoadPoints& lp, int n_blades, int n_stations, ElementVectorsIn r,
                  ElementVectorsIn df, ElementVectorsIn dm, const Eigen::Vector3d* r_s, Eigen::Vector3d* out) {
  const int ne = lp.n;
  for (int i = 0; i < n_blades; ++i)
    for (int s = 0; s < n_stations; ++s) {
      const Eigen::Vector3d& o = r_s[i * n_stations + s];
      double T[3] = {0.0, 0.0, 0.0};
      // (80) at s: w (r_p - r_s) x df + w dm, for the point's part of width w at r_p.
      auto add = [&](std::size_t p, double w, double rx, double ry, double rz) {
        const double ax = rx - o.x(), ay = ry - o.y(), az = rz - o.z();
        T[0] += w * ((ay * df.z[p] - az * df.y[p]) + dm.x[p]);
        T[1] += w * ((az * df.x[p] - ax * df.z[p]) + dm.y[p]);
        T[2] += w * ((ax * df.y[p] - ay * df.x[p]) + dm.z[p]);
      };
      const auto S = static_cast<std::size_t>(s);
      const std::size_t base = static_cast<std::size_t>(i * ne);
      for (int j = lp.first_outboard[S]; j < ne; ++j) {
        const std::size_t p = base + static_cast<std::size_t>(j);
        add(p, lp.width_m[static_cast<std::size_t>(j)], r.x[p], r.y[p], r.z[p]);
      }
      if (lp.straddled[S] >= 0) {
        const std::size_t p = base + static_cast<std::size_t>(lp.straddled[S]);
        const std::size_t a = base + static_cast<std::size_t>(lp.centroid_a[S]);
        const std::size_t b = base + static_cast<std::size_t>(lp.centroid_b[S]);
        const double t = lp.centroid_t[S];
        add(p, lp.straddled_width_m[S], r.x[a] + t * (r.x[b] - r.x[a]), r.y[a] + t * (r.y[b] - r.y[a]),
            r.z[a] + t * (r.z[b] - r.z[a]));
      }
      out[i * n_stations + s] += Eigen::Vector3d(T[0], T[1], T[2]);
    }
}

// The modal terms per unit span at one set of points (blade_moments.hpp): D'Alembert of the elastic acceleration,
// propeller moment of the twist.
void modal_terms(const BladeMomentModel::LoadPoints& lp, const ModalResponseModel& mm, int n_blades, double omega_rad_s,
                 const Eigen::MatrixXd& q_ddot, const ModalState& st, ElementVectorStore& df, ElementVectorStore& dm) {
  const double W2 = omega_rad_s * omega_rad_s;
  const int ne = lp.n;
  for (int i = 0; i < n_blades; ++i)
    for (int j = 0; j < ne; ++j) {
      double aF = 0.0, aL = 0.0, aT = 0.0, th = 0.0;
      for (int k = 0; k < mm.count[0]; ++k) aF += lp.flap.value(j, k) * q_ddot(mm.first[0] + k, i);
      for (int k = 0; k < mm.count[1]; ++k) aL += lp.lag.value(j, k) * q_ddot(mm.first[1] + k, i);
      for (int k = 0; k < mm.count[2]; ++k) {
        aT += lp.torsion.value(j, k) * q_ddot(mm.first[2] + k, i);
        th += lp.torsion.value(j, k) * st.q(mm.first[2] + k, i);
      }
      const auto J = static_cast<std::size_t>(j);
      const std::size_t p = static_cast<std::size_t>(i * ne + j);
      df.x[p] = 0.0;
      df.y[p] = lp.mass_kg_m[J] * aL;  // lag along -y_A: -m (-w_L'') along y_A
      df.z[p] = -lp.mass_kg_m[J] * aF;
      dm.x[p] = -lp.polar_kg_m[J] * aT - W2 * lp.propeller_kg_m[J] * th;
      dm.y[p] = 0.0;
      dm.z[p] = 0.0;
    }
}

}  // namespace

BladeMomentModel::BladeMomentModel(const RotorModel& rotor, std::vector<double> stations, const blade::BladeDescription* stiffness)
    : stations_m(std::move(stations)) {
  const RotorOptions& o = rotor.options();
  n_blades = o.n_blades;
  n_elements = o.n_elements;
  n_stations = static_cast<int>(stations_m.size());
  omega_rad_s = o.omega_rad_s;
  root_offset_m = o.root_offset_m;
  modal = rotor.modal;
  if (stations_m.empty()) fail("no stations given");
  for (std::size_t s = 0; s < stations_m.size(); ++s)
    if (!(stations_m[s] >= o.root_offset_m && stations_m[s] <= o.radius_m))
      fail("station " + std::to_string(s) + " at " + std::to_string(stations_m[s]) + " m is outside the blade [" +
           std::to_string(o.root_offset_m) + ", " + std::to_string(o.radius_m) + "] m");

  // The modes the rotor uses (rotor_setup.cpp: ModalAnalysis(description, 20).solve(omega, most)) and the stiffness.
  std::optional<blade::BladeModes> solved;
  const blade::BladeModes* modes = nullptr;
  const blade::BladeDescription* desc = stiffness;
  if (o.blade_description) {
    const int most = std::max({o.modes_per_dof[0], o.modes_per_dof[1], o.modes_per_dof[2], 1});
    solved = blade::ModalAnalysis(*o.blade_description, 20).solve(o.omega_rad_s, most);
    modes = &*solved;
    if (!desc) desc = &*o.blade_description;
  } else if (o.blade_modes) {
    modes = &*o.blade_modes;
  }
  const int n_modes = modal.n_modes();
  if (modes && n_modes > 0 && !desc)
    fail("the curvature form needs the stiffness tables: give a blade description (rotor options' blade_modes "
         "carry no EI, GJ)");

  if (modes) {
    flap = first_columns((*modes)[blade::Dof::Flap], o.modes_per_dof[0], stations_m);
    lag = first_columns((*modes)[blade::Dof::Lag], o.modes_per_dof[1], stations_m);
    torsion = first_columns((*modes)[blade::Dof::Torsion], o.modes_per_dof[2], stations_m);
    // The same modes as the rotor's: the shapes at the rotor's element centres must be the rotor's tables.
    const blade::ShapeTable f = first_columns((*modes)[blade::Dof::Flap], o.modes_per_dof[0], rotor.r_m);
    const blade::ShapeTable l = first_columns((*modes)[blade::Dof::Lag], o.modes_per_dof[1], rotor.r_m);
    const blade::ShapeTable t = first_columns((*modes)[blade::Dof::Torsion], o.modes_per_dof[2], rotor.r_m);
    const double diff = std::max({largest_difference(f.value, rotor.flap.value), largest_difference(l.value, rotor.lag.value),
                                  largest_difference(t.value, rotor.torsion.value)});
    if (!(diff <= 1e-12)) fail("the modes differ from the rotor's (largest shape difference " + std::to_string(diff) + ")");
  } else {
    flap = lag = torsion = empty_table(stations_m);
  }
  for (const double s : stations_m) {
    EI_flap_N_m2.push_back(desc ? table_at(desc->stations.r_m, desc->stations.flap_EI_N_m2, s) : 0.0);
    EI_lag_N_m2.push_back(desc ? table_at(desc->stations.r_m, desc->stations.lag_EI_N_m2, s) : 0.0);
    GJ_N_m2.push_back(desc ? table_at(desc->stations.r_m, desc->stations.torsion_GJ_N_m2, s) : 0.0);
  }
  elements = load_points(rotor.r_m, rotor.width_m, rotor.sections, rotor.flap, rotor.lag, rotor.torsion, desc, stations_m,
                         o.radius_m);
  const RootInertiaPoints& rp = rotor.root_inertia;
  if (rp.sections)
    root_points = load_points(rp.r_m, rp.width_m, *rp.sections, rp.flap, rp.lag, rp.torsion, desc, stations_m, o.radius_m);

  // (a)'s damping term per unit q'' of each mode: the D'Alembert load of a unit modal acceleration (modal_terms, no
  // twist so no propeller moment), its moment at each station on the undeflected blade (points at (r, 0, 0)).
  damping_moment_per_qddot = Eigen::MatrixXd::Zero(n_stations, n_modes);
  std::vector<Eigen::Vector3d> r_s(static_cast<std::size_t>(n_stations)), M(static_cast<std::size_t>(n_stations));
  for (int s = 0; s < n_stations; ++s) r_s[static_cast<std::size_t>(s)] = Eigen::Vector3d(stations_m[static_cast<std::size_t>(s)], 0, 0);
  const auto on_axis = [](const std::vector<double>& r) {
    ElementVectorStore p(r.size());
    p.x = r;
    return p;
  };
  const ElementVectorStore at_elements = on_axis(rotor.r_m), at_root_points = on_axis(rp.r_m);
  ModalState at_rest;
  at_rest.q = at_rest.q_dot = Eigen::MatrixXd::Zero(n_modes, 1);
  ElementVectorStore df(static_cast<std::size_t>(elements.n)), dm(df), df_root(static_cast<std::size_t>(root_points.n)),
      dm_root(df_root);
  for (int k = 0; k < n_modes; ++k) {
    Eigen::MatrixXd unit = Eigen::MatrixXd::Zero(n_modes, 1);
    unit(k, 0) = 1.0;
    for (auto& v : M) v.setZero();
    modal_terms(elements, modal, 1, omega_rad_s, unit, at_rest, df, dm);
    add_outboard(elements, 1, n_stations, at_elements.in(), df.in(), dm.in(), r_s.data(), M.data());
    if (root_points.n > 0) {
      modal_terms(root_points, modal, 1, omega_rad_s, unit, at_rest, df_root, dm_root);
      add_outboard(root_points, 1, n_stations, at_root_points.in(), df_root.in(), dm_root.in(), r_s.data(), M.data());
    }
    const int component = k < modal.first[0] + modal.count[0] ? 1 : (k < modal.first[1] + modal.count[1] ? 2 : 0);
    for (int s = 0; s < n_stations; ++s) damping_moment_per_qddot(s, k) = M[static_cast<std::size_t>(s)][component];
  }
}

BladeMomentWorkspace::BladeMomentWorkspace(const BladeMomentModel& m)
    : q_ddot(Eigen::MatrixXd::Zero(m.modal.n_modes(), m.n_blades)),
      df_modal_A(static_cast<std::size_t>(m.n_blades * m.n_elements)),
      dm_modal_A(static_cast<std::size_t>(m.n_blades * m.n_elements)),
      root_df_modal_A(static_cast<std::size_t>(m.n_blades * m.root_points.n)),
      root_dm_modal_A(static_cast<std::size_t>(m.n_blades * m.root_points.n)),
      root_points_root(static_cast<std::size_t>(m.n_blades)),
      r_s_A(static_cast<std::size_t>(m.n_blades * m.n_stations), Eigen::Vector3d::Zero()) {}

BladeMoments::BladeMoments(const BladeMomentModel& m)
    : curvature_A(static_cast<std::size_t>(m.n_blades * m.n_stations), Eigen::Vector3d::Zero()),
      structural_damping_A(curvature_A),
      loads_A(curvature_A),
      modal_terms_A(curvature_A),
      modal_terms_root(static_cast<std::size_t>(m.n_blades)),
      n_stations(m.n_stations) {}

void blade_moments_from_curvature(const BladeMomentModel& m, const ModalState& st, BladeMoments& out) {
  const auto& mm = m.modal;
  for (int i = 0; i < m.n_blades; ++i)
    for (int s = 0; s < m.n_stations; ++s) {
      double wF2 = 0.0, wL2 = 0.0, th1 = 0.0;
      for (int k = 0; k < mm.count[0]; ++k) wF2 += m.flap.curvature_per_m2(s, k) * st.q(mm.first[0] + k, i);
      for (int k = 0; k < mm.count[1]; ++k) wL2 += m.lag.curvature_per_m2(s, k) * st.q(mm.first[1] + k, i);
      for (int k = 0; k < mm.count[2]; ++k) th1 += m.torsion.slope_per_m(s, k) * st.q(mm.first[2] + k, i);
      const auto S = static_cast<std::size_t>(s);
      // The structural damping's moment (the top of blade_moments.hpp): q''_damping = -2 zeta w q' per mode.
      Eigen::Vector3d damping = Eigen::Vector3d::Zero();
      for (int d = 0; d < 3; ++d) {
        const int component = d == 0 ? 1 : (d == 1 ? 2 : 0);  // flap about y_A, lag about z_A, torsion about x_A
        for (int k = mm.first[d]; k < mm.first[d] + mm.count[d]; ++k) {
          if (mm.quasi_static.size() == mm.modes.size() && mm.quasi_static[static_cast<std::size_t>(k)]) continue;
          const ModalParameters& p = mm.modes[static_cast<std::size_t>(k)];
          damping[component] += m.damping_moment_per_qddot(s, k) * (-2.0 * p.damping_ratio * p.omega_rad_s * st.q_dot(k, i));
        }
      }
      const std::size_t P = static_cast<std::size_t>(i * m.n_stations + s);
      out.structural_damping_A[P] = damping;
      // eq 79 at s (hub_loads.hpp root_moment_from_stiffness_A): (GJ theta', -EI_F w_F'', -EI_L w_L''), and the damping.
      out.curvature_A[P] = Eigen::Vector3d(m.GJ_N_m2[S] * th1, -m.EI_flap_N_m2[S] * wF2, -m.EI_lag_N_m2[S] * wL2) + damping;
    }
}

void outboard_moments(const BladeMomentModel& m, ElementVectorsIn r, ElementVectorsIn df, ElementVectorsIn dm,
                      const Eigen::Vector3d* r_s, Eigen::Vector3d* out) {
  for (int p = 0; p < m.n_blades * m.n_stations; ++p) out[p].setZero();
  add_outboard(m.elements, m.n_blades, m.n_stations, r, df, dm, r_s, out);
}

void blade_moments_from_loads(const BladeMomentModel& m, const RotorWorkspace& ws, const ModalState& st,
                              BladeMomentWorkspace& bw, BladeMoments& out) {
  const auto& mm = m.modal;
  // The station points on the deflected elastic axis, eq 60's geometry (element_kinematics.cpp) in C_i:
  // (L cos beta cos zeta, -w_L, w_F), L = s - eR, sin beta = w_F / L, sin zeta = w_L / L (eq 61); to A_i.
  for (int i = 0; i < m.n_blades; ++i) {
    const Eigen::Matrix3d R_C_from_A = ws.frames[static_cast<std::size_t>(i)].R_C_from_O *
                                       ws.R_A_from_O[static_cast<std::size_t>(i)].transpose();
    for (int s = 0; s < m.n_stations; ++s) {
      double wF = 0.0, wL = 0.0;
      for (int k = 0; k < mm.count[0]; ++k) wF += m.flap.value(s, k) * st.q(mm.first[0] + k, i);
      for (int k = 0; k < mm.count[1]; ++k) wL += m.lag.value(s, k) * st.q(mm.first[1] + k, i);
      const double L = m.stations_m[static_cast<std::size_t>(s)] - m.root_offset_m;
      double x = 0.0;
      if (L > 0.0) {
        const double sb = wF / L, sz = wL / L;
        x = L * std::sqrt(std::max(0.0, 1.0 - sb * sb)) * std::sqrt(std::max(0.0, 1.0 - sz * sz));
      }
      bw.r_s_A[static_cast<std::size_t>(i * m.n_stations + s)] = R_C_from_A.transpose() * Eigen::Vector3d(x, -wL, wF);
    }
  }
  outboard_moments(m, ws.r_p_A.in(), ws.df_A.in(), ws.dm_A.in(), bw.r_s_A.data(), out.loads_A.data());
  const RootInertiaWorkspace& rw = ws.root_inertia;
  const bool root_points = m.root_points.n > 0;
  if (root_points)  // the inertia-only points inboard of the cut-out (eq 80 from eR)
    add_outboard(m.root_points, m.n_blades, m.n_stations, rw.r_p_A.in(), rw.df_A.in(), rw.dm_A.in(), bw.r_s_A.data(),
                 out.loads_A.data());

  // The modal terms (blade_moments.hpp): D'Alembert of the elastic acceleration, propeller moment of the twist.
  modal_acceleration(m.modal, ws.Q, st, bw.q_ddot);
  modal_terms(m.elements, m.modal, m.n_blades, m.omega_rad_s, bw.q_ddot, st, bw.df_modal_A, bw.dm_modal_A);
  outboard_moments(m, ws.r_p_A.in(), bw.df_modal_A.in(), bw.dm_modal_A.in(), bw.r_s_A.data(), out.modal_terms_A.data());
  blade_root_loads(static_cast<std::size_t>(m.n_blades), static_cast<std::size_t>(m.n_elements), m.elements.width_m.data(),
                   ws.r_p_A.in(), bw.df_modal_A.in(), bw.dm_modal_A.in(), out.modal_terms_root.data());
  if (root_points) {
    modal_terms(m.root_points, m.modal, m.n_blades, m.omega_rad_s, bw.q_ddot, st, bw.root_df_modal_A, bw.root_dm_modal_A);
    add_outboard(m.root_points, m.n_blades, m.n_stations, rw.r_p_A.in(), bw.root_df_modal_A.in(), bw.root_dm_modal_A.in(),
                 bw.r_s_A.data(), out.modal_terms_A.data());
    blade_root_loads(static_cast<std::size_t>(m.n_blades), static_cast<std::size_t>(m.root_points.n),
                     m.root_points.width_m.data(), rw.r_p_A.in(), bw.root_df_modal_A.in(), bw.root_dm_modal_A.in(),
                     bw.root_points_root.data());
    for (int i = 0; i < m.n_blades; ++i) {
      out.modal_terms_root[static_cast<std::size_t>(i)].force_N += bw.root_points_root[static_cast<std::size_t>(i)].force_N;
      out.modal_terms_root[static_cast<std::size_t>(i)].moment_Nm += bw.root_points_root[static_cast<std::size_t>(i)].moment_Nm;
    }
  }
}

}  // namespace rotorsim::rotor
