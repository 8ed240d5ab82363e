// Set-up of the assembled rotor (rotor_model.hpp): checks every number of RotorOptions, builds the
// stations, samples the mode shapes once, the modal transitions, the section model, the L-B model and the
// inflow model; the state and the workspace, sized once.
#include "rotorsim/rotor/rotor_model.hpp"
#include "rotorsim/rotor/tension_stiffening.hpp"

#include "rotorsim/blade/modal_analysis.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/rotor/span_quadrature.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rotorsim::rotor {
namespace {

void require(bool ok, const std::string& what, double value) {
  if (!ok) throw InputError("rotor options: " + what + " (got " + std::to_string(value) + ")");
}

bool finite(double x) { return std::isfinite(x); }

void check(const RotorOptions& o) {
  require(o.n_blades >= 1 && o.n_blades <= 16, "n_blades must be 1..16", o.n_blades);
  require(finite(o.radius_m) && o.radius_m > 0.0, "radius_m must be finite and > 0", o.radius_m);
  require(finite(o.root_offset_m) && o.root_offset_m >= 0.0 && o.root_offset_m < o.radius_m,
          "root_offset_m must be in [0, radius_m)", o.root_offset_m);
  require(finite(o.root_cutout_m) && o.root_cutout_m >= o.root_offset_m && o.root_cutout_m < o.radius_m,
          "root_cutout_m must be in [root_offset_m, radius_m)", o.root_cutout_m);
  require(finite(o.chord_m) && o.chord_m > 0.0, "chord_m must be finite and > 0", o.chord_m);
  require(finite(o.linear_twist_rad) && std::abs(o.linear_twist_rad) < 1.0, "linear_twist_rad must be finite, |.| < 1",
          o.linear_twist_rad);
  require(finite(o.omega_rad_s) && o.omega_rad_s > 0.0, "omega_rad_s must be finite and > 0", o.omega_rad_s);
  require(finite(o.precone_rad) && std::abs(o.precone_rad) < 0.5, "precone_rad must be finite, |.| < 0.5",
          o.precone_rad);
  require(o.hub.hub_position_body_m.allFinite(), "hub position must be finite", o.hub.hub_position_body_m.norm());
  require(finite(o.hub.shaft_tilt_forward_rad) && std::abs(o.hub.shaft_tilt_forward_rad) < 1.0,
          "hub shaft tilt must be finite, |.| < 1", o.hub.shaft_tilt_forward_rad);
  require(o.hub.psi_w_rad == 0.0, "hub psi_w_rad must be 0 (docs/rotor.md: O fixed to the hub)", o.hub.psi_w_rad);
  require(o.n_elements >= 1 && o.n_elements <= 200, "n_elements must be 1..200", o.n_elements);
  require(o.root_inertia_points >= 0 && o.root_inertia_points <= 50, "root_inertia_points must be 0..50",
          o.root_inertia_points);
  require(finite(o.mass_per_length_kg_m) && o.mass_per_length_kg_m >= 0.0, "mass_per_length_kg_m must be >= 0",
          o.mass_per_length_kg_m);
  require(finite(o.polar_inertia_per_length_kg_m) && o.polar_inertia_per_length_kg_m >= 0.0,
          "polar_inertia_per_length_kg_m must be >= 0", o.polar_inertia_per_length_kg_m);
  require(finite(o.cg_ahead_of_ea_m) && std::abs(o.cg_ahead_of_ea_m) < o.chord_m, "cg_ahead_of_ea_m must be within a chord",
          o.cg_ahead_of_ea_m);
  require(finite(o.quarter_chord_ahead_of_ea_m) && std::abs(o.quarter_chord_ahead_of_ea_m) < o.chord_m,
          "quarter_chord_ahead_of_ea_m must be within a chord", o.quarter_chord_ahead_of_ea_m);
  for (int d = 0; d < 3; ++d) {
    require(o.modes_per_dof[static_cast<std::size_t>(d)] >= 0 && o.modes_per_dof[static_cast<std::size_t>(d)] <= 20,
            "modes_per_dof must be 0..20", o.modes_per_dof[static_cast<std::size_t>(d)]);
    require(finite(o.damping_ratio[static_cast<std::size_t>(d)]) && o.damping_ratio[static_cast<std::size_t>(d)] >= 0.0,
            "damping_ratio must be finite and >= 0", o.damping_ratio[static_cast<std::size_t>(d)]);
  }
  const bool rigid = !o.blade_modes && !o.blade_description;
  if (rigid)
    require(o.modes_per_dof[0] == 0 && o.modes_per_dof[1] == 0 && o.modes_per_dof[2] == 0,
            "modes_per_dof must be all 0 without blade_modes or blade_description (rigid blades)",
            o.modes_per_dof[0] + o.modes_per_dof[1] + o.modes_per_dof[2]);
  require(!(o.blade_modes && o.blade_description), "give blade_modes or blade_description, not both", 2.0);
  if (o.blade_description) {
    require(std::abs(o.blade_description->radius_m - o.radius_m) <= 1e-9 * o.radius_m,
            "blade_description radius must equal radius_m", o.blade_description->radius_m);
    require(std::abs(o.blade_description->root_offset_m - o.root_offset_m) <= 1e-9 * o.radius_m,
            "blade_description root offset must equal root_offset_m", o.blade_description->root_offset_m);
  }
  require(o.inflow == InflowChoice::PetersHe || o.inflow == InflowChoice::PrescribedUniform, "unknown inflow choice",
          static_cast<double>(o.inflow));
  require(finite(o.prescribed_inflow_ratio) && std::abs(o.prescribed_inflow_ratio) < 1.0,
          "prescribed_inflow_ratio must be finite, |.| < 1", o.prescribed_inflow_ratio);
  require(finite(o.density_kg_m3) && o.density_kg_m3 > 0.0, "density_kg_m3 must be finite and > 0", o.density_kg_m3);
  require(finite(o.speed_of_sound_m_s) && o.speed_of_sound_m_s > 0.0, "speed_of_sound_m_s must be finite and > 0",
          o.speed_of_sound_m_s);
  require(finite(o.dt_s) && o.dt_s > 0.0 && o.dt_s < 0.1, "dt_s must be in (0, 0.1)", o.dt_s);
  require(o.inflow_forcing_extrapolated_max_radial_index >= 1,
          "inflow_forcing_extrapolated_max_radial_index must be >= 1 (the radial index j of a wake state)",
          o.inflow_forcing_extrapolated_max_radial_index);
  require(!std::isnan(o.long_step_threshold_rad) && o.long_step_threshold_rad > 0.0,
          "long_step_threshold_rad must be > 0 (+infinity: never)", o.long_step_threshold_rad);
  require(o.steps_per_frame >= 1 && o.steps_per_frame <= 16, "steps_per_frame must be an integer in [1, 16]",
          static_cast<double>(o.steps_per_frame));
}

std::vector<double> element_edges(const RotorOptions& o) {
  const int n = o.n_elements;
  std::vector<double> e(static_cast<std::size_t>(n) + 1);
  const double r0 = o.root_cutout_m, R = o.radius_m;
  for (int k = 0; k <= n; ++k) {
    const double f = static_cast<double>(k) / n;
    e[static_cast<std::size_t>(k)] =
        o.spacing == ElementSpacing::EqualAnnuli ? std::sqrt(r0 * r0 + f * (R * R - r0 * r0)) : r0 + f * (R - r0);
  }
  e.back() = R;
  return e;
}

// Linear interpolation in a blade table (clamped at its ends).
double table_at(const std::vector<double>& r, const std::vector<double>& v, double x) {
  if (x <= r.front()) return v.front();
  for (std::size_t i = 1; i < r.size(); ++i)
    if (x <= r[i]) return v[i - 1] + (v[i] - v[i - 1]) * (x - r[i - 1]) / (r[i] - r[i - 1]);
  return v.back();
}

blade::ShapeTable empty_table(const std::vector<double>& r) {
  blade::ShapeTable t;
  t.r_m = r;
  const auto n = static_cast<Eigen::Index>(r.size());
  t.value = t.slope_per_m = t.curvature_per_m2 = Eigen::MatrixXd::Zero(n, 0);
  return t;
}

blade::ShapeTable first_modes(const blade::ModeSet& set, int count, const std::vector<double>& r) {
  blade::ShapeTable all = set.sample(r);
  all.value = all.value.leftCols(count).eval();
  all.slope_per_m = all.slope_per_m.leftCols(count).eval();
  all.curvature_per_m2 = all.curvature_per_m2.leftCols(count).eval();
  return all;
}

std::vector<SectionProperties> section_table(const RotorOptions& o, const std::vector<double>& r) {
  std::vector<SectionProperties> s;
  for (const double x : r) {
    SectionProperties p{o.chord_m, o.quarter_chord_ahead_of_ea_m, o.mass_per_length_kg_m,
                        o.polar_inertia_per_length_kg_m, o.cg_ahead_of_ea_m};
    if (o.blade_description) {
      const blade::BladeStations& t = o.blade_description->stations;
      p.mass_per_length_kg_m = table_at(t.r_m, t.mass_kg_per_m, x);
      p.polar_inertia_per_length_kg_m = table_at(t.r_m, t.polar_inertia_kg_m, x);
      p.cg_ahead_of_ea_m = table_at(t.r_m, t.cg_offset_m, x);
    }
    s.push_back(p);
  }
  return s;
}

// The options as the model runs them: a step longer than long_step_threshold_rad of azimuth takes the long-step scheme
// (RotorOptions::long_step_threshold_rad).
RotorOptions with_step_scheme(RotorOptions o) {
  if (o.omega_rad_s * (o.dt_s / o.steps_per_frame) > o.long_step_threshold_rad) {
    o.quasi_static_beyond_nyquist = true;
    o.implicit_wake_coupling = true;
  }
  return o;
}

}  // namespace

RotorModel::RotorModel(const RotorOptions& options)
    : options_((check(options), with_step_scheme(options))),
      hub(make_hub_model(options.hub)),
      root(make_blade_root_model({options.root_offset_m, options.precone_rad, 0.0})),
      sections(static_cast<std::size_t>(options.n_blades),
               section_table(options, midpoint_quadrature(element_edges(options)).r_m), options.section),
      lb_model(options.airfoil.table, options.airfoil.params, options.lb) {
  const RotorOptions& o = options_;
  const SpanQuadrature quad = midpoint_quadrature(element_edges(o));
  r_m = quad.r_m;
  width_m = quad.weight_m;
  // The pretwist of the description's table when given, else the linear twist zero at 0.75 R.
  auto station_at = [&o](double r) {
    const double twist = o.blade_description
                             ? table_at(o.blade_description->stations.r_m, o.blade_description->stations.pretwist_rad, r)
                             : o.linear_twist_rad * (r / o.radius_m - 0.75);
    return make_element_station(r, o.root_offset_m, 0.0, twist);
  };
  for (const double r : r_m) stations.push_back(station_at(r));
  RootInertiaPoints& rp = root_inertia;
  root_inertia_quadrature(o.root_inertia_points, o.root_offset_m, o.root_cutout_m, rp.r_m, rp.width_m);
  for (const double r : rp.r_m) rp.stations.push_back(station_at(r));
  if (rp.size() > 0) rp.sections.emplace(static_cast<std::size_t>(o.n_blades), section_table(o, rp.r_m), o.section);
  {  // the tension the modes hold, per point (blade 0's masses: every blade's are the same)
    const std::vector<double>& mass = sections.mass_per_length_kg_m();
    nominal_radial_load_N = nominal_radial_loads({mass.begin(), mass.begin() + static_cast<std::ptrdiff_t>(r_m.size())},
                                                 r_m, width_m, o.omega_rad_s);
    if (rp.size() > 0) {
      const std::vector<double>& pm = rp.sections->mass_per_length_kg_m();
      root_nominal_radial_load_N = nominal_radial_loads(
          {pm.begin(), pm.begin() + static_cast<std::ptrdiff_t>(rp.r_m.size())}, rp.r_m, rp.width_m, o.omega_rad_s);
    }
  }

  ModalResponseOptions mo;
  mo.n_blades = o.n_blades;
  const double h = o.dt_s / o.steps_per_frame;  // the rotor's own step (RotorOptions::steps_per_frame)
  mo.dt_s = h;
  mo.modes_per_dof = o.modes_per_dof;
  mo.damping_ratio = o.damping_ratio;
  mo.quasi_static_beyond_nyquist = o.quasi_static_beyond_nyquist;
  std::optional<blade::BladeModes> solved;
  if (o.blade_description) {
    const int most = std::max({o.modes_per_dof[0], o.modes_per_dof[1], o.modes_per_dof[2], 1});
    try {
      solved = blade::ModalAnalysis(*o.blade_description, 20).solve(o.omega_rad_s, most);
    } catch (const std::invalid_argument& e) {  // the blade module's error for a non-physical blade
      throw InputError(std::string("rotor options: blade_description: ") + e.what());
    }
  }
  const blade::BladeModes* modes = o.blade_modes ? &*o.blade_modes : (solved ? &*solved : nullptr);
  const std::vector<double> tip{o.radius_m};
  if (modes) {
    require(std::abs(modes->omega_rad_s - o.omega_rad_s) <= 1e-9 * o.omega_rad_s,
            "blade_modes must be solved at omega_rad_s", modes->omega_rad_s);
    modal = make_modal_response_model(*modes, mo);
    flap = first_modes((*modes)[blade::Dof::Flap], o.modes_per_dof[0], r_m);
    lag = first_modes((*modes)[blade::Dof::Lag], o.modes_per_dof[1], r_m);
    torsion = first_modes((*modes)[blade::Dof::Torsion], o.modes_per_dof[2], r_m);
    rp.flap = first_modes((*modes)[blade::Dof::Flap], o.modes_per_dof[0], rp.r_m);
    rp.lag = first_modes((*modes)[blade::Dof::Lag], o.modes_per_dof[1], rp.r_m);
    rp.torsion = first_modes((*modes)[blade::Dof::Torsion], o.modes_per_dof[2], rp.r_m);
    tip_flap = first_modes((*modes)[blade::Dof::Flap], o.modes_per_dof[0], tip).value.row(0);
    tip_lag = first_modes((*modes)[blade::Dof::Lag], o.modes_per_dof[1], tip).value.row(0);
  } else {
    modal = make_modal_response_model(std::vector<ModalParameters>{}, o.n_blades, h);
    flap = lag = torsion = empty_table(r_m);
    rp.flap = rp.lag = rp.torsion = empty_table(rp.r_m);
    tip_flap = tip_lag = Eigen::RowVectorXd::Zero(0);
  }
  // Per-point sums of the elements and, after them, of the inertia-only points (root_inertia.hpp): the lag
  // softening of stage 5 and the elastic terms of stage 6 hold the whole blade's mass from eR.
  const blade::BladeDescription* desc = o.blade_description ? &*o.blade_description : nullptr;
  auto propeller_inertia = [&](double r, double polar_kg_m) {  // I_theta - 2 I_zeta (blade/modal_analysis.cpp); no table: I_theta
    return desc ? table_at(desc->stations.r_m, desc->stations.polar_inertia_kg_m, r) -
                      2.0 * table_at(desc->stations.r_m, desc->stations.thickness_inertia_kg_m, r)
                : polar_kg_m;
  };
  const int nl = o.modes_per_dof[1], nm = modal.n_modes();
  lag_softening = Eigen::MatrixXd::Zero(nl, nl);
  root_force_per_qddot = root_moment_per_qddot = root_moment_per_q = Eigen::VectorXd::Zero(nm);
  auto add_points = [&](const std::vector<double>& r, const std::vector<double>& w, const SectionModel& sec,
                        const blade::ShapeTable& F, const blade::ShapeTable& L, const blade::ShapeTable& T) {
    for (std::size_t j = 0; j < r.size(); ++j) {
      const auto J = static_cast<Eigen::Index>(j);
      const double wm = w[j] * sec.mass_per_length_kg_m()[j], arm = r[j] - o.root_offset_m;
      const double wi = w[j] * sec.polar_inertia_per_length_kg_m()[j];
      const double prop = w[j] * propeller_inertia(r[j], sec.polar_inertia_per_length_kg_m()[j]);
      for (int k = 0; k < nl; ++k)
        for (int l = 0; l < nl; ++l) lag_softening(k, l) += o.omega_rad_s * o.omega_rad_s * w[j] * sec.mass_per_length_kg_m()[j] *
                                                     L.value(J, k) * L.value(J, l);
      for (int k = 0; k < modal.count[0]; ++k) {  // flap along z: f_z = -m w'', M_y = arm m w''
        root_force_per_qddot(modal.first[0] + k) -= wm * F.value(J, k);
        root_moment_per_qddot(modal.first[0] + k) += wm * arm * F.value(J, k);
      }
      for (int k = 0; k < modal.count[1]; ++k) {  // lag along -y: f_y = +m v'', M_z = arm f_y
        root_force_per_qddot(modal.first[1] + k) += wm * L.value(J, k);
        root_moment_per_qddot(modal.first[1] + k) += wm * arm * L.value(J, k);
      }
      for (int k = 0; k < modal.count[2]; ++k) {  // torsion about x
        root_moment_per_qddot(modal.first[2] + k) -= wi * T.value(J, k);
        root_moment_per_q(modal.first[2] + k) -= o.omega_rad_s * o.omega_rad_s * prop * T.value(J, k);
      }
    }
  };
  add_points(r_m, width_m, sections, flap, lag, torsion);
  if (rp.sections) add_points(rp.r_m, rp.width_m, *rp.sections, rp.flap, rp.lag, rp.torsion);
  end_load_extrapolation = Eigen::VectorXd::Zero(nm);
  for (int k = 0; k < nm; ++k)
    end_load_extrapolation(k) = modal.modes[static_cast<std::size_t>(k)].omega_rad_s * h <= 1.0 ? 1.0 : 0.0;
  if (rp.size() > 0)
    rp.forcing = std::make_unique<ModalForcing>(static_cast<std::size_t>(o.n_blades), rp.width_m, rp.flap, rp.lag, rp.torsion);
  forcing = std::make_unique<ModalForcing>(static_cast<std::size_t>(o.n_blades), width_m, flap, lag, torsion);

  if (o.inflow == InflowChoice::PetersHe) {
    inflow::PetersHeOptions p = o.peters_he;
    p.n_blades = o.n_blades;
    p.radius_m = o.radius_m;
    p.element_rbar.clear();
    p.element_width_rbar.clear();
    for (std::size_t j = 0; j < r_m.size(); ++j) {
      p.element_rbar.push_back(r_m[j] / o.radius_m);
      p.element_width_rbar.push_back(width_m[j] / o.radius_m);
    }
    peters_he = inflow::make_peters_he_model(p);
    const auto extrapolated = [&](const std::vector<inflow::HarmonicIndex>& states) {
      Eigen::VectorXd w(static_cast<Eigen::Index>(states.size()));
      for (std::size_t k = 0; k < states.size(); ++k)
        w(static_cast<Eigen::Index>(k)) = states[k].j <= o.inflow_forcing_extrapolated_max_radial_index ? 1.0 : 0.0;
      return w;
    };
    wake_forcing_extrapolated_c = extrapolated(peters_he->set.cosine);
    wake_forcing_extrapolated_s = extrapolated(peters_he->set.sine);
    all_wake_states_extrapolated =
        (wake_forcing_extrapolated_c.array() > 0.5).all() && (wake_forcing_extrapolated_s.array() > 0.5).all();
  }

  if (o.fuselage) {  // the operator must describe this rotor's disc (its lookups are in the hub's azimuth)
    const panel::RotorDiscGrid& g = o.fuselage->grid();
    const double tol_m = 1e-9 * o.radius_m;
    require(std::abs(g.rotor_radius_m - o.radius_m) <= tol_m, "fuselage operator: grid radius must equal radius_m",
            g.rotor_radius_m);
    require((g.hub_position_m - o.hub.hub_position_body_m).norm() <= tol_m,
            "fuselage operator: grid hub position must equal the rotor's hub position (distance, m)",
            (g.hub_position_m - o.hub.hub_position_body_m).norm());
    require(std::abs(g.shaft_tilt_forward_rad - o.hub.shaft_tilt_forward_rad) <= 1e-12,
            "fuselage operator: grid shaft tilt must equal the rotor's (rad)", g.shaft_tilt_forward_rad);
    require(g.counterclockwise_from_above == (o.hub.rotation == Rotation::CounterClockwiseFromAbove),
            "fuselage operator: grid rotation direction must equal the rotor's (1 = anticlockwise from above)",
            g.counterclockwise_from_above ? 1.0 : 0.0);
    require(o.fuselage->n_radial() >= 1 && o.fuselage->n_azimuth() >= 2,
            "fuselage operator: grid needs >= 1 radial station and >= 2 azimuths", o.fuselage->n_azimuth());
    for (const double r : r_m) {
      int index = -1;
      for (int i = 0; i < o.fuselage->n_radial(); ++i)
        if (std::abs(g.radial_stations_m[static_cast<std::size_t>(i)] - r) <= tol_m) index = i;
      fuselage_radial_index.push_back(index);
    }
    fuselage_row_lookup = true;
    for (std::size_t j = 0; j < fuselage_radial_index.size(); ++j)
      fuselage_row_lookup = fuselage_row_lookup && fuselage_radial_index[j] == static_cast<int>(j);
  }
}

RotorState make_rotor_state(const RotorModel& model) {
  RotorState s{0.0, make_modal_state(model.modal),
               Eigen::MatrixXd::Zero(model.modal.n_modes(), model.n_blades()), false,
               aero::LbBatch(model.lb_model, model.size()), inflow::PetersHeState{},
               Eigen::MatrixXd::Zero(model.n_elements(), model.n_blades()), false,
               Eigen::MatrixXd::Zero(model.n_elements(), model.n_blades()), false};
  if (model.peters_he) s.peters_he = inflow::make_state(*model.peters_he);
  return s;
}

RotorWorkspace::RotorWorkspace(const RotorModel& model)
    : fuselage_induced_body_m_s(model.size()),
      tension_scratch(2 * static_cast<std::size_t>(model.n_elements() + model.root_inertia.size()), 0.0),
      r_p_O_m(model.size()),
      psi_blade_rad(static_cast<std::size_t>(model.n_blades())),
      frames(static_cast<std::size_t>(model.n_blades())),
      R_A_from_O(static_cast<std::size_t>(model.n_blades()), Eigen::Matrix3d::Identity()),
      R_b_from_A(model.size(), Eigen::Matrix3d::Identity()),
      deflection(Eigen::MatrixXd::Zero(model.n_elements(), 6)),
      kinematics(Eigen::MatrixXd::Zero(model.n_elements(), 20)),
      u_air_b(model.size()),
      a_p_b(model.size()),
      r_p_A(model.size()),
      df_A(model.size()),
      dm_A(model.size()),
      pitch_rate_rad_s(model.size()),
      theta_ddot_rad_s2(model.size()),
      sections(model.size()),
      Q(Eigen::MatrixXd::Zero(model.modal.n_modes(), model.n_blades())),
      Q_end(Eigen::MatrixXd::Zero(model.modal.n_modes(), model.n_blades())),
      q_ddot(Eigen::MatrixXd::Zero(model.modal.n_modes(), model.n_blades())),
      lift_N_m(Eigen::MatrixXd::Zero(model.n_elements(), model.n_blades())),
      lift_extrapolated_N_m(Eigen::MatrixXd::Zero(model.n_elements(), model.n_blades())),
      tau_held_c(Eigen::VectorXd::Zero(model.peters_he ? model.peters_he->n_cos() : 0)),
      tau_held_s(Eigen::VectorXd::Zero(model.peters_he ? model.peters_he->n_sin() : 0)),
      lambda_elements(Eigen::MatrixXd::Zero(model.n_elements(), model.n_blades())),
      alpha_wake_shift_rad(model.size(), 0.0),
      azimuth_rad(Eigen::VectorXd::Zero(model.n_blades())),
      root_A(static_cast<std::size_t>(model.n_blades())),
      flap_rad(static_cast<std::size_t>(model.n_blades())),
      lag_rad(static_cast<std::size_t>(model.n_blades())),
      flap_rate_rad_s(static_cast<std::size_t>(model.n_blades())),
      root_inertia(model.root_inertia, model.n_blades(), model.modal.n_modes()) {
  if (model.peters_he) peters_he.emplace(*model.peters_he);
}

}  // namespace rotorsim::rotor
