// Parser of the `aero:` section: resolves and loads the blade aerofoil files, reads the LB mode.
#include "rotorsim/config/aero_config.hpp"

#include "rotorsim/config/lb_parameters_file.hpp"

#include <filesystem>

namespace rotorsim::config {

AeroConfig parse_aero(const ConfigNode& n) {
  n.expect_keys({"blade_airfoil_file", "lb_mode", "shed_wake_lag"});
  std::filesystem::path p = n.string("blade_airfoil_file");
  if (p.is_relative()) p = std::filesystem::path(n.file()).parent_path() / p;
  p = p.lexically_normal();
  if (!std::filesystem::is_regular_file(p))
    n.fail_at("blade_airfoil_file", "a Leishman-Beddoes parameter file (path relative to this file)",
              "no file " + p.string());
  const std::string mode = n.choice("lb_mode", {"full", "attached_only", "quasi_steady"});
  aero::LbOptions opt;
  opt.mode = mode == "full" ? aero::LbMode::Full
                            : (mode == "attached_only" ? aero::LbMode::AttachedOnly : aero::LbMode::QuasiSteady);
  opt.shed_wake_lag = n.boolean("shed_wake_lag");
  return AeroConfig{p.string(), load_airfoil(p.string()), opt};
}

}  // namespace rotorsim::config
