// Size guard of the fuselage panel builds (issue 18, unbounded work), written once for every place a source body and
// its rotor-plane operator are built (rotorsim panel, rotor, and the aircraft of trim, fly, run, ...): the memory is
// estimated from the panel and node counts before anything is allocated, printed on stderr with the stages as they
// run when the build is large, refused beyond kMaxPanelBuildBytes unless allowed, and a std::bad_alloc during the
// build becomes an InputError that says what was being built and how big it was.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace rotorsim::config {

// The peak accepted without --allow-large (2 GB): a Neumann body of about 11 000 panels (its N x N influence matrix
// and its LU copy, 16 N^2 bytes), far above the shipped meshes (under 3 000 panels, about 0.15 GB).
inline constexpr double kMaxPanelBuildBytes = 2e9;
// Builds estimated above this (100 MB) print the estimate and their stages.
inline constexpr double kReportPanelBuildBytes = 1e8;

struct PanelBuildSize {
  std::size_t n_panels = 0;
  bool neumann = false;
  std::size_t n_nodes = 0;  // rotor-plane operator nodes (radial x azimuth), 0 for a body alone
  int n_skew = 0;
  double bytes = 0.0;       // estimated peak
  double lu_flop = 0.0;     // 2/3 N^3 for neumann
};

PanelBuildSize estimate_panel_build(std::size_t n_panels, bool neumann, std::size_t n_nodes, int n_skew);

// Flop per second of a small dense LU timed now (about 30 ms): the rate a large build's LU time is estimated from.
double measured_lu_flop_rate();

// Process-wide: the CLI's --allow-large (or ROTORSIM_ALLOW_LARGE=1 in the environment) lifts the limit.
void set_allow_large_builds(bool allow);
bool allow_large_builds();

// Checks `size` against the limit (InputError naming `what`, the panel count and the estimate), prints the estimate
// when large, runs `build` (reporting its duration when large) and turns std::bad_alloc into an InputError.
void guarded_panel_build(const std::string& what, const PanelBuildSize& size, const std::function<void()>& build);

}  // namespace rotorsim::config
