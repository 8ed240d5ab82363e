// Reader of per-aerofoil Leishman-Beddoes parameter files (config/airfoils/*_lb.yaml) with range checks,
// and the loading of a whole aerofoil (parameter file + the table it names). Boundary code: the aero
// module takes the LbParameters and AirfoilTable values this produces.
#include "rotorsim/config/lb_parameters_file.hpp"

#include "rotorsim/config/airfoil_csv.hpp"
#include "rotorsim/math/units.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <limits>

namespace rotorsim::config {

using aero::IndicialForm;
using aero::LbParameters;

LbParameters parse_lb_parameters(const ConfigNode& n, const std::string& directory) {
  n.expect_keys({"airfoil", "table_file", "indicial", "vortex", "unsteady_cutout_deg", "min_speed_m_s", "by_mach"});
  LbParameters p;
  p.airfoil = n.string("airfoil");
  p.table_file = (std::filesystem::path(directory) / n.string("table_file")).lexically_normal().string();

  const ConfigNode ind = n.child("indicial");
  ind.expect_keys({"form", "A1", "A2", "b1", "b2", "A5", "b5"});
  p.form = ind.choice("form", {"compressible", "incompressible_wagner"}) == "compressible"
               ? IndicialForm::Compressible
               : IndicialForm::IncompressibleWagner;
  p.A1 = ind.number("A1", Range::open_closed(0.0, 1.0));
  p.A2 = ind.number("A2", Range::open_closed(0.0, 1.0));
  p.b1 = ind.number("b1", Range::positive());
  p.b2 = ind.number("b2", Range::positive());
  p.A5 = ind.number("A5", Range::positive());
  p.b5 = ind.number("b5", Range::positive());
  // The indicial function must reach 1 at s -> infinity from its physical start value (0 or 1/2).
  const double start = p.form == IndicialForm::Compressible ? 0.0 : 0.5;
  if (std::abs(1.0 - (p.A1 + p.A2) - start) > 1e-6)
    ind.fail_at("A2", fmt::format("A1 + A2 = {:g} for form {}", 1.0 - start,
                                  p.form == IndicialForm::Compressible ? "compressible" : "incompressible_wagner"),
                fmt::format("A1 + A2 = {:g}", p.A1 + p.A2));

  const ConfigNode vx = n.child("vortex");
  vx.expect_keys({"strouhal_shedding", "cp_travel_chord"});
  p.strouhal_shedding = vx.number("strouhal_shedding", Range::open_closed(0.0, 1.0));
  p.cp_travel_chord = vx.number("cp_travel_chord", Range::open_closed(0.0, 0.75));
  p.cutout_rad = math::deg_to_rad(n.number("unsteady_cutout_deg", Range::closed(10.0, 90.0)));
  p.min_speed_m_s = n.number("min_speed_m_s", Range::positive());

  const ConfigNode bm = n.child("by_mach");
  bm.expect_keys({"mach", "cn_alpha_per_rad", "alpha0_deg", "cn1", "cn2", "Tp", "Tf", "Tv", "Tvl", "eta",
                  "K0", "K1", "K2"});
  const std::vector<double> mach = bm.numbers("mach", Range{0.0, 1.0, true, false}, 1);
  const ConfigNode mach_node = bm.child("mach");
  for (std::size_t i = 1; i < mach.size(); ++i)
    if (!(mach[i] > mach[i - 1]))
      mach_node.at(i).fail(fmt::format("Mach values strictly increasing (after {:g})", mach[i - 1]),
                           fmt::format("{:g}", mach[i]));
  auto column = [&](const char* key, Range r) {
    std::vector<double> v = bm.numbers(key, r, 1);
    if (v.size() != mach.size())
      bm.fail_at(key, fmt::format("{} values, one per Mach in by_mach.mach", mach.size()),
                 fmt::format("{}", v.size()));
    return v;
  };
  const auto cna = column("cn_alpha_per_rad", Range::closed(1.0, 20.0));
  const auto a0 = column("alpha0_deg", Range::closed(-10.0, 10.0));
  const auto cn1 = column("cn1", Range::positive());
  const auto cn2 = column("cn2", Range{-std::numeric_limits<double>::infinity(), 0.0, true, false});
  const auto Tp = column("Tp", Range::positive());
  const auto Tf = column("Tf", Range::positive());
  const auto Tv = column("Tv", Range::positive());
  const auto Tvl = column("Tvl", Range::positive());
  const auto eta = column("eta", Range::closed(0.0, 1.0));
  const auto K0 = column("K0", Range::closed(-1.0, 1.0));
  const auto K1 = column("K1", Range::closed(-1.0, 1.0));
  const auto K2 = column("K2", Range::closed(-1.0, 1.0));
  for (std::size_t i = 0; i < mach.size(); ++i)
    p.by_mach.push_back({mach[i], cna[i], math::deg_to_rad(a0[i]), cn1[i], cn2[i], Tp[i], Tf[i], Tv[i], Tvl[i],
                         eta[i], K0[i], K1[i], K2[i]});
  return p;
}

LbParameters load_lb_parameters(const std::string& path) {
  const ConfigNode root = ConfigNode::load_file(path);
  return parse_lb_parameters(root, std::filesystem::path(path).parent_path().string());
}

AirfoilData load_airfoil(const std::string& lb_yaml_path) {
  LbParameters p = load_lb_parameters(lb_yaml_path);
  aero::AirfoilTable t = load_airfoil_table(p.table_file, p.airfoil);
  return {std::move(p), std::move(t)};
}

}  // namespace rotorsim::config
