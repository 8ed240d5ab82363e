// Source strengths by the direct eq. 8 or the Neumann solve, and induced-velocity sums (see source_body.hpp).
#include "rotorsim/panel/source_body.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <thread>

namespace rotorsim::panel {

const char* to_string(SourceMethod m) { return m == SourceMethod::Direct ? "direct" : "neumann"; }

SourceMethod parse_source_method(const std::string& t) {
  if (t == "direct") return SourceMethod::Direct;
  if (t == "neumann") return SourceMethod::Neumann;
  throw std::invalid_argument("source method: expected direct or neumann, got '" + t + "'");
}

void parallel_for(std::size_t n, const std::function<void(std::size_t)>& body) {
  const std::size_t n_threads = std::max<std::size_t>(1, std::min<std::size_t>(std::thread::hardware_concurrency(), n));
  if (n_threads <= 1 || n < 64) {
    for (std::size_t i = 0; i < n; ++i) body(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  const std::size_t chunk = 16;
  auto worker = [&] {
    for (;;) {
      const std::size_t start = next.fetch_add(chunk);
      if (start >= n) return;
      for (std::size_t i = start; i < std::min(n, start + chunk); ++i) body(i);
    }
  };
  std::vector<std::thread> threads;
  for (std::size_t t = 1; t < n_threads; ++t) threads.emplace_back(worker);
  worker();
  for (auto& th : threads) th.join();
}

SourceBody::SourceBody(std::vector<Panel> panels, SourceMethod method, KernelOptions kernel)
    : panels_(std::move(panels)), method_(method), kernel_(kernel) {
  if (panels_.empty()) throw std::invalid_argument("SourceBody: no panels");
  if (method_ == SourceMethod::Neumann) {
    const std::size_t n = panels_.size();
    Eigen::MatrixXd A(n, n);
    parallel_for(n, [&](std::size_t i) {
      const Panel& pi = panels_[i];
      for (std::size_t j = 0; j < n; ++j)
        A(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
            pi.normal.dot(source_velocity(panels_[j], pi.centroid, kernel_));
    });
    lu_.compute(A);
  }
}

Eigen::VectorXd SourceBody::onset_normal(const Eigen::Vector3d& v_air, const Eigen::Vector3d& omega) const {
  Eigen::VectorXd m(static_cast<Eigen::Index>(panels_.size()));
  for (std::size_t i = 0; i < panels_.size(); ++i) {
    const Panel& p = panels_[i];
    m(static_cast<Eigen::Index>(i)) = p.normal.dot(v_air - omega.cross(p.centroid));
  }
  return m;
}

Eigen::VectorXd SourceBody::strengths(const Eigen::VectorXd& m) const {
  if (method_ == SourceMethod::Direct) return -m;  // eq. 8
  return -lu_.solve(m);
}

Eigen::MatrixXd SourceBody::strengths(const Eigen::MatrixXd& M) const {
  if (method_ == SourceMethod::Direct) return -M;  // eq. 8
  return -lu_.solve(M);
}

Eigen::Vector3d SourceBody::induced_velocity(const Eigen::Vector3d& P, const Eigen::VectorXd& sigma) const {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (std::size_t j = 0; j < panels_.size(); ++j)
    v += sigma(static_cast<Eigen::Index>(j)) * source_velocity(panels_[j], P, kernel_);
  return v;
}

double SourceBody::induced_potential(const Eigen::Vector3d& P, const Eigen::VectorXd& sigma) const {
  double phi = 0.0;
  for (std::size_t j = 0; j < panels_.size(); ++j)
    phi += sigma(static_cast<Eigen::Index>(j)) * source_potential(panels_[j], P, kernel_);
  return phi;
}

std::vector<Eigen::Vector3d> SourceBody::surface_induced_velocity(const Eigen::VectorXd& sigma) const {
  std::vector<Eigen::Vector3d> v(panels_.size());
  parallel_for(panels_.size(), [&](std::size_t i) { v[i] = induced_velocity(panels_[i].centroid, sigma); });
  return v;
}

std::size_t SourceBody::memory_bytes() const {
  std::size_t b = panels_.size() * sizeof(Panel);
  if (method_ == SourceMethod::Neumann)
    b += static_cast<std::size_t>(lu_.matrixLU().size()) * sizeof(double) +
         static_cast<std::size_t>(lu_.permutationP().size()) * sizeof(int);
  return b;
}

}  // namespace rotorsim::panel
