// The loads held over the rigid body's RK4 stages (aircraft/aircraft_model.hpp, stage 4) against a CVODE reference
// that does not hold them (issue 15 item 6; docs/aircraft.md "Held loads vs a CVODE reference").
//
// aircraft_step evaluates every load once per frame at t_n and holds it over the four RK4 stages of the body; the
// rotor gets the body accelerations extrapolated from the two frames before, 2 a_{n-1} - a_{n-2} (aircraft_model.hpp). The REFERENCE integrates the same rigid body (eqs 39-47,
// aircraft::rigid_body_rates) with CVODE (BDF, Newton with a dense solver, rtol 1e-10) frame by frame, and:
//  - RE-EVALUATES at every right-hand-side call, from the current body state: the tail rotor's thrust and torque
//    (aircraft::tail_rotor_loads) with its induced inflow lambda0 as a 13th CVODE state, d lambda0/dt = Omega_tail
//    (C_T - 2 V_T lambda0) / (128 / (75 pi)) (tail_rotor.hpp's first-order inflow, integrated as the ODE instead of
//    the step's one exponential-Euler step per frame); the horizontal stabiliser and the fin
//    (aircraft::lifting_surface_loads), with the main-rotor wake's lambda_m and skew interpolated linearly between
//    the rotor states of the frame's ends; the fuselage's own loads (fuselage::fuselage_loads); gravity.
//  - takes the MAIN-ROTOR hub loads (which exist only at frame instants: the rotor is its own discrete scheme,
//    docs/rotor.md) as the piecewise-linear interpolation in time of the frame sequence the rotor produced, the
//    rotor being run along the reference's own trajectory: the loads at t_{n+1} are those of rotor_step at t_{n+1}
//    with the reference's body state there, so each frame is a fixed point (integrate [t_n, t_{n+1}] with the
//    guessed end loads, run the rotor at the end state, repeat until the end loads change by < 1e-10 relative).
//  - gives the rotor the body accelerations OF THE INSTANT (rigid_body_rates at t_{n+1} with the loads there: part
//    of the same fixed point), not the previous frame's. A second reference ("lagged") keeps a one-frame
//    lag (aircraft_step's before the extrapolation), so the lag's share is seen.
//  - at a control step (a frame instant), uses the rotor loads of the old controls as the left end of the interval
//    before it and those of the new controls after it (the loads jump with the blade pitch; interpolating across
//    the jump would anticipate the step).
// What the reference HOLDS like aircraft_step: the rotor itself (its modes, L-B and Peters-He states advance by
// rotor_step at the frame instants only; within a frame the rotor sees nothing of the body's motion), the controls
// over each frame (the pilot's input is a frame-wise hold by definition), the still air. So the difference
// measures the held loads, the RK4 truncation, the tail-inflow step and the acceleration lag: the frame coupling,
// not the rotor's own time-step error (a second comparison at dt = 0.5 ms shows how that coupling error shrinks,
// and aircraft_step at 0.5 ms against 2 ms shows the whole model's time-step difference, rotor included).
//
// The Bo105 of tests/support/bo105_aircraft.hpp (6-state inflow), trimmed by analysis::trim_aircraft in hover and
// at 80 kt, flown 2 s with +1 % lateral and +1 % longitudinal from the trim at t = 0.1 s.
#include "bo105_aircraft.hpp"

#include "rotorsim/aircraft/aircraft_model.hpp"
#include "rotorsim/analysis/aircraft_trim.hpp"
#include "rotorsim/core/errors.hpp"

#include <Eigen/Geometry>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace rotorsim::aircraft {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kKnot = 1852.0 / 3600.0;
constexpr double kDuration_s = 2.0;
constexpr double kStep_s = 0.1;
constexpr double kApparentMass = 128.0 / (75.0 * kPi);  // tail_rotor.hpp: the Pitt-Peters mean mode, per unit psi

AircraftOptions options_at(double dt_s) {
  AircraftOptions o = test::bo105_aircraft_options();
  o.main_rotor.dt_s = dt_s;
  return o;
}

// The pilot's input: +1 % lateral and +1 % longitudinal from the trim from t = 0.1 s (the frame instants n dt are
// not exact in binary: a 1 ns tolerance puts the step on the frame at 0.1 s).
PilotControls controls_at(const PilotControls& trim, double t_s) {
  PilotControls c = trim;
  if (t_s + 1e-9 >= kStep_s) {
    c.lateral_pct += 1.0;
    c.longitudinal_pct += 1.0;
  }
  return c;
}

bool same(const PilotControls& a, const PilotControls& b) {
  return a.collective_pct == b.collective_pct && a.longitudinal_pct == b.longitudinal_pct &&
         a.lateral_pct == b.lateral_pct && a.pedal_pct == b.pedal_pct;
}

// ---- stage 3 of aircraft_loads_frame at any body state, from the public headers --------------------------
struct Airframe {
  BodyForces total;  // tail rotor + horizontal stabiliser + fin + fuselage, about the CG, body axes
  TailRotorOutputs tail;
};

TailRotorInputs tail_inputs(const AircraftModel& m, const RigidBodyState& b, double tail_collective_rad) {
  const rotor::RotorOptions& ro = m.rotor->options();
  const Eigen::Vector3d wind_body = Eigen::Vector3d::Zero();  // still air
  TailRotorInputs ti;
  ti.collective_rad = tail_collective_rad;
  ti.main_rotor_omega_rad_s = ro.omega_rad_s;
  ti.density_kg_m3 = ro.density_kg_m3;
  ti.air_velocity_at_hub_body_m_s = wind_body - (b.uvw_m_s + b.pqr_rad_s.cross(m.tail_rotor.options.hub_position_body_m));
  return ti;
}

Airframe airframe_loads(const AircraftModel& m, const RigidBodyState& b, double lambda0, double tail_collective_rad,
                        double lambda_m, double skew_rad) {
  const rotor::RotorOptions& ro = m.rotor->options();
  const Eigen::Vector3d wind_body = Eigen::Vector3d::Zero();  // still air
  Airframe a;
  a.tail = tail_rotor_loads(m.tail_rotor, tail_inputs(m, b, tail_collective_rad), TailRotorState{lambda0});
  const RotorWakeAtTail wake{&m.main_disc, lambda_m * ro.omega_rad_s * ro.radius_m, skew_rad};
  const BodyForces hs = lifting_surface_loads(m.horizontal_stabiliser, b, wind_body, wake, ro.density_kg_m3).on_body;
  const BodyForces vf = lifting_surface_loads(m.vertical_fin, b, wind_body, wake, ro.density_kg_m3).on_body;
  const fuselage::FuselageLoads fl = fuselage::fuselage_loads(m.fuselage, b.uvw_m_s - wind_body, ro.density_kg_m3);
  a.total.force_N = a.tail.on_body.force_N + hs.force_N + vf.force_N + fl.force_N;
  a.total.moment_N_m = a.tail.on_body.moment_N_m + hs.moment_N_m + vf.moment_N_m + fl.moment_N_m;
  return a;
}

// d lambda0 / dt of the tail rotor's inflow (tail_rotor.hpp), per second.
double tail_inflow_rate(const AircraftModel& m, const TailRotorOutputs& t, double lambda0) {
  const TailRotorOptions& o = m.tail_rotor.options;
  const double vt = std::max(std::hypot(t.mu, t.lambda), o.inflow_floor);
  return o.gear_ratio * m.rotor->options().omega_rad_s * (t.thrust_coefficient - 2.0 * vt * lambda0) / kApparentMass;
}

double lambda_m_of(const rotor::RotorState& r) { return r.peters_he.lambda_m; }
double skew_of(const rotor::RotorState& r) { return 2.0 * std::atan(r.peters_he.distortion.skew_x); }

BodyForces add(const BodyForces& a, const BodyForces& b) { return {a.force_N + b.force_N, a.moment_N_m + b.moment_N_m}; }

// ---- a flight's samples at the frame instants ---------------------------------------------------------------
struct Sample {
  double t_s;
  RigidBodyState body;
};
using Trajectory = std::vector<Sample>;

Trajectory fly_aircraft_step(const AircraftModel& m, AircraftState st, const PilotControls& trim, long frames) {
  AircraftWorkspace ws(m);
  Trajectory tr{{0.0, st.body}};
  for (long n = 0; n < frames; ++n) {
    aircraft_step(m, controls_at(trim, static_cast<double>(n) * m.dt_s()), Eigen::Vector3d::Zero(), m.dt_s(), st, ws);
    tr.push_back({static_cast<double>(n + 1) * m.dt_s(), st.body});
  }
  return tr;
}

// ---- the CVODE reference --------------------------------------------------------------------------------------
constexpr int kN = 13;  // u v w, p q r, phi theta psi, north east down, lambda0 (tail rotor)

void to_y(const RigidBodyState& b, double lambda0, N_Vector y) {
  double* d = N_VGetArrayPointer(y);
  for (int i = 0; i < 3; ++i) {
    d[i] = b.uvw_m_s(i);
    d[3 + i] = b.pqr_rad_s(i);
    d[6 + i] = b.euler_rad(i);
    d[9 + i] = b.position_ned_m(i);
  }
  d[12] = lambda0;
}

RigidBodyState body_of(const double* d) {
  RigidBodyState b;
  for (int i = 0; i < 3; ++i) {
    b.uvw_m_s(i) = d[i];
    b.pqr_rad_s(i) = d[3 + i];
    b.euler_rad(i) = d[6 + i];
    b.position_ned_m(i) = d[9 + i];
  }
  return b;
}

struct ReferenceStats {
  long frames = 0, rotor_steps = 0, rhs_calls = 0, cvode_steps = 0;
  int max_iterations = 0;
  double worst_fixed_point = 0.0;  // largest relative change of the end loads at the accepted iterate
  double seconds = 0.0;
};

// Full: the reference (the top of the file). Lagged: the same with aircraft_step's one-frame lag of the accelerations
// into the rotor. Held: aircraft_step's own approximations in the reference's machinery (all loads of t_n held over
// the frame, the lag, the tail inflow by tail_rotor_step): it must reproduce aircraft_step to the RK4 truncation, a
// check that the reference's plumbing (state layout, rotor inputs, wake, interpolation ends) is the step's.
enum class Mode { Full, Lagged, Held };

class CvodeReference {
 public:
  CvodeReference(const AircraftModel& m, double rtol, Mode mode)
      : m_(m), lagged_(mode != Mode::Full), held_(mode == Mode::Held) {
    if (SUNContext_Create(nullptr, &ctx_) != 0) throw std::runtime_error("SUNContext_Create");
    y_ = N_VNew_Serial(kN, ctx_);
    atol_ = N_VNew_Serial(kN, ctx_);
    // Absolute floors far below what is compared (1e-5 m/s, 1e-4 deg/s): velocities 1e-10 m/s, rates and angles
    // 1e-12 rad(/s), positions 1e-9 m, the inflow ratio 1e-13.
    const double floors[kN] = {1e-10, 1e-10, 1e-10, 1e-12, 1e-12, 1e-12, 1e-12, 1e-12, 1e-12, 1e-9, 1e-9, 1e-9, 1e-13};
    for (int i = 0; i < kN; ++i) NV_Ith_S(atol_, i) = floors[i];
    N_VConst(0.0, y_);
    mem_ = CVodeCreate(CV_BDF, ctx_);
    check(CVodeInit(mem_, rhs, 0.0, y_), "CVodeInit");
    check(CVodeSVtolerances(mem_, rtol, atol_), "CVodeSVtolerances");
    A_ = SUNDenseMatrix(kN, kN, ctx_);
    ls_ = SUNLinSol_Dense(y_, A_, ctx_);
    check(CVodeSetLinearSolver(mem_, ls_, A_), "CVodeSetLinearSolver");
    check(CVodeSetUserData(mem_, this), "CVodeSetUserData");
    check(CVodeSetMaxNumSteps(mem_, 200000), "CVodeSetMaxNumSteps");
  }
  ~CvodeReference() {
    CVodeFree(&mem_);
    SUNLinSolFree(ls_);
    SUNMatDestroy(A_);
    N_VDestroy(atol_);
    N_VDestroy(y_);
    SUNContext_Free(&ctx_);
  }
  CvodeReference(const CvodeReference&) = delete;
  CvodeReference& operator=(const CvodeReference&) = delete;

  // Flies `frames` frames from the trimmed state (its body, rotor and tail-rotor states).
  Trajectory fly(const AircraftState& start, const PilotControls& trim, long frames) {
    const auto t0 = std::chrono::steady_clock::now();
    const double h = m_.dt_s();
    rotor::RotorWorkspace ws(*m_.rotor);
    ws_ = &ws;
    RigidBodyState body = start.body;
    double lambda0 = start.tail_rotor.lambda0;
    rotor::RotorState rotor_n = start.rotor;  // R_n: the rotor state at t_n
    // The instant t_0: the rotor at the trimmed state (the trim's zero accelerations as the first guess).
    Instant at = instant(rotor_n, body, lambda0, controls_at(trim, 0.0), rotor_n, zero_rates(), false);
    rotor::RotorState rotor_next = at.rotor_after;  // R_{n+1}
    Trajectory tr{{0.0, body}};
    bool have_previous = false;
    BodyForces previous_loads;
    RigidBodyRates previous_rates = zero_rates();
    for (long n = 0; n < frames; ++n) {
      const double tn = static_cast<double>(n) * h, tn1 = static_cast<double>(n + 1) * h;
      const PilotControls cn = controls_at(trim, tn), cn1 = controls_at(trim, tn1);
      seg_.t0 = tn;
      seg_.h = h;
      seg_.F0 = at.rotor_loads;
      seg_.lm0 = lambda_m_of(rotor_n);
      seg_.sk0 = skew_of(rotor_n);
      seg_.lm1 = lambda_m_of(rotor_next);
      seg_.sk1 = skew_of(rotor_next);
      seg_.tail_collective = m_.options().pedal.angle_rad(cn.pedal_pct);
      // The fixed point of the frame: the end loads F_{n+1} (old controls at a step) from the end state.
      // First guess: the loads and accelerations extrapolated linearly from the last two instants (held after a
      // control step, where they jumped).
      Instant end = at;
      if (have_previous) {
        end.rotor_loads = {2.0 * at.rotor_loads.force_N - previous_loads.force_N,
                           2.0 * at.rotor_loads.moment_N_m - previous_loads.moment_N_m};
        end.rates.uvw_dot_m_s2 = 2.0 * at.rates.uvw_dot_m_s2 - previous_rates.uvw_dot_m_s2;
        end.rates.pqr_dot_rad_s2 = 2.0 * at.rates.pqr_dot_rad_s2 - previous_rates.pqr_dot_rad_s2;
      }
      RigidBodyState body1;
      double lambda01 = 0.0, change = held_ ? 0.0 : 1.0;
      int it = 0;
      if (held_) {
        const double tail_collective = m_.options().pedal.angle_rad(cn.pedal_pct);
        const Airframe af = airframe_loads(m_, body, lambda0, tail_collective, seg_.lm0, seg_.sk0);
        seg_.held_total = add(at.rotor_loads, af.total);
        integrate(body, lambda0, tn, tn1, body1, lambda01);
        TailRotorState ts{lambda0};
        tail_rotor_step(m_.tail_rotor, tail_inputs(m_, body, tail_collective), h, ts);
        lambda01 = ts.lambda0;
        // The rotor's input as aircraft_step's stage 2: a_n, or 2 a_n - a_{n-1} (the trim's zero before the first).
        RigidBodyRates fed = at.rates;
        if (m_.options().extrapolate_body_acceleration) {
          fed.uvw_dot_m_s2 = 2.0 * at.rates.uvw_dot_m_s2 - previous_rates.uvw_dot_m_s2;
          fed.pqr_dot_rad_s2 = 2.0 * at.rates.pqr_dot_rad_s2 - previous_rates.pqr_dot_rad_s2;
        }
        end = instant(rotor_next, body1, lambda01, cn1, rotor_next, fed, true);
      }
      for (; !held_ && it < 60 && change > 1e-10; ++it) {
        seg_.F1 = end.rotor_loads;
        integrate(body, lambda0, tn, tn1, body1, lambda01);
        const Instant next = instant(rotor_next, body1, lambda01, cn, rotor_next, lagged_ ? at.rates : end.rates, true);
        change = relative_change(end.rotor_loads, next.rotor_loads);
        end = next;
      }
      stats_.max_iterations = std::max(stats_.max_iterations, it);
      stats_.worst_fixed_point = std::max(stats_.worst_fixed_point, change);
      // The right end becomes the next frame's start: with new controls, the rotor at t_{n+1} again (+ side).
      if (!held_ && !same(cn, cn1)) end = instant(rotor_next, body1, lambda01, cn1, rotor_next, lagged_ ? at.rates : end.rates, false);
      have_previous = same(cn, cn1);
      previous_loads = at.rotor_loads;
      previous_rates = at.rates;
      body = body1;
      lambda0 = lambda01;
      rotor_n = rotor_next;
      rotor_next = end.rotor_after;
      at = end;
      tr.push_back({tn1, body});
      ++stats_.frames;
    }
    stats_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ws_ = nullptr;
    return tr;
  }
  const ReferenceStats& stats() const { return stats_; }

 private:
  struct Segment {  // the frame being integrated: the rotor loads and wake interpolated over [t0, t0 + h]
    double t0 = 0, h = 0;
    BodyForces F0, F1;
    double lm0 = 0, lm1 = 0, sk0 = 0, sk1 = 0;
    double tail_collective = 0;
    BodyForces held_total;  // Mode::Held: the total load of t_n over the whole frame
  };
  struct Instant {  // the rotor at a frame instant: its loads on the body, the body's rates there, the state after
    BodyForces rotor_loads;
    RigidBodyRates rates{};
    rotor::RotorState rotor_after;
  };

  static RigidBodyRates zero_rates() {
    const Eigen::Vector3d z = Eigen::Vector3d::Zero();
    return {z, z, z, z};
  }
  static void check(int flag, const char* what) {
    if (flag < 0) throw std::runtime_error(std::string("CVODE: ") + what + " failed (" + std::to_string(flag) + ")");
  }
  static double relative_change(const BodyForces& a, const BodyForces& b) {
    return std::max((a.force_N - b.force_N).norm() / (1.0 + b.force_N.norm()),
                    (a.moment_N_m - b.moment_N_m).norm() / (1.0 + b.moment_N_m.norm()));
  }

  // The rotor stepped at a frame instant from `rotor_in` with the body state there and the controls. Its body
  // accelerations (the rotor's input) are those of the instant, rigid_body_rates with these loads: a fixed point,
  // iterated here when `one_pass` is false, else one pass of the frame's own iteration, starting from `input`; for
  // the lagged reference they are `input` itself (the previous instant's, as aircraft_step). The returned rates are
  // the instant's. The wake at the tail is that of `wake_state` (the rotor state at the instant, as
  // aircraft_loads_frame's).
  Instant instant(const rotor::RotorState& rotor_in, const RigidBodyState& b, double lambda0, const PilotControls& c,
                  const rotor::RotorState& wake_state, RigidBodyRates input, bool one_pass) {
    const rotor::MainRotorAngles ang =
        rotor::main_rotor_angles(m_.options().main_rigging, {c.collective_pct, c.longitudinal_pct, c.lateral_pct});
    const Airframe af = airframe_loads(m_, b, lambda0, m_.options().pedal.angle_rad(c.pedal_pct), lambda_m_of(wake_state),
                                       skew_of(wake_state));
    Instant out{BodyForces{}, zero_rates(), rotor_in};
    const int passes = (one_pass || lagged_) ? 1 : 60;
    for (int k = 0; k < passes; ++k) {
      rotor::RotorInputs ri;
      ri.body = {b.uvw_m_s, input.uvw_dot_m_s2, b.pqr_rad_s, input.pqr_dot_rad_s2};
      ri.theta0_rad = ang.theta0_rad;
      ri.theta1c_rad = ang.theta1c_rad;
      ri.theta1s_rad = ang.theta1s_rad;
      out.rotor_after = rotor_in;
      const rotor::RotorOutputs ro = rotor::rotor_step(*m_.rotor, ri, m_.dt_s(), out.rotor_after, *ws_);
      ++stats_.rotor_steps;
      // The blades' rigid share taken out when the model asks, as aircraft_loads_frame's stage 2 (rotor_rigid_inertia.hpp).
      BodyForces rigid;
      if (m_.options().subtract_blade_rigid_share)
        rigid = rigid_rotor_dalembert_load(m_.rotor_rigid, ri.body.uvw_body_m_s, ri.body.uvw_dot_body_m_s2,
                                           ri.body.pqr_body_rad_s, ri.body.pqr_dot_body_rad_s2);
      const BodyForces F{ro.body.force_N - rigid.force_N, ro.body.moment_about_cg_N_m - rigid.moment_N_m};
      const double change = k == 0 ? 1.0 : relative_change(out.rotor_loads, F);
      out.rotor_loads = F;
      out.rates = rigid_body_rates(m_.body, b, add(F, af.total));
      if (!lagged_) input = out.rates;
      if (change < 1e-12) break;
    }
    return out;
  }

  void integrate(const RigidBodyState& b0, double lambda0, double t0, double t1, RigidBodyState& b1, double& lambda01) {
    to_y(b0, lambda0, y_);
    check(CVodeReInit(mem_, t0, y_), "CVodeReInit");
    check(CVodeSetStopTime(mem_, t1), "CVodeSetStopTime");
    double t = t0;
    error_.clear();
    const int flag = CVode(mem_, t1, y_, &t, CV_NORMAL);
    if (flag < 0) throw std::runtime_error("CVODE: CVode failed (" + std::to_string(flag) + ") " + error_);
    long steps = 0;
    CVodeGetNumSteps(mem_, &steps);
    stats_.cvode_steps += steps;
    b1 = body_of(N_VGetArrayPointer(y_));
    lambda01 = NV_Ith_S(y_, 12);
  }

  static int rhs(double t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<CvodeReference*>(user);
    try {
      const Segment& s = self->seg_;
      const double w = std::clamp((t - s.t0) / s.h, 0.0, 1.0);
      const double* d = N_VGetArrayPointer(y);
      const RigidBodyState b = body_of(d);
      double* o = N_VGetArrayPointer(ydot);
      if (self->held_) {
        const RigidBodyRates r = rigid_body_rates(self->m_.body, b, s.held_total);
        for (int i = 0; i < 3; ++i) {
          o[i] = r.uvw_dot_m_s2(i);
          o[3 + i] = r.pqr_dot_rad_s2(i);
          o[6 + i] = r.euler_dot_rad_s(i);
          o[9 + i] = r.position_dot_ned_m_s(i);
        }
        o[12] = 0.0;  // advanced by tail_rotor_step after the frame
        ++self->stats_.rhs_calls;
        return 0;
      }
      const BodyForces rotor{(1.0 - w) * s.F0.force_N + w * s.F1.force_N, (1.0 - w) * s.F0.moment_N_m + w * s.F1.moment_N_m};
      const Airframe af =
          airframe_loads(self->m_, b, d[12], s.tail_collective, (1.0 - w) * s.lm0 + w * s.lm1, (1.0 - w) * s.sk0 + w * s.sk1);
      const RigidBodyRates r = rigid_body_rates(self->m_.body, b, add(rotor, af.total));
      for (int i = 0; i < 3; ++i) {
        o[i] = r.uvw_dot_m_s2(i);
        o[3 + i] = r.pqr_dot_rad_s2(i);
        o[6 + i] = r.euler_dot_rad_s(i);
        o[9 + i] = r.position_dot_ned_m_s(i);
      }
      o[12] = tail_inflow_rate(self->m_, af.tail, d[12]);
      ++self->stats_.rhs_calls;
      return 0;
    } catch (const std::exception& e) {
      self->error_ = e.what();
      return -1;
    }
  }

  const AircraftModel& m_;
  bool lagged_, held_;
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr, atol_ = nullptr;
  void* mem_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
  rotor::RotorWorkspace* ws_ = nullptr;
  Segment seg_;
  ReferenceStats stats_;
  std::string error_;
};

// ---- comparison ----------------------------------------------------------------------------------------------
// The nine compared quantities: u v w (m/s), p q r (deg/s), phi theta psi (deg).
using Nine = std::array<double, 9>;
constexpr std::array<const char*, 9> kNames = {"u", "v", "w", "p", "q", "r", "phi", "theta", "psi"};
constexpr std::array<const char*, 9> kUnits = {"m/s", "m/s", "m/s", "deg/s", "deg/s", "deg/s", "deg", "deg", "deg"};

Nine nine(const RigidBodyState& b) {
  return {b.uvw_m_s.x(), b.uvw_m_s.y(), b.uvw_m_s.z(), b.pqr_rad_s.x() / kDeg, b.pqr_rad_s.y() / kDeg,
          b.pqr_rad_s.z() / kDeg, b.euler_rad.x() / kDeg, b.euler_rad.y() / kDeg, b.euler_rad.z() / kDeg};
}

// Largest |a - b| over the common instants (a's step a multiple of b's or equal); with `responses`, each minus its
// own initial value (for flights that start from different trims).
Nine max_difference(const Trajectory& a, const Trajectory& b, bool responses = false) {
  Nine e{};
  const double ha = a[1].t_s - a[0].t_s, hb = b[1].t_s - b[0].t_s;
  const long stride_a = std::lround(hb > ha ? hb / ha : 1.0), stride_b = std::lround(ha > hb ? ha / hb : 1.0);
  const Nine a0 = nine(a.front().body), b0 = nine(b.front().body);
  for (std::size_t i = 0, j = 0; i < a.size() && j < b.size(); i += static_cast<std::size_t>(stride_a), j += static_cast<std::size_t>(stride_b)) {
    EXPECT_NEAR(a[i].t_s, b[j].t_s, 1e-9);
    const Nine x = nine(a[i].body), y = nine(b[j].body);
    for (std::size_t k = 0; k < 9; ++k)
      e[k] = std::max(e[k], std::abs(responses ? (x[k] - a0[k]) - (y[k] - b0[k]) : x[k] - y[k]));
  }
  return e;
}

// Largest |dx/dt| along a trajectory (differences between its frame instants).
Nine max_rate_of_change(const Trajectory& a) {
  Nine e{};
  for (std::size_t i = 1; i < a.size(); ++i) {
    const Nine x = nine(a[i].body), y = nine(a[i - 1].body);
    for (std::size_t k = 0; k < 9; ++k) e[k] = std::max(e[k], std::abs(x[k] - y[k]) / (a[i].t_s - a[i - 1].t_s));
  }
  return e;
}

Nine response(const Trajectory& a) {
  Nine e{};
  const Nine a0 = nine(a.front().body);
  for (const Sample& s : a) {
    const Nine x = nine(s.body);
    for (std::size_t k = 0; k < 9; ++k) e[k] = std::max(e[k], std::abs(x[k] - a0[k]));
  }
  return e;
}

void print_row(const char* label, const Nine& v) {
  std::printf("  %-44s", label);
  for (std::size_t k = 0; k < 9; ++k) std::printf(" %s %.2e", kNames[k], v[k]);
  std::printf("\n");
}

struct Trimmed {
  AircraftState state;
  PilotControls controls;
};

Trimmed trim_at(const AircraftModel& m, double speed_m_s) {
  AircraftState st = make_aircraft_state(m, {});
  AircraftWorkspace ws(m);
  analysis::FlightCondition c;
  c.airspeed_m_s = speed_m_s;
  const analysis::AircraftTrimResult r = analysis::trim_aircraft(m, c, {}, {}, st, ws);
  EXPECT_TRUE(r.converged);
  std::printf("  trim at %.0f kt, dt %.2f ms: %d iterations, %ld frames, largest residual %.1e; collective %.3f %%, "
              "longitudinal %.3f %%, lateral %.3f %%, pedal %.3f %%, pitch %.3f deg, roll %.3f deg\n",
              speed_m_s / kKnot, 1e3 * m.dt_s(), r.iterations, r.frames, r.residual.cwiseAbs().maxCoeff(),
              r.point.controls.collective_pct, r.point.controls.longitudinal_pct, r.point.controls.lateral_pct,
              r.point.controls.pedal_pct, r.point.pitch_rad / kDeg, r.point.roll_rad / kDeg);
  return {st, r.point.controls};
}

// The reference's airframe loads are aircraft_loads_frame's stage 3 written again from the public headers: at a
// frame instant they must be the step's own (same arithmetic), or the reference would fly another aircraft.
TEST(HeldLoadsCvode, TheReferenceAirframeLoadsAreTheStepsOwn) {
  const AircraftModel m(options_at(0.002));
  RigidBodyState b;
  b.uvw_m_s = {38.0, 2.0, 1.5};
  b.pqr_rad_s = {0.03, -0.02, 0.04};
  b.euler_rad = {0.05, -0.04, 0.3};
  AircraftState st = make_aircraft_state(m, b);
  AircraftWorkspace ws(m);
  const PilotControls c{45.0, 48.0, 52.0, 40.0};
  for (int n = 0; n < 40; ++n) aircraft_step(m, c, Eigen::Vector3d::Zero(), m.dt_s(), st, ws);
  const AircraftState before = st;
  const AircraftOutputs out = aircraft_step(m, c, Eigen::Vector3d::Zero(), m.dt_s(), st, ws);
  const Airframe a = airframe_loads(m, before.body, before.tail_rotor.lambda0, out.tail_collective_rad,
                                    lambda_m_of(before.rotor), skew_of(before.rotor));
  const BodyForces step = add(add(out.tail_rotor, out.horizontal_stabiliser), add(out.vertical_fin, out.fuselage));
  const double dF = (a.total.force_N - step.force_N).norm(), dM = (a.total.moment_N_m - step.moment_N_m).norm();
  std::printf("airframe loads, reference vs aircraft_step at a frame: |dF| %.2e N of %.1f N, |dM| %.2e N m of %.1f N m "
              "(tol 1e-9 relative: the same formulas in another order of summation)\n",
              dF, step.force_N.norm(), dM, step.moment_N_m.norm());
  EXPECT_LT(dF, 1e-9 * step.force_N.norm());
  EXPECT_LT(dM, 1e-9 * step.moment_N_m.norm());
  // The inflow's exponential-Euler step over a tiny step against the ODE's rate: equal to first order, the step's
  // (1 - exp(-s h)) / s = h (1 - s h / 2 + ...) with h = Omega_tail dt = 2.3e-5 rad of tail azimuth at 1e-7 s and the
  // slope s of order 1 per rad (tail_rotor.hpp): a relative difference of about 1e-5; tolerance 1e-4.
  TailRotorState ts{before.tail_rotor.lambda0};
  TailRotorInputs ti;
  ti.collective_rad = out.tail_collective_rad;
  ti.main_rotor_omega_rad_s = m.rotor->options().omega_rad_s;
  ti.density_kg_m3 = m.rotor->options().density_kg_m3;
  ti.air_velocity_at_hub_body_m_s = -(before.body.uvw_m_s + before.body.pqr_rad_s.cross(m.tail_rotor.options.hub_position_body_m));
  tail_rotor_step(m.tail_rotor, ti, 1e-7, ts);
  const double rate_step = (ts.lambda0 - before.tail_rotor.lambda0) / 1e-7;
  const double rate_ode = tail_inflow_rate(m, a.tail, before.tail_rotor.lambda0);
  std::printf("tail inflow rate: the step's over 1e-7 s %.9e /s, the reference's ODE %.9e /s (relative difference %.1e, "
              "tol 1e-4)\n", rate_step, rate_ode, std::abs(rate_step / rate_ode - 1.0));
  EXPECT_NEAR(rate_step, rate_ode, 1e-4 * std::abs(rate_ode));
}

struct Flight {
  const char* name;
  double speed_m_s;
};

TEST(HeldLoadsCvode, AircraftStepAgainstTheCvodeReference) {
  const Flight flights[] = {{"hover", 0.0}, {"80 kt", 80.0 * kKnot}};
  for (const Flight& f : flights) {
    std::printf("%s: 2 s from the trim, +1 %% lateral and +1 %% longitudinal at t = 0.1 s\n", f.name);
    const AircraftModel m2(options_at(0.002)), m05(options_at(0.0005));
    const Trimmed t2 = trim_at(m2, f.speed_m_s), t05 = trim_at(m05, f.speed_m_s);
    const long n2 = std::lround(kDuration_s / m2.dt_s()), n05 = std::lround(kDuration_s / m05.dt_s());

    const auto c0 = std::chrono::steady_clock::now();
    const Trajectory step2 = fly_aircraft_step(m2, t2.state, t2.controls, n2);
    const Trajectory step05 = fly_aircraft_step(m05, t05.state, t05.controls, n05);
    const double step_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
    CvodeReference ref2(m2, 1e-10, Mode::Full), ref05(m05, 1e-10, Mode::Full), lag2(m2, 1e-10, Mode::Lagged),
        loose2(m2, 1e-8, Mode::Full), held2(m2, 1e-10, Mode::Held);
    const Trajectory h2 = held2.fly(t2.state, t2.controls, n2);
    const Trajectory r2 = ref2.fly(t2.state, t2.controls, n2);
    const Trajectory r05 = ref05.fly(t05.state, t05.controls, n05);
    const Trajectory l2 = lag2.fly(t2.state, t2.controls, n2);
    const Trajectory q2 = loose2.fly(t2.state, t2.controls, n2);
    const char* labels[] = {"reference 2 ms", "reference 0.5 ms", "lagged reference 2 ms", "reference 2 ms rtol 1e-8",
                            "held reference 2 ms"};
    int li = 0;
    for (const auto* s : {&ref2.stats(), &ref05.stats(), &lag2.stats(), &loose2.stats(), &held2.stats()})
      std::printf("  %s: %ld frames, %ld rotor steps, %ld CVODE steps, %ld right sides, at most %d fixed-point "
                  "passes a frame (worst end-load change %.1e), %.2f s\n", labels[li++], s->frames, s->rotor_steps, s->cvode_steps,
                  s->rhs_calls, s->max_iterations, s->worst_fixed_point, s->seconds);
    std::printf("  aircraft_step: %.2f s for both flights\n", step_s);

    const Nine resp = response(r2);
    const Nine e2 = max_difference(step2, r2), e05 = max_difference(step05, r05), e_lag = max_difference(step2, l2);
    const Nine e_acc = max_difference(l2, r2), e_tol = max_difference(q2, r2);
    const Nine e_dt = max_difference(step05, step2, true), e05_vs_r2 = max_difference(step05, r2, true);
    std::printf("  max over 2 s (u v w m/s, p q r deg/s, phi theta psi deg):\n");
    print_row("response of the reference |x(t) - x(0)|", resp);
    print_row("aircraft_step 2 ms - reference 2 ms", e2);
    print_row("aircraft_step 2 ms - lagged reference 2 ms", e_lag);
    print_row("lagged reference - reference (the lag)", e_acc);
    print_row("aircraft_step 0.5 ms - reference 0.5 ms", e05);
    print_row("aircraft_step 0.5 ms - reference 2 ms (resp.)", e05_vs_r2);
    print_row("aircraft_step 0.5 ms - 2 ms (responses)", e_dt);
    print_row("reference rtol 1e-8 - rtol 1e-10", e_tol);
    const Nine e_held = max_difference(step2, h2);
    print_row("aircraft_step 2 ms - held reference 2 ms", e_held);
    const Nine xdot = max_rate_of_change(r2);
    for (std::size_t k = 0; k < 9; ++k)
      std::printf("  %-5s: error %.2e %s = %.2f %% of the response %.3f %s at 2 ms, %.2f of dt max|dx/dt| (%.3g %s/s); "
                  "%.2e at 0.5 ms (ratio %.2f)\n", kNames[k], e2[k], kUnits[k], 100.0 * e2[k] / resp[k], resp[k], kUnits[k],
                  e2[k] / (m2.dt_s() * xdot[k]), xdot[k], kUnits[k], e05[k], e2[k] / e05[k]);

    // Asserted. (1) The references are what they claim: every frame's fixed point converged, and the integration's
    // own error (rtol 1e-8 against 1e-10) is below 1 % of every difference it is used to measure.
    for (const auto* st : {&ref2.stats(), &ref05.stats(), &lag2.stats(), &loose2.stats()}) {
      EXPECT_LE(st->worst_fixed_point, 1e-10);
      EXPECT_LT(st->max_iterations, 60);
    }
    for (std::size_t k = 0; k < 9; ++k) EXPECT_LT(e_tol[k], 1e-2 * e2[k]) << kNames[k];
    // The held reference (aircraft_step's approximations in the reference's machinery) reproduces aircraft_step to
    // below 1e-2 of the differences measured: a plumbing mismatch (state layout, rotor inputs, wake, tail inputs)
    // would show at the size of those differences. It was 1e-3 until the rotor got the extrapolated accelerations:
    // v's difference in hover fell to 1.0e-4 m/s, where RK4 and CVODE on the same held loads still differ by 1.1e-7
    // m/s (their own integrations, measured 2026-12-17).
    for (std::size_t k = 0; k < 9; ++k) EXPECT_LT(e_held[k], 1e-2 * e2[k]) << kNames[k];
    // (2) The rates' coupling error at the 2 ms frame below 5 % of their response: a budget set here (not a figure
    // from a source): the coupling must be a small part of the model's error against flight test, for which the
    // paper gives only words ("very good" on-axis, "reasonable" off-axis correlation, Fig. 17). Measured 0.6-2.9 %.
    // (3) It is a first-order error (a zero-order hold over the frame, a one-frame lag): it falls about 4 times
    // when dt does (measured 4.0-6.5 for the rates); asserted at least 2, which an error that did not vanish with
    // the frame would fail.
    for (std::size_t k = 3; k < 6; ++k) {
      EXPECT_LT(e2[k], 0.05 * resp[k]) << f.name << " " << kNames[k];
      EXPECT_GT(e2[k] / e05[k], 2.0) << f.name << " " << kNames[k];
    }
    std::printf("  asserted: fixed points converged (1e-10), reference rtol error < 1 %% of each difference, rates' error "
                "< 5 %% of the response at 2 ms, rates' error 2 ms / 0.5 ms > 2\n");
  }
}

}  // namespace
}  // namespace rotorsim::aircraft
