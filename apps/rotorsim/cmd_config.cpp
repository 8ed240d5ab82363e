// `rotorsim config check [--rotor] FILE`: validates an aircraft file (or, with --rotor, a rotor file for
// `rotorsim rotor`, config/rotor_config.hpp) and prints the resolved configuration.
#include "command_registry.hpp"

#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/config/fuselage_flow_build.hpp"
#include "rotorsim/config/mesh_file.hpp"
#include "rotorsim/config/rotor_config.hpp"
#include "rotorsim/panel/mesh.hpp"

#include "rotorsim/core/errors.hpp"

#include <fmt/format.h>

#include <string>

namespace rotorsim::cli {
namespace {

// Unit implied by a key's suffix (keys carry their unit by convention), for display.
std::string unit_of(const std::string& key_path) {
  static const std::pair<const char*, const char*> suffixes[] = {
      {"_kg_m2", "kg m^2"}, {"_N_m2", "N m^2"}, {"_kg_per_m", "kg/m"}, {"_kg_m", "kg m"},
      {"_N_m_per_rad", "N m/rad"}, {"_rad_s", "rad/s"}, {"_m_s2", "m/s^2"}, {"_m_s", "m/s"},
      {"_per_rad", "1/rad"}, {"_m2", "m^2"}, {"_deg", "deg"}, {"_rad", "rad"}, {"_kg", "kg"},
      {"_K", "K"}, {"_N_m", "N m"}, {"_N", "N"}, {"_Hz", "Hz"}, {"_pct", "%"}, {"_ms", "ms"},
      {"_s", "s"}, {"_m", "m"}};
  std::string key = key_path;
  if (const auto b = key.find('['); b != std::string::npos) key = key.substr(0, b);
  // A vector component (hub_position_m.x) takes the unit of its parent key.
  for (int pass = 0; pass < 2; ++pass) {
    for (const auto& [suffix, unit] : suffixes) {
      const std::string s = suffix;
      if (key.size() > s.size() && key.compare(key.size() - s.size(), s.size(), s) == 0) return unit;
    }
    const auto dot = key.rfind('.');
    if (dot == std::string::npos) break;
    key = key.substr(0, dot);
  }
  return "";
}

// The fuselage mesh is read and its panels checked here (not only its existence): a garbage file is refused now, not
// when a trim or a run builds the model. Reading is quick (the panel build, the slow part, is not done).
void check_mesh(const config::FuselageMeshConfig& fm, const std::string& file) {
  panel::SurfaceMesh mesh;
  try {
    mesh = config::load_mesh(fm.mesh_path, config::mesh_transform(fm));
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: fuselage_mesh.mesh: {}", file, e.what()));
  }
  panel::MeshReport report;
  panel::MeshCheckOptions opt;
  opt.warp_split_threshold = fm.warp_split_threshold;
  const std::size_t n = panel::build_panels(mesh, &report, opt).size();
  if (n == 0)
    throw InputError(fmt::format("{}: fuselage_mesh.mesh: {}: expected a mesh with usable panels, got none after the "
                                 "checks", file, fm.mesh_path));
  fmt::print("  fuselage mesh {}: {} vertices, {} faces, {} panels\n", fm.mesh_path, mesh.vertices.size(),
             mesh.faces.size(), n);
}

void print_resolved(const std::vector<config::ConfigNode::Resolved>& values) {
  // Consecutive list elements (key[0], key[1], ...) are printed as one list.
  for (std::size_t i = 0; i < values.size();) {
    const std::string& path = values[i].key_path;
    const auto b = path.find('[');
    if (b != std::string::npos && path.back() == ']') {
      const std::string base = path.substr(0, b);
      std::string list;
      std::size_t j = i;
      for (; j < values.size() && values[j].key_path.rfind(base + "[", 0) == 0; ++j)
        list += (list.empty() ? "" : ", ") + values[j].value;
      const std::string unit = unit_of(base);
      fmt::print("  {:<48} = [{}]{}\n", base, list, unit.empty() ? "" : " " + unit);
      i = j;
    } else {
      const std::string unit = unit_of(path);
      fmt::print("  {:<48} = {}{}\n", path, values[i].value, unit.empty() ? "" : " " + unit);
      ++i;
    }
  }
}

const CommandRegistration kConfig{"config", 10, [](CLI::App& app) {
  auto* config = app.add_subcommand("config", "Validate and show aircraft configuration files");
  config->require_subcommand(1);
  auto* check = config->add_subcommand(
      "check", "Validate FILE; print every resolved value with its unit (exit 0 valid, 2 invalid)");
  auto file = std::make_shared<std::string>();
  auto rotor = std::make_shared<bool>(false);
  check->add_option("FILE", *file, "Aircraft YAML file, e.g. config/bo105.yaml")->required();
  check->add_flag("--rotor", *rotor, "FILE is a rotor file for `rotorsim rotor` (e.g. config/model_rotor_robin.yaml)");
  check->callback([file, rotor] {
    std::vector<config::ConfigNode::Resolved> resolved;
    if (*rotor) {
      const config::RotorConfig r = config::load_rotor_config(*file, &resolved);
      if (r.fuselage_mesh) check_mesh(*r.fuselage_mesh, *file);
      fmt::print("{}: valid rotor configuration '{}' ({} values)\n", *file, r.name, resolved.size());
      print_resolved(resolved);
      set_exit_code(kExitOk);
      return;
    }
    const config::AircraftConfig a = config::load_aircraft_config(*file, &resolved);
    if (!a.fuselage_mesh.mesh_path.empty()) check_mesh(a.fuselage_mesh, *file);
    fmt::print("{}: valid aircraft configuration '{}' ({} values)\n", *file, a.name, resolved.size());
    print_resolved(resolved);
    set_exit_code(kExitOk);
  });
}};

}  // namespace
}  // namespace rotorsim::cli
