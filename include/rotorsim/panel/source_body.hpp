// A fuselage as constant-strength source panels and the two ways of finding the source strengths
// (paper §2.3): `direct`, the paper's eq. 8 (sigma from the onset normal velocity, no solve), and
// `neumann`, the full no-penetration solve A sigma = -n.V_onset with A dense and LU-factored once.
// Sign convention (Katz & Plotkin, panel_method.md §1): sigma > 0 pushes fluid outward, so eq. 8,
// written sigma = n.V in the paper's convention, reads sigma_i = -n_i.V_onset(c_i) here. Set-up code.
#pragma once

#include "rotorsim/panel/source_kernel.hpp"

#include <Eigen/Core>
#include <Eigen/LU>

#include <functional>
#include <string>
#include <vector>

namespace rotorsim::panel {

enum class SourceMethod { Direct, Neumann };
const char* to_string(SourceMethod m);
// "direct" | "neumann"; throws std::invalid_argument otherwise.
SourceMethod parse_source_method(const std::string& text);

class SourceBody {
 public:
  // Builds the body; for `neumann` assembles A_ij = n_i . v_j(c_i) (A_ii = 1/2) and LU-factors it.
  SourceBody(std::vector<Panel> panels, SourceMethod method, KernelOptions kernel = {});

  const std::vector<Panel>& panels() const { return panels_; }
  std::size_t size() const { return panels_.size(); }
  SourceMethod method() const { return method_; }
  const KernelOptions& kernel() const { return kernel_; }

  // Onset normal velocity m_i = n_i . (v_air - omega x c_i) at every collocation point. v_air_body is
  // the undisturbed air velocity relative to the body at the body origin (m/s, body axes), omega_body
  // the body's angular velocity (rad/s).
  Eigen::VectorXd onset_normal(const Eigen::Vector3d& v_air_body,
                               const Eigen::Vector3d& omega_body = Eigen::Vector3d::Zero()) const;
  // sigma = T m with T = -I (direct, eq. 8) or -A^{-1} (neumann); columns of M are independent onsets.
  Eigen::VectorXd strengths(const Eigen::VectorXd& onset_normal) const;
  Eigen::MatrixXd strengths(const Eigen::MatrixXd& onset_normals) const;

  // Perturbation velocity and potential at P (eqs 9-12): sums over all panels.
  Eigen::Vector3d induced_velocity(const Eigen::Vector3d& P, const Eigen::VectorXd& sigma) const;
  double induced_potential(const Eigen::Vector3d& P, const Eigen::VectorXd& sigma) const;
  // Perturbation velocity at every collocation point (self term from the + side, i.e. outside).
  std::vector<Eigen::Vector3d> surface_induced_velocity(const Eigen::VectorXd& sigma) const;

  // Bytes held (panels and, for neumann, the LU factors).
  std::size_t memory_bytes() const;

 private:
  std::vector<Panel> panels_;
  SourceMethod method_;
  KernelOptions kernel_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

// Runs body(i) for i in [0, n) on up to hardware_concurrency() threads (set-up use; each i must
// write only its own outputs, so the result does not depend on the thread count).
void parallel_for(std::size_t n, const std::function<void(std::size_t)>& body);

}  // namespace rotorsim::panel
