// Elastic rates for the blade kinematics (issue 14: "Elastic rates either from the corrected stencils of
// eqs 75–76 (the paper's scheme) or from the modal rates: implement both, compare them in a test, document
// the default"). Eqs 62–63 need dw/dt and d2w/dt2 of the flap/lag deflection at each element (and of the
// torsion angle, paper §6.0.2). Both ways work on the modal coordinates: w(r, t) = sum_j phi_j(r) q_j(t) is
// linear in q, so a stencil applied to q and then multiplied by the sampled shapes is the stencil applied
// to w at the stations, at n_modes instead of n_elements values per DOF and blade.
//
//  - Modal rates (the default): q_dot is the propagator's own, exact for the FOH forcing
//    (modal_response.hpp); q_ddot = Q/M - 2 zeta w q_dot - w^2 q, the modal equation at the same instant,
//    with the generalised force Q at that instant. Both refer to t_n, the time of the state.
//  - Stencils (paper eqs 75–76, corrected in DESIGN.md; math/stencils.hpp): five samples q(t_n),
//    ..., q(t_n - 4h). Eq 75 needs the value one step AFTER the instant it differentiates, so with q(t_n) the
//    newest sample the estimates refer to t_n - h: the kinematics at t_n either use them one frame late
//    (an error of about h q_ddot in q_dot, first order) or wait a frame.
//
// The default, with the numbers of tests/rotor/test_modal_rates.cpp (a mode at 1.12P, zeta = 0.02, driven
// from rest at 1P and 4P; max errors over 1..10 s relative to the maximum of each exact rate):
//      step              modal at t_n        | eqs 75, 76 at t_n - h | eqs 75, 76 used at t_n
//                        q_dot     q_ddot    | q_dot     q_ddot      | q_dot     q_ddot
//      2 ms              9.9e-4    7.8e-4    | 5.7e-4    2.3e-3      | 9.9e-2    1.3e-1
//      20 deg (7.86 ms)  1.5e-2    1.2e-2    | 2.3e-2    5.5e-2      | 3.9e-1    5.1e-1
// The modal-rate errors are those of the FOH interpolation of the forcing, ~(nu h)^2/12 of each harmonic's
// share. At its own instant eq 75 is as good (its truncation error +(nu h)^2/12 nearly cancels the FOH's
// amplitude loss in the q it differentiates), eq 76 is 3-5 times worse; at t_n, where the kinematics need
// them, the stencils are 25-170 times worse. The modal rates also need no start-up history (the stencils
// have none for the first four frames) and cost nothing beyond the propagator: kDefaultElasticRates is Modal.
// Caveat for the rotor step: q_ddot needs Q at t_n, and Q holds the inertial loads, which contain the
// elastic acceleration itself through eqs 71 and 77; the part along the mode is the M q'' of the left-hand
// side and must not be in Q again; the rest (cross-coupling of large deflections) can use the last q_ddot.
#pragma once

#include "rotorsim/rotor/modal_response.hpp"

#include <Eigen/Core>

#include <array>

namespace rotorsim::rotor {

enum class ElasticRates { Modal, Stencil };
inline constexpr ElasticRates kDefaultElasticRates = ElasticRates::Modal;

// Modal accelerations at the instant of `state`: q_ddot = Q/M - 2 zeta w q_dot - w^2 q, with Q (n_modes x
// n_blades, N or N m) the generalised force at that instant. Allocation-free.
void modal_acceleration(const ModalResponseModel& model, const Eigen::Ref<const Eigen::MatrixXd>& Q,
                        const ModalState& state, Eigen::Ref<Eigen::MatrixXd> q_ddot);

// The short history the stencils need: the last five q (n_modes x n_blades), a ring buffer, part of the
// rotor state when the stencil rates are chosen (a plain value: a copy replays exactly).
struct StencilHistory {
  std::array<Eigen::MatrixXd, 5> q;
  int newest = 0;  // slot of q(t_n)
  int count = 0;   // samples pushed, saturating at 5
};

// Empty history sized for the model (the only allocation).
StencilHistory make_stencil_history(const ModalResponseModel& model);

// Records q(t_n) after a step. Allocation-free.
void push_sample(StencilHistory& history, const Eigen::Ref<const Eigen::MatrixXd>& q);

// Rates at t_n - dt (one step behind the newest sample): q_dot by eq 75 (corrected), q_ddot by eq 76
// (corrected) fed with the midpoint rates (q(t + dt) - q(t))/dt at t + dt/2, ..., t - 5dt/2.
// Returns false (outputs untouched) until five samples are in. Allocation-free.
bool stencil_rates(const StencilHistory& history, double dt_s, Eigen::Ref<Eigen::MatrixXd> q_dot,
                   Eigen::Ref<Eigen::MatrixXd> q_ddot);

}  // namespace rotorsim::rotor
