// Classical fixed-step fourth-order Runge–Kutta for Eigen state vectors, with its workspace
// allocated once (construction); step() allocates nothing.
#pragma once

#include <Eigen/Core>

namespace rotorsim::math {

// Vector: an Eigen column vector type (fixed-size or Eigen::VectorXd).
template <class Vector = Eigen::VectorXd>
class Rk4 {
 public:
  explicit Rk4(Eigen::Index n = Vector::RowsAtCompileTime)
      : k1_(n), k2_(n), k3_(n), k4_(n), x_tmp_(n) {}

  Eigen::Index size() const { return k1_.size(); }

  // Advances x from t to t + h in place. `f(t, x, xdot)` writes dx/dt into xdot (no allocation).
  template <class F>
  void step(F&& f, double t, double h, Vector& x) {
    f(t, x, k1_);
    x_tmp_.noalias() = x + (0.5 * h) * k1_;
    f(t + 0.5 * h, x_tmp_, k2_);
    x_tmp_.noalias() = x + (0.5 * h) * k2_;
    f(t + 0.5 * h, x_tmp_, k3_);
    x_tmp_.noalias() = x + h * k3_;
    f(t + h, x_tmp_, k4_);
    x.noalias() += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
  }

 private:
  Vector k1_, k2_, k3_, k4_, x_tmp_;
};

}  // namespace rotorsim::math
