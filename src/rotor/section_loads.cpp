// Section flow conditions and aerodynamic loads of every blade element (one LbBatch step), the
// conventions and formulas documented in rotor/section_loads.hpp.
#include "rotorsim/rotor/section_loads.hpp"

#include "rotorsim/core/errors.hpp"
#include "rotorsim/rotor/flow_angle.hpp"

#include <cassert>
#include <cmath>
#include <string>

namespace rotorsim::rotor {

namespace {

void check(bool ok, const std::string& what) {
  if (!ok) throw InputError("rotor section model: " + what);
}

}  // namespace

SectionModel::SectionModel(std::size_t n_blades, const std::vector<SectionProperties>& stations,
                           SectionLoadOptions options)
    : n_blades_(n_blades), n_elements_(stations.size()), options_(options) {
  check(n_blades >= 1, "expected at least one blade, got 0");
  check(!stations.empty(), "expected at least one element station, got 0");
  for (std::size_t j = 0; j < stations.size(); ++j) {
    const SectionProperties& s = stations[j];
    const std::string at = "station " + std::to_string(j) + ": ";
    check(std::isfinite(s.chord_m) && s.chord_m > 0.0, at + "chord_m must be > 0, got " + std::to_string(s.chord_m));
    check(std::isfinite(s.mass_per_length_kg_m) && s.mass_per_length_kg_m >= 0.0,
          at + "mass_per_length_kg_m must be >= 0, got " + std::to_string(s.mass_per_length_kg_m));
    check(std::isfinite(s.polar_inertia_per_length_kg_m) && s.polar_inertia_per_length_kg_m >= 0.0,
          at + "polar_inertia_per_length_kg_m must be >= 0, got " + std::to_string(s.polar_inertia_per_length_kg_m));
    check(std::isfinite(s.quarter_chord_ahead_of_ea_m) && std::isfinite(s.cg_ahead_of_ea_m),
          at + "offsets must be finite");
  }
  const std::size_t n = size();
  chord_m_.resize(n);
  y_qc_m_.resize(n);
  mass_kg_m_.resize(n);
  inertia_kg_m_.resize(n);
  y_cg_m_.resize(n);
  for (std::size_t i = 0; i < n_blades_; ++i)
    for (std::size_t j = 0; j < n_elements_; ++j) {
      const std::size_t p = i * n_elements_ + j;
      chord_m_[p] = stations[j].chord_m;
      y_qc_m_[p] = stations[j].quarter_chord_ahead_of_ea_m;
      mass_kg_m_[p] = stations[j].mass_per_length_kg_m;
      inertia_kg_m_[p] = stations[j].polar_inertia_per_length_kg_m;
      y_cg_m_[p] = stations[j].cg_ahead_of_ea_m;
    }
}

SectionWorkspace::SectionWorkspace(std::size_t n)
    : alpha_rad(n, 0.0), mach(n, 0.0), speed_normal_m_s(n, 0.0), dynamic_pressure_Pa(n, 0.0),
      cn(n, 0.0), cc(n, 0.0), cm(n, 0.0), cl(n, 0.0), cd(n, 0.0), cn_circulatory(n, 0.0), cn_impulsive(n, 0.0),
      f_aero_b(n), m_aero_b(n), df_b(n), dm_b(n) {}

void section_flow(const SectionModel& model, const SectionFlowInput& in, SectionWorkspace& ws) noexcept {
  const std::size_t n = model.size();
  assert(ws.size() == n);
  const double inv_a = 1.0 / in.speed_of_sound_m_s;
  const double half_rho = 0.5 * in.density_kg_m3;
  for (std::size_t p = 0; p < n; ++p) {
    const double uy = in.u_air_b_m_s.y[p], uz = in.u_air_b_m_s.z[p];
    // Air from ahead is u_y < 0, so -u_y is the chordwise speed from the leading edge; + 0.0 turns a
    // -0.0 into +0.0, so that a section with no normal flow has alpha = 0, not pi (no jump in L-B's history).
    // flow_atan2: atan2 within an ulp, branch-free so that this loop vectorises.
    ws.alpha_rad[p] = flow_atan2(uz, -uy + 0.0);
    const double vn = std::sqrt(uy * uy + uz * uz);  // independence principle: the normal-to-span speed
    ws.speed_normal_m_s[p] = vn;
    ws.mach[p] = vn * inv_a;
    ws.dynamic_pressure_Pa[p] = half_rho * vn * vn;
  }
}

void section_aero_loads(const SectionModel& model, const SectionFlowInput& in, double dt_s, aero::LbBatch& lb,
                        SectionWorkspace& ws) noexcept {
  const std::size_t n = model.size();
  assert(lb.size() == n);
  section_flow(model, in, ws);
  // All elements of all blades in one batch step (bit-identical to lb_step per element).
  lb.step({ws.alpha_rad.data(), in.pitch_rate_rad_s, ws.mach.data(), ws.speed_normal_m_s.data(),
           model.chord_m().data()},
          dt_s,
          {ws.cn.data(), ws.cc.data(), ws.cm.data(), ws.cl.data(), ws.cd.data(), ws.cn_circulatory.data(),
           ws.cn_impulsive.data()});

  const bool radial_drag = model.options().yawed_drag == YawedFlowDrag::AlongTotalVelocity;
  const bool about_ea = model.options().moment_about_elastic_axis;
  const double half_rho = 0.5 * in.density_kg_m3;
  const double* chord = model.chord_m().data();
  const double* y_qc = model.quarter_chord_ahead_of_ea_m().data();
  for (std::size_t p = 0; p < n; ++p) {
    const double c = chord[p];
    const double qc = ws.dynamic_pressure_Pa[p] * c;  // q_n c (N/m per unit coefficient)
    const double fy = qc * ws.cc[p];                  // chord force, + towards the leading edge
    const double fz = qc * ws.cn[p];                  // normal force, + along z_b
    // Radial drag D u_x / V_n = (rho/2) V_n c c_d u_x (no division: zero at V_n = 0).
    const double fx = radial_drag ? half_rho * ws.speed_normal_m_s[p] * c * ws.cd[p] * in.u_air_b_m_s.x[p] : 0.0;
    ws.f_aero_b.x[p] = fx;
    ws.f_aero_b.y[p] = fy;
    ws.f_aero_b.z[p] = fz;
    // Quarter-chord moment plus r_qc x f with r_qc = (0, y_qc, 0): (y_qc f_z, 0, -y_qc f_x).
    const double arm = about_ea ? y_qc[p] : 0.0;
    ws.m_aero_b.x[p] = qc * c * ws.cm[p] + arm * fz;
    ws.m_aero_b.y[p] = 0.0;
    ws.m_aero_b.z[p] = -arm * fx;
  }
}

}  // namespace rotorsim::rotor
