// The blade lift's response to the wake's own inflow, taken implicitly over a step (linearly implicit Euler on the
// loads-wake loop). The rotor holds the lift of t_n over the step while the wake advances (peters_he.hpp); when the
// step is long against the wake's fast states, that explicit loop is a fixed-point iteration lambda -> lambda_ss(L(lambda))
// whose gain exceeds 1 (docs/rotor.md, "The 20 deg step"). With the lift's linear response L = L_n - g (lambda -
// lambda_n) (g = -dL/dlambda >= 0 per element, the caller's), eq 14's forcing is tau = tau_n - G (x - x_n) with
//     G_ij = sum_blades sum_elements p_i g s_j,
// p_i the element's row of the forcing projection (generalized_forcing: phi dr cos/sin(m psi) / (pi rho Omega^2 R^3),
// halved for m = 0) and s_j its row of eq 13's inflow (phi cos/sin(m psi)), in the step's wind axes. The RK4 step with
// tau_n held gives the increment D; the lift's response taken at the end of the step (backward Euler on that term)
// makes it D' with (I + (h/2) M^-1 G) D' = D (the 1/2 of M x' + V L^-1 x = tau/2). The fixed points are unchanged
// (D = 0 <=> D' = 0); only the step's approach to them is damped. Allocation-free; O(N_b N_e n^2 + n^3) a step,
// n the state count (33 states, 4 x 20 elements: about 0.1 M multiply-adds), so it is for long steps.
#pragma once

#include "rotorsim/inflow/peters_he.hpp"

namespace rotorsim::inflow {

// Replaces the step's increment ws.a - ws.a0, ws.b - ws.b0 (wind axes) by D' (see the top of the file), from
// ws.lift_slope at the forcing's blade azimuths (ws.blade_azimuth_rad) and the step h in units of 1/Omega.
void implicit_lift_correction(const PetersHeModel& model, const InflowInputs& in, double h, PetersHeWorkspace& ws);

}  // namespace rotorsim::inflow
