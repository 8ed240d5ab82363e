// Links the installed engine and uses one header-only and one compiled piece of it.
#include <rotorsim/config/config_node.hpp>
#include <rotorsim/math/atmosphere.hpp>
#include <rotorsim/version.hpp>

#include <cstdio>

int main() {
  const auto doc = rotorsim::config::ConfigNode::load_string("a:\n  radius_m: 4.91\n", "inline.yaml");
  const double r = doc.child("a").number("radius_m", rotorsim::config::Range::positive());
  const double rho = rotorsim::math::isa_atmosphere(0.0).density_kg_m3;
  std::printf("rotorsim %s: radius %.2f m, sea-level density %.4f kg/m^3\n", rotorsim::kVersion, r, rho);
  return (r == 4.91 && rho > 1.2249 && rho < 1.2251) ? 0 : 1;
}
