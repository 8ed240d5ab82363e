// Reads the blade-file schema into blade::BladeDescription with located errors (degrees → radians here).
#include "rotorsim/config/blade_config.hpp"

#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"

#include <fmt/format.h>

#include <cmath>
#include <memory>

namespace rotorsim::config {

namespace {

// `clamped`, or {hinge_spring_N_m_per_rad: K} with K >= 0 (0 = free hinge).
blade::BendingRoot parse_bending_root(const ConfigNode& root, std::string_view key) {
  const ConfigNode n = root.child(key);
  const char* expected = "`clamped` or {hinge_spring_N_m_per_rad: K} with K >= 0 in N m/rad";
  if (n.is_scalar()) {
    if (n.as_string() != "clamped") n.fail(expected, "'" + n.as_string() + "'");
    return blade::BendingRoot::cantilever();
  }
  if (!n.is_map()) n.fail(expected, "a list");
  n.expect_keys({"hinge_spring_N_m_per_rad"});
  return blade::BendingRoot::hinge(n.number("hinge_spring_N_m_per_rad", Range::non_negative()));
}

std::vector<double> column(const ConfigNode& st, std::string_view key, Range range, std::size_t rows) {
  std::vector<double> v = st.numbers(key, range, 2);
  if (v.size() != rows)
    st.fail_at(key, fmt::format("{} values, one per r_m row", rows), fmt::format("{} values", v.size()));
  return v;
}

}  // namespace

BladeConfig parse_blade(const ConfigNode& n) {
  n.expect_keys({"name", "radius_m", "root_offset_m", "omega_rad_s", "root", "stations"});
  BladeConfig out;
  out.source_file = n.file();
  blade::BladeDescription& b = out.description;
  if (n.has("name")) (void)n.string("name");
  b.radius_m = n.number("radius_m", Range::positive());
  b.root_offset_m = n.number("root_offset_m", Range::non_negative());
  if (b.root_offset_m >= b.radius_m)
    n.fail_at("root_offset_m", fmt::format("a root offset smaller than radius_m = {:g} m", b.radius_m),
              fmt::format("{:g} m", b.root_offset_m));
  b.omega_rad_s = n.number("omega_rad_s", Range::positive());

  const ConfigNode root = n.child("root");
  root.expect_keys({"flap", "lag", "torsion_spring_N_m_per_rad"});
  b.root.flap = parse_bending_root(root, "flap");
  b.root.lag = parse_bending_root(root, "lag");
  b.root.torsion_spring_N_m_per_rad =
      root.number("torsion_spring_N_m_per_rad", Range::non_negative().with_infinite());

  const ConfigNode st = n.child("stations");
  st.expect_keys({"r_m", "mass_kg_per_m", "flap_EI_N_m2", "lag_EI_N_m2", "torsion_GJ_N_m2", "polar_inertia_kg_m",
                  "thickness_inertia_kg_m", "cg_offset_m", "pretwist_deg"});
  blade::BladeStations& s = b.stations;
  s.r_m = st.numbers("r_m", Range::non_negative(), 2);
  const std::size_t rows = s.r_m.size();
  const ConfigNode r_node = st.child("r_m");
  for (std::size_t i = 1; i < rows; ++i)
    if (!(s.r_m[i] > s.r_m[i - 1]))
      r_node.at(i).fail(fmt::format("radii strictly increasing (greater than r_m[{}] = {:g} m)", i - 1, s.r_m[i - 1]),
                        fmt::format("{:g} m", s.r_m[i]));
  const double tol = 1e-9 * b.radius_m;
  if (std::abs(s.r_m.front() - b.root_offset_m) > tol)
    r_node.at(0).fail(fmt::format("the first station at root_offset_m = {:g} m", b.root_offset_m),
                      fmt::format("{:g} m", s.r_m.front()));
  if (std::abs(s.r_m.back() - b.radius_m) > tol)
    r_node.at(rows - 1).fail(fmt::format("the last station at radius_m = {:g} m", b.radius_m),
                             fmt::format("{:g} m", s.r_m.back()));
  s.mass_kg_per_m = column(st, "mass_kg_per_m", Range::positive(), rows);
  s.flap_EI_N_m2 = column(st, "flap_EI_N_m2", Range::positive(), rows);
  s.lag_EI_N_m2 = column(st, "lag_EI_N_m2", Range::positive(), rows);
  s.torsion_GJ_N_m2 = column(st, "torsion_GJ_N_m2", Range::positive(), rows);
  s.polar_inertia_kg_m = column(st, "polar_inertia_kg_m", Range::positive(), rows);
  // Optional: absent means a thin section (all mass in the chord plane); see blade_description.hpp.
  if (st.has("thickness_inertia_kg_m")) {
    s.thickness_inertia_kg_m = column(st, "thickness_inertia_kg_m", Range::non_negative(), rows);
    const ConfigNode t_node = st.child("thickness_inertia_kg_m");
    for (std::size_t i = 0; i < rows; ++i)
      // A blade section is wider than it is thick: ∫ζ² dm at most half of ∫(η² + ζ²) dm.
      if (!(s.thickness_inertia_kg_m[i] <= 0.5 * s.polar_inertia_kg_m[i]))
        t_node.at(i).fail(fmt::format("at most half of polar_inertia_kg_m[{}] = {:g} kg m (a section wider than thick)",
                                      i, s.polar_inertia_kg_m[i]),
                          fmt::format("{:g} kg m", s.thickness_inertia_kg_m[i]));
  } else {
    s.thickness_inertia_kg_m.assign(rows, 0.0);
  }
  // A c.g. more than half a metre off the elastic axis is no rotor blade section.
  s.cg_offset_m = column(st, "cg_offset_m", Range::closed(-0.5, 0.5), rows);
  s.pretwist_rad = column(st, "pretwist_deg", Range::closed(-90.0, 90.0), rows);
  for (double& t : s.pretwist_rad) t = math::deg_to_rad(t);
  blade::validate(b);  // every condition above already gave a located message; this cannot fire
  return out;
}

BladeConfig parse_blade_section(const ConfigNode& n, double main_rotor_radius_m, double main_rotor_omega_rad_s) {
  BladeConfig b = parse_blade(n);
  if (std::abs(b.description.radius_m - main_rotor_radius_m) > 1e-9 * main_rotor_radius_m)
    n.fail_at("radius_m", fmt::format("main_rotor.radius_m = {:g} m", main_rotor_radius_m),
              fmt::format("{:g} m", b.description.radius_m));
  if (std::abs(b.description.omega_rad_s - main_rotor_omega_rad_s) > 1e-9 * main_rotor_omega_rad_s)
    n.fail_at("omega_rad_s", fmt::format("main_rotor.omega_rad_s = {:g} rad/s", main_rotor_omega_rad_s),
              fmt::format("{:g} rad/s", b.description.omega_rad_s));
  return b;
}

BladeConfig load_blade_file(const std::string& path, std::vector<ConfigNode::Resolved>* resolved) {
  const ConfigNode root = ConfigNode::load_file(path);
  BladeConfig b = parse_blade(root);
  if (resolved) *resolved = root.resolved();
  return b;
}

}  // namespace rotorsim::config
