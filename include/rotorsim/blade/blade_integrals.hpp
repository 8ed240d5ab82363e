// Rigid-blade integrals of a BladeDescription: blade mass, first and second mass moments about the
// rotor centre (flapping inertia I_β) and the Lock number γ = ρ a c R⁴ / I_β (classical definition).
#pragma once

#include "rotorsim/blade/blade_description.hpp"

namespace rotorsim::blade {

struct BladeIntegrals {
  double mass_kg;                    // ∫ m dr over [e·R, R]
  double first_moment_kg_m;          // ∫ m r dr  (r from the rotor centre)
  double flap_inertia_kg_m2;         // I_β = ∫ m r² dr about the rotor centre
  double hinge_inertia_kg_m2;        // ∫ m (r - e·R)² dr about the blade root
};

// Exact for the piecewise-linear mass table.
BladeIntegrals blade_integrals(const BladeDescription& blade);

// γ = ρ a c R⁴ / I_β with the flapping inertia about the rotor centre.
double lock_number(double air_density_kg_m3, double lift_slope_per_rad, double chord_m, double radius_m,
                   double flap_inertia_kg_m2);

}  // namespace rotorsim::blade
