// Helpers of the section-load tests: aerofoil models and a one-step driver of the load stage for a
// handful of sections with caller-chosen flows.
#pragma once

#include "rotorsim/aero/airfoil_library.hpp"
#include "rotorsim/aero/lb_batch.hpp"
#include "rotorsim/config/lb_parameters_file.hpp"
#include "rotorsim/rotor/section_loads.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace rotorsim::rotor::test {

inline aero::LbModel flat_plate_model(aero::LbMode mode) {
  aero::AirfoilData d = aero::flat_plate_airfoil(aero::IndicialForm::Compressible);
  return aero::LbModel(std::move(d.table), std::move(d.params), aero::LbOptions{mode, true});
}

inline aero::LbModel naca0012_model(aero::LbMode mode, bool shed_wake_lag = true) {
  aero::AirfoilData d =
      config::load_airfoil(std::string(ROTORSIM_SOURCE_DIR) + "/config/airfoils/naca0012_lb.yaml");
  return aero::LbModel(std::move(d.table), std::move(d.params), aero::LbOptions{mode, shed_wake_lag});
}

// n sections (n_blades blades of n / n_blades elements) with the same properties, each with its own
// air velocity in b.
struct OneStep {
  SectionModel model;
  SectionWorkspace ws;
  aero::LbBatch lb;
  OneStep(const aero::LbModel& m, const SectionProperties& props, std::size_t n, SectionLoadOptions opt = {},
          std::size_t n_blades = 1)
      : model(n_blades, std::vector<SectionProperties>(n / n_blades, props), opt), ws(n), lb(m, n) {}

  // One stage step from the steady L-B state at the same flow (so quasi-steady and steady unsteady
  // runs agree); u_b[p] is the air velocity relative to section p in b.
  void run(const std::vector<Eigen::Vector3d>& u_b, double rho, double a_sound, double dt = 0.002) {
    const std::size_t n = u_b.size();
    ux.resize(n);
    uy.resize(n);
    uz.resize(n);
    q.assign(n, 0.0);
    for (std::size_t p = 0; p < n; ++p) {
      ux[p] = u_b[p].x();
      uy[p] = u_b[p].y();
      uz[p] = u_b[p].z();
    }
    const SectionFlowInput in{{ux.data(), uy.data(), uz.data()}, q.data(), rho, a_sound};
    section_flow(model, in, ws);
    for (std::size_t p = 0; p < n; ++p)
      lb.set_steady(p, {ws.alpha_rad[p], 0.0, ws.mach[p], ws.speed_normal_m_s[p], model.chord_m()[p], dt});
    section_aero_loads(model, in, dt, lb, ws);
  }
  std::vector<double> ux, uy, uz, q;
};

inline double rel_err(double got, double want) { return std::abs(got - want) / std::max(std::abs(want), 1e-300); }

}  // namespace rotorsim::rotor::test
