// Size guard of the fuselage panel builds (see build_limits.hpp).
#include "rotorsim/config/build_limits.hpp"

#include "rotorsim/core/errors.hpp"

#include <Eigen/LU>
#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <new>

namespace rotorsim::config {

namespace {
std::atomic<bool> g_allow_large{false};

bool env_allows() {
  const char* e = std::getenv("ROTORSIM_ALLOW_LARGE");
  return e && std::strcmp(e, "1") == 0;
}

std::string describe(const PanelBuildSize& s) {
  std::string d = fmt::format("{} panels, {}", s.n_panels, s.neumann ? "neumann" : "direct");
  if (s.n_nodes) d += fmt::format(", rotor-plane operator of {} nodes x {} skews", s.n_nodes, s.n_skew);
  return d;
}
}  // namespace

double measured_lu_flop_rate() {
  // A 384 x 384 LU (1/4 of a 1500-panel body, 3.8e7 flop, about 10 ms), best of three: the rate the large LU
  // will see within a factor of about two (its blocked kernels run faster in cache-sized panels, the load of the
  // machine slower); enough to say minutes or hours before they are spent.
  const int n = 384;
  Eigen::MatrixXd A = Eigen::MatrixXd::Random(n, n);
  A.diagonal().array() += static_cast<double>(n);
  double best_s = 0.0;
  for (int k = 0; k < 3; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (lu.matrixLU()(0, 0) == 0.0) return 0.0;  // keeps the factorisation from being optimised away
    if (k == 0 || s < best_s) best_s = s;
  }
  return best_s > 0.0 ? 2.0 / 3.0 * n * n * n / best_s : 0.0;
}

PanelBuildSize estimate_panel_build(std::size_t n_panels, bool neumann, std::size_t n_nodes, int n_skew) {
  PanelBuildSize s{n_panels, neumann, n_nodes, n_skew, 0.0, 0.0};
  const double N = static_cast<double>(n_panels), cols = 6.0 + n_skew;
  s.bytes = 256.0 * N;  // the panels (corners, centroid, normal, frame, area: under 256 bytes each)
  if (neumann) {
    s.bytes += 16.0 * N * N;  // the assembled influence matrix and the LU's own copy, both alive in lu_.compute(A)
    s.lu_flop = 2.0 / 3.0 * N * N * N;
  }
  if (n_nodes) {
    // Onset columns and strengths (N x (6 + n_skew) each), the per-thread 3 x N rows, and the kept operator:
    // 18 doubles per node plus 3 per node and skew.
    s.bytes += 2.0 * 8.0 * N * cols + 64.0 * 8.0 * 3.0 * N + 8.0 * static_cast<double>(n_nodes) * (18.0 + 3.0 * n_skew);
  }
  return s;
}

void set_allow_large_builds(bool allow) { g_allow_large.store(allow); }
bool allow_large_builds() { return g_allow_large.load() || env_allows(); }

void guarded_panel_build(const std::string& what, const PanelBuildSize& size, const std::function<void()>& build) {
  if (size.bytes > kMaxPanelBuildBytes && !allow_large_builds())
    throw InputError(fmt::format(
        "{}: expected a panel build of at most {:g} GB (about 11 000 neumann panels; --allow-large or "
        "ROTORSIM_ALLOW_LARGE=1 to go on), got {} needing about {:.2f} GB; use a coarser mesh or evaluation grid, or method direct",
        what, kMaxPanelBuildBytes / 1e9, describe(size), size.bytes / 1e9));
  const bool report = size.bytes > kReportPanelBuildBytes;
  // The counts that set the time: N^2 kernel evaluations and the LU's flops (the 19 800-panel neumann build of
  // issue 18, 3.9e8 evaluations and 5.2e12 flop, took 8 min), and a kernel evaluation per node and panel.
  if (report) {
    // The LU has no progress of its own to show (one Eigen call), so its time is estimated before it starts.
    std::string lu;
    if (size.neumann) {
      const double rate = measured_lu_flop_rate();
      lu = rate > 0.0 ? fmt::format(", LU {:.2g} flop: about {:.0f} s at the {:.1f} GFLOP/s of a small LU timed just now",
                                    size.lu_flop, size.lu_flop / rate, rate / 1e9)
                      : fmt::format(", LU {:.2g} flop", size.lu_flop);
    }
    fmt::print(stderr, "{}: building {}: about {:.2f} GB, {:.2g} kernel evaluations{}...\n", what, describe(size),
               size.bytes / 1e9,
               (size.neumann ? static_cast<double>(size.n_panels) : 0.0) * static_cast<double>(size.n_panels) +
                   static_cast<double>(size.n_nodes) * static_cast<double>(size.n_panels),
               lu);
  }
  const auto t0 = std::chrono::steady_clock::now();
  try {
    build();
  } catch (const std::bad_alloc&) {
    throw InputError(fmt::format("{}: out of memory while building {} (estimated {:.2f} GB); use a coarser mesh or "
                                 "evaluation grid, or method direct", what, describe(size), size.bytes / 1e9));
  }
  if (report)
    fmt::print(stderr, "{}: built in {:.1f} s\n", what,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

}  // namespace rotorsim::config
