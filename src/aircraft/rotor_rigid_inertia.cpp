// The rotor's rigid share of the hub loads (rotor_rigid_inertia.hpp).
#include "rotorsim/aircraft/rotor_rigid_inertia.hpp"

#include "rotorsim/core/errors.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <string>

namespace rotorsim::aircraft {

RotorRigidInertia rotor_rigid_inertia(const rotor::RotorModel& rotor) {
  const rotor::RotorOptions& o = rotor.options();
  if (o.n_blades < 2)
    throw InputError("aircraft: the rotor's rigid share needs at least 2 evenly spaced blades (got " +
                     std::to_string(o.n_blades) + ")");
  // One blade's mass and first moment of height above the hub; evenly spaced blades put the CG on the shaft.
  double m = 0.0, mz = 0.0;
  const std::vector<double>& mass_per_length = rotor.sections.mass_per_length_kg_m();
  for (std::size_t j = 0; j < rotor.r_m.size(); ++j) {
    const double dm = rotor.width_m[j] * mass_per_length[j];
    m += dm;
    mz += dm * (rotor.r_m[j] - o.root_offset_m) * std::sin(o.precone_rad);
  }
  const rotor::RootInertiaPoints& rp = rotor.root_inertia;  // the blade inboard of the cut-out, in eq 80 too
  for (std::size_t j = 0; j < rp.r_m.size(); ++j) {
    const double dm = rp.width_m[j] * rp.sections->mass_per_length_kg_m()[j];
    m += dm;
    mz += dm * (rp.r_m[j] - o.root_offset_m) * std::sin(o.precone_rad);
  }
  RotorRigidInertia r;
  r.mass_kg = o.n_blades * m;
  const double zc = m > 0.0 ? mz / m : 0.0;
  // The shaft's up direction in body axes: O's z (R_O_from_body's third row; the mirror of a clockwise rotor
  // flips O's y only).
  const Eigen::Vector3d up = rotor.hub.R_O_from_body.row(2).transpose().normalized();
  r.cg_body_m = o.hub.hub_position_body_m + zc * up;
  return r;
}

BodyForces rigid_rotor_dalembert_load(const RotorRigidInertia& g, const Eigen::Vector3d& uvw_m_s,
                                      const Eigen::Vector3d& uvw_dot_m_s2, const Eigen::Vector3d& pqr_rad_s,
                                      const Eigen::Vector3d& pqr_dot_rad_s2) {
  const Eigen::Vector3d& c = g.cg_body_m;
  const Eigen::Vector3d a_c =
      uvw_dot_m_s2 + pqr_rad_s.cross(uvw_m_s) + pqr_dot_rad_s2.cross(c) + pqr_rad_s.cross(pqr_rad_s.cross(c));
  BodyForces f;
  f.force_N = -g.mass_kg * a_c;
  f.moment_N_m = c.cross(f.force_N);
  return f;
}

}  // namespace rotorsim::aircraft
