// `rotorsim panel`: the fuselage source-panel model (paper §2.3) on any mesh, the paper's §3.1 ROBIN
// rotor-plane case (eqs 51-53), and the ROBIN mesh generator (`rotorsim panel robin-mesh`).
#include "command_registry.hpp"
#include "option_validators.hpp"
#include "python_tools.hpp"

#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/config/build_limits.hpp"
#include "rotorsim/config/fuselage_flow_build.hpp"
#include "rotorsim/config/fuselage_mesh_config.hpp"
#include "rotorsim/config/mesh_file.hpp"
#include "rotorsim/config/text_file.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/panel/mesh.hpp"
#include "rotorsim/panel/robin.hpp"
#include "rotorsim/panel/rotor_plane_case.hpp"
#include "rotorsim/panel/rotor_plane_operator.hpp"
#include "rotorsim/panel/source_body.hpp"

#include <Eigen/Geometry>
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace rotorsim::cli {
namespace {

using Eigen::Vector3d;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Bounds of what the command takes (refused outside, exit 2). The source-panel flow is linear in the onset, but
// its squares (Cp) and the 1/r^2 field of each panel overflow long before the double range ends: 1e300 m/s gave
// Cp = -nan. The bounds are far beyond any use (1000 m/s is about Mach 3 for an incompressible model; 100 rad/s is
// 16 rev/s of the body; 1e6 m is 1000 km from a fuselage) and far inside the range where r^2 and |V|^2 are exact.
constexpr double kMaxOnsetSpeed_m_s = 1000.0;
constexpr double kMaxBodyRate_rad_s = 100.0;
constexpr double kMaxPointDistance_m = 1e6;

// Three comma-separated finite numbers, each of magnitude at most `limit` (in `unit`).
Vector3d parse_triplet(const std::string& text, const std::string& option, double limit, const char* unit) {
  const std::string what = fmt::format("three finite numbers X,Y,Z in [{:g}, {:g}] {}", -limit, limit, unit);
  std::stringstream ss(text);
  std::string cell;
  std::vector<double> v;
  while (std::getline(ss, cell, ',')) {
    double d = 0.0;
    if (!parse_double(cell, d)) throw InputError(fmt::format("{}: expected {}, got '{}'", option, what, text));
    if (std::abs(d) > limit) throw InputError(fmt::format("{}: expected {}, got {:g}", option, what, d));
    v.push_back(d);
  }
  if (v.size() != 3 || text.back() == ',') throw InputError(fmt::format("{}: expected {}, got '{}'", option, what, text));
  return {v[0], v[1], v[2]};
}

std::vector<Vector3d> read_points(const std::string& path) {
  std::istringstream in(config::read_text_file(path, "--points file"));
  std::string line;
  if (!std::getline(in, line) || line.find("x,y,z") != 0)
    throw InputError(fmt::format("{}:1: expected the header 'x,y,z', got '{}'", path, line));
  std::vector<Vector3d> pts;
  for (int ln = 2; std::getline(in, line); ++ln) {
    if (line.empty()) continue;
    try {
      pts.push_back(parse_triplet(line, "", kMaxPointDistance_m, "m"));
    } catch (const InputError&) {
      throw InputError(fmt::format("{}:{}: expected x,y,z in metres, each in [-1e6, 1e6], got '{}'", path, ln, line));
    }
  }
  return pts;
}

// The last guard before a file is written: a non-finite result (which the bounds above should make impossible)
// fails the command with exit 3 naming what and where, and the file is not written.
void require_finite(const double* v, int n, const std::string& file, const std::string& what) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i]))
      throw DivergenceError(fmt::format("{}: not written: {} is {} (not finite)", file, what, v[i]));
}

std::FILE* open_out(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw InputError(fmt::format("{}: cannot open for writing", path));
  return f;
}

std::vector<panel::Panel> load_panels(const std::string& path, const panel::MeshTransform& T, double warp) {
  int n_split = 0;
  panel::SurfaceMesh mesh = config::load_mesh(path, T, &n_split);
  panel::MeshReport rep;
  panel::MeshCheckOptions opt;
  opt.warp_split_threshold = warp;
  auto panels = panel::build_panels(mesh, &rep, opt);
  fmt::print("{}: {} vertices\n", path, mesh.vertices.size());
  if (n_split) fmt::print("warning: {} polygon(s) with more than four corners fanned into triangles\n", n_split);
  for (const auto& m : rep.messages()) fmt::print("{}\n", m);
  if (panels.empty()) throw InputError(fmt::format("{}: no usable panels after the checks", path));
  return panels;
}

struct MeshOptions {
  std::string mesh, points, out, surface, vinf, omega = "0,0,0", method = "direct";
  double scale = 1.0;
};

void run_mesh(const MeshOptions& o) {
  if (o.vinf.empty()) throw InputError("--vinf: required with --mesh (free stream U,V,W in m/s, mesh axes)");
  if (!o.points.empty() && o.out.empty()) throw InputError("--out: required with --points");
  if (o.points.empty() && !o.out.empty()) throw InputError("--points: required with --out");
  const panel::SourceMethod method = o.method == "neumann" ? panel::SourceMethod::Neumann : panel::SourceMethod::Direct;
  const Vector3d V = parse_triplet(o.vinf, "--vinf", kMaxOnsetSpeed_m_s, "m/s"),
                 W = parse_triplet(o.omega, "--omega", kMaxBodyRate_rad_s, "rad/s");
  if (!o.surface.empty() && V.norm() == 0.0 && W.norm() == 0.0)
    throw InputError("--vinf, --omega: expected a nonzero onset with --surface (Cp is relative to it), got 0,0,0 and 0,0,0");
  const std::vector<Vector3d> pts = o.points.empty() ? std::vector<Vector3d>{} : read_points(o.points);
  panel::MeshTransform T;
  T.scale = o.scale;
  const auto panels = load_panels(o.mesh, T, 0.02);
  const auto t0 = Clock::now();
  std::unique_ptr<panel::SourceBody> built;
  config::guarded_panel_build("rotorsim panel --mesh " + o.mesh,
                              config::estimate_panel_build(panels.size(), method == panel::SourceMethod::Neumann, 0, 0),
                              [&] { built = std::make_unique<panel::SourceBody>(panels, method); });
  const panel::SourceBody& body = *built;
  const Eigen::VectorXd sigma = body.strengths(body.onset_normal(V, W));
  fmt::print("panels: {}, method {}, precompute {:.3f} s, memory {:.2f} MB\n", body.size(), panel::to_string(method),
             seconds_since(t0), body.memory_bytes() / 1e6);
  if (!o.points.empty()) {
    std::vector<Vector3d> vel(pts.size());
    for (std::size_t n = 0; n < pts.size(); ++n) {
      vel[n] = body.induced_velocity(pts[n], sigma);
      require_finite(vel[n].data(), 3, o.out, fmt::format("the induced velocity at point {} ({:g}, {:g}, {:g}) m", n + 1,
                                                         pts[n].x(), pts[n].y(), pts[n].z()));
    }
    std::FILE* f = open_out(o.out);
    std::fprintf(f, "x,y,z,u,v,w\n");
    for (std::size_t n = 0; n < pts.size(); ++n) {
      const Vector3d& P = pts[n];
      const Vector3d& v = vel[n];
      std::fprintf(f, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", P.x(), P.y(), P.z(), v.x(), v.y(), v.z());
    }
    std::fclose(f);
    fmt::print("{}: induced velocity at {} points\n", o.out, pts.size());
  }
  if (!o.surface.empty()) {
    const auto vs = body.surface_induced_velocity(sigma);
    std::vector<Vector3d> vt(body.size());
    std::vector<double> cp(body.size());
    double cp_min = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < body.size(); ++i) {
      const auto& p = body.panels()[i];
      const Vector3d onset = V - W.cross(p.centroid);
      vt[i] = onset + vs[i];
      cp[i] = 1.0 - vt[i].squaredNorm() / onset.squaredNorm();
      const double row[5] = {sigma(static_cast<Eigen::Index>(i)), vt[i].x(), vt[i].y(), vt[i].z(), cp[i]};
      require_finite(row, 5, o.surface, fmt::format("the source strength, surface velocity or Cp of panel {} (centroid {:g}, {:g}, {:g} m; "
                                                   "local onset {:g} m/s)", i + 1, p.centroid.x(), p.centroid.y(),
                                                   p.centroid.z(), onset.norm()));
      cp_min = std::min(cp_min, cp[i]);
    }
    std::FILE* f = open_out(o.surface);
    std::fprintf(f, "cx,cy,cz,nx,ny,nz,area,sigma,u,v,w,cp\n");
    for (std::size_t i = 0; i < body.size(); ++i) {
      const auto& p = body.panels()[i];
      std::fprintf(f, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", p.centroid.x(), p.centroid.y(),
                   p.centroid.z(), p.normal.x(), p.normal.y(), p.normal.z(), p.area, sigma(static_cast<Eigen::Index>(i)),
                   vt[i].x(), vt[i].y(), vt[i].z(), cp[i]);
    }
    std::fclose(f);
    fmt::print("{}: {} panels, Cp_min {:.4f}\n", o.surface, body.size(), cp_min);
  }
}

void run_case(const std::string& case_file, const std::string& out_dir, bool plot) {
  const config::ConfigNode root = config::ConfigNode::load_file(case_file);
  root.expect_keys({"fuselage_mesh", "rotor_plane_case"});
  const config::FuselageMeshConfig fm = config::parse_fuselage_mesh(root.child("fuselage_mesh"));
  const config::RotorPlaneCaseConfig rc = config::parse_rotor_plane_case(root.child("rotor_plane_case"));
  const panel::RotorPlaneCase c = config::rotor_plane_case(rc, fm);
  const auto panels = load_panels(fm.mesh_path, config::mesh_transform(fm), fm.warp_split_threshold);
  std::filesystem::create_directories(out_dir);
  const panel::RotorDiscGrid grid = panel::case_disc_grid(c);
  panel::FuselageOnset onset;
  onset.v_air_body = panel::case_v_air_body(c);

  struct Result {
    std::string method;
    std::vector<panel::NormalisedPerturbation> grid, lines[3];
  };
  std::vector<Result> results;
  const struct {
    const char* name;
    char along;
    double at;
  } lines[3] = {{"Y=0", 'x', 0.0}, {"X=0", 'y', 0.0}, {"X=1.4", 'y', 1.4}};
  for (const auto& mname : rc.methods) {
    const panel::SourceMethod method = panel::parse_source_method(mname);
    const auto t0 = Clock::now();
    std::unique_ptr<panel::SourceBody> built;
    std::unique_ptr<panel::RotorPlaneOperator> built_op;
    double t_body = 0.0;
    config::guarded_panel_build(
        case_file + ": " + mname,
        config::estimate_panel_build(panels.size(), method == panel::SourceMethod::Neumann,
                                     grid.radial_stations_m.size() * static_cast<std::size_t>(grid.n_azimuth), grid.n_skew),
        [&] {
          built = std::make_unique<panel::SourceBody>(panels, method);
          t_body = seconds_since(t0);
        });
    const panel::SourceBody& body = *built;
    const auto t1 = Clock::now();
    config::guarded_panel_build(case_file + ": " + mname + " rotor-plane operator",
                                config::estimate_panel_build(panels.size(), false,
                                                             grid.radial_stations_m.size() * static_cast<std::size_t>(grid.n_azimuth),
                                                             grid.n_skew),
                                [&] { built_op = std::make_unique<panel::RotorPlaneOperator>(body, grid); });
    const panel::RotorPlaneOperator& op = *built_op;
    const double t_op = seconds_since(t1);
    fmt::print("{}: {} panels; body set-up {:.3f} s ({:.2f} MB), rotor-plane operator {} x {} points {:.3f} s "
               "({:.2f} MB kept)\n", mname, body.size(), t_body, body.memory_bytes() / 1e6, op.n_radial(),
               op.n_azimuth(), t_op, op.memory_bytes() / 1e6);
    Result r{mname, {}, {}};
    op.prepare(onset);
    for (int i = 0; i < op.n_radial(); ++i)
      for (int k = 0; k < op.n_azimuth(); ++k) {
        const double psi = 2.0 * M_PI * k / op.n_azimuth();
        const Vector3d P = panel::disc_point_body(grid, grid.radial_stations_m[i], psi);
        r.grid.push_back(panel::normalise(c, P, op.induced_velocity_at_node(onset, i, k)));
      }
    const Eigen::VectorXd sigma = body.strengths(body.onset_normal(onset.v_air_body));
    for (int l = 0; l < 3; ++l)
      for (const auto& P : panel::case_line_points(c, lines[l].along, lines[l].at, rc.line_points))
        r.lines[l].push_back(panel::normalise(c, P, body.induced_velocity(P, sigma)));
    // Symmetry about Y = 0 along the lateral lines, and the up/down-wash at the disc edges (Y = 0 line).
    double asym = 0.0;
    for (int l = 1; l < 3; ++l) {
      const auto& v = r.lines[l];
      for (std::size_t k = 0; k < v.size(); ++k) asym = std::max(asym, std::abs(v[k].wbar - v[v.size() - 1 - k].wbar));
    }
    const auto& y0 = r.lines[0];
    fmt::print("{}: wbar at the disc leading edge (X = {:.3f} m) {:+.4f}, trailing edge (X = {:.3f} m) {:+.4f}; "
               "max ubar {:+.4f} at X = {:.3f} m; |wbar(Y) - wbar(-Y)| <= {:.1e}\n", mname, y0.front().X_m,
               y0.front().wbar, y0.back().X_m, y0.back().wbar,
               std::max_element(y0.begin(), y0.end(), [](auto& a, auto& b) { return a.ubar < b.ubar; })->ubar,
               std::max_element(y0.begin(), y0.end(), [](auto& a, auto& b) { return a.ubar < b.ubar; })->X_m, asym);
    results.push_back(std::move(r));
  }
  std::FILE* g = open_out(out_dir + "/rotor_plane_grid.csv");
  std::fprintf(g, "method,r_m,psi_deg,X_m,Y_m,Z_m,ubar,vbar,wbar\n");
  for (const auto& r : results)
    for (std::size_t n = 0; n < r.grid.size(); ++n) {
      const auto& p = r.grid[n];
      const int i = static_cast<int>(n) / c.n_azimuth, k = static_cast<int>(n) % c.n_azimuth;
      std::fprintf(g, "%s,%.6f,%.3f,%.6f,%.6f,%.6f,%.6e,%.6e,%.6e\n", r.method.c_str(), grid.radial_stations_m[i],
                   360.0 * k / c.n_azimuth, p.X_m, p.Y_m, p.Z_m, p.ubar, p.vbar, p.wbar);
    }
  std::fclose(g);
  std::FILE* f = open_out(out_dir + "/rotor_plane_lines.csv");
  std::fprintf(f, "method,line,X_m,Y_m,Z_m,ubar,vbar,wbar\n");
  for (const auto& r : results)
    for (int l = 0; l < 3; ++l)
      for (const auto& p : r.lines[l])
        std::fprintf(f, "%s,%s,%.6f,%.6f,%.6f,%.6e,%.6e,%.6e\n", r.method.c_str(), lines[l].name, p.X_m, p.Y_m, p.Z_m,
                     p.ubar, p.vbar, p.wbar);
  std::fclose(f);
  fmt::print("wrote {}/rotor_plane_grid.csv and {}/rotor_plane_lines.csv\n", out_dir, out_dir);
  if (plot) {
    if (run_python_tool("plot_panel.py", {out_dir}) != 0) {  // it says what failed
      fmt::print(stderr, "rotorsim panel: the CSV files are written\n");
      set_exit_code(kExitFailure);
      return;
    }
    fmt::print("plots (PNG) in {}\n", out_dir);
  }
}

void run_aircraft(const std::string& file) {
  const config::AircraftConfig a = config::load_aircraft_config(file);
  const config::FuselageMeshConfig& c = a.fuselage_mesh;
  const auto t0 = Clock::now();
  const config::FuselageFlowModel m = config::build_fuselage_flow(c, a.main_rotor);
  const double t = seconds_since(t0);
  fmt::print("{}: fuselage mesh {}\n", file, c.mesh_path);
  for (const auto& line : m.mesh_report.messages()) fmt::print("{}\n", line);
  fmt::print("panels: {}, method {}, rotor-plane operator {} x {} points x {} skews: precompute {:.3f} s, "
             "{:.2f} MB during set-up (released), {:.2f} MB kept\n", m.n_panels, c.method, m.op.n_radial(),
             m.op.n_azimuth(), c.n_skew, t, m.setup_bytes / 1e6, m.op.memory_bytes() / 1e6);
}

void run_robin_mesh(int n_panels, double scale, const std::string& hub_at, const std::string& out) {
  panel::RobinMeshInfo info;
  panel::SurfaceMesh m = panel::make_robin_mesh(n_panels, scale, &info);
  std::vector<std::string> comments = {
      "ROBIN body (fuselage + pylon joined), corrected_2021 coefficients (Hillier, Stock & Gharakhani 2021)",
      fmt::format("generated by: rotorsim panel robin-mesh --panels {} --scale {}{}", n_panels, scale,
                  hub_at.empty() ? "" : " --hub-at " + hub_at),
      fmt::format("{} faces: {} axial intervals x {} around (triangles at nose and tail)", info.n_faces, info.n_axial,
                  info.n_around)};
  if (hub_at.empty()) {
    comments.push_back(fmt::format("ROBIN axes: x aft from the nose, y starboard, z up; {} m per unit R (length 2R)", scale));
  } else {
    const Vector3d hub = parse_triplet(hub_at, "--hub-at", 1000.0, "m");
    m = panel::robin_mesh_in_body_axes(m, scale, hub);
    comments.push_back(fmt::format("body axes: x forward, y starboard, z down (m); the ROBIN hub estimate "
                                   "(0.696, 0, 0.322) R placed at ({}, {}, {}) m", hub.x(), hub.y(), hub.z()));
  }
  config::write_obj(m, out, comments);
  fmt::print("{}: {} faces ({} x {}), {} vertices\n", out, info.n_faces, info.n_axial, info.n_around, m.vertices.size());
}

const CommandRegistration kPanel{"panel", 40, [](CLI::App& app) {
  auto* cmd = app.add_subcommand("panel", "Fuselage source-panel flow (paper §2.3): induced velocities, the §3.1 "
                                          "ROBIN rotor-plane case, ROBIN meshes");
  auto mo = std::make_shared<MeshOptions>();
  auto case_file = std::make_shared<std::string>();
  auto out_dir = std::make_shared<std::string>("panel_case");
  auto plot = std::make_shared<bool>(false);
  cmd->add_option("--mesh", mo->mesh, "Fuselage mesh file (any format assimp reads: OBJ, STL, PLY, ...)");
  cmd->add_option("--scale", mo->scale, "Metres per mesh unit, [1e-6, 1e6] (default 1)")->check(finite_in({1e-6, 1e6}, "m"));
  cmd->add_option("--vinf", mo->vinf, "Free stream U,V,W relative to the body (m/s, mesh axes), each in [-1000, 1000]");
  cmd->add_option("--omega", mo->omega, "Body angular velocity P,Q,R (rad/s, mesh axes; default 0,0,0), each in [-100, 100]");
  cmd->add_option("--method", mo->method, "Source strengths: direct (paper eq. 8) | neumann (full solve)")
      ->check(CLI::IsMember({"direct", "neumann"}));
  cmd->add_option("--points", mo->points, "CSV of field points, header x,y,z (metres, mesh axes after scale; each within +-1e6)");
  cmd->add_option("--out", mo->out, "CSV written with x,y,z,u,v,w: induced perturbation velocity (m/s)");
  cmd->add_option("--surface", mo->surface,
                  "CSV written per panel: centroid (m), normal, area (m^2), sigma (m/s), surface velocity (m/s), Cp");
  auto aircraft = std::make_shared<std::string>();
  cmd->add_option("--config", *aircraft, "Aircraft file (e.g. config/bo105.yaml): build its fuselage_mesh operator, "
                                         "print the checks, precompute time and memory");
  cmd->add_option("--case", *case_file, "Rotor-plane case file, e.g. config/cases/robin.yaml (paper §3.1)");
  cmd->add_option("--out-dir", *out_dir, "Directory for the case's CSV and PNG files (default ./panel_case)");
  auto allow_large = std::make_shared<bool>(false);
  cmd->add_flag("--allow-large", *allow_large, "Build a panel model estimated above 2 GB (refused otherwise; docs/errors.md)");
  cmd->add_flag("--plot", *plot, "With --case: draw the contour and line plots (tools/plot_panel.py)");
  auto* robin = cmd->add_subcommand("robin-mesh", "Write a closed ROBIN fuselage+pylon quad mesh as OBJ");
  auto n_panels = std::make_shared<int>(900);
  auto rscale = std::make_shared<double>(1.0);
  auto hub_at = std::make_shared<std::string>();
  auto rout = std::make_shared<std::string>();
  robin->add_option("--panels", *n_panels, "Approximate panel count, 100..2500 (default 900)")->check(whole_in(100, 2500));
  robin->add_option("--scale", *rscale, "Metres per ROBIN unit (the unit is R; body length 2 units; default 1), [1e-3, 1e3]")
      ->check(finite_in({1e-3, 1e3}, "m"));
  robin->add_option("--hub-at", *hub_at,
                    "Write in body axes (x fwd, y stbd, z down) with the ROBIN hub estimate at X,Y,Z (m), each in [-1000, 1000]");
  robin->add_option("--out", *rout, "OBJ file to write")->required();
  robin->callback([=] {
    run_robin_mesh(*n_panels, *rscale, *hub_at, *rout);
    set_exit_code(kExitOk);
  });
  cmd->callback([=] {
    if (robin->parsed()) return;
    set_exit_code(kExitOk);
    if (*allow_large) config::set_allow_large_builds(true);
    const int n_modes = !case_file->empty() + !mo->mesh.empty() + !aircraft->empty();
    if (n_modes > 1) throw InputError("rotorsim panel: give one of --mesh, --case, --config");
    if (!aircraft->empty()) {
      run_aircraft(*aircraft);
    } else if (!case_file->empty()) {
      run_case(*case_file, *out_dir, *plot);
    } else if (!mo->mesh.empty()) {
      run_mesh(*mo);
    } else {
      throw InputError("rotorsim panel: give --mesh FILE ..., --case FILE or --config FILE (see --help)");
    }
  });
}};

}  // namespace
}  // namespace rotorsim::cli
