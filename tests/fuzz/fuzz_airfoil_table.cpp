// Fuzz target: the aerofoil-table CSV reader (config::parse_airfoil_table). Any bytes are a file a person
// may have edited; the reader returns a table that keeps the AirfoilTable promises or throws InputError.
#include "fuzz_support.hpp"

#include "rotorsim/config/airfoil_csv.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"

#include <cmath>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using rotorsim::fuzz::check;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto t = rotorsim::config::parse_airfoil_table(text, "fuzz.csv", "fuzz");
    const auto& a = t.alpha_rad();
    const auto& m = t.mach_rows();
    check(a.size() >= 2 && a.front() == -rotorsim::math::kPi && a.back() == rotorsim::math::kPi,
          "alpha grid runs from -pi to pi");
    check(m.size() >= 2, "two Mach rows at least");
    for (std::size_t j = 0; j < m.size(); ++j) {
      check(std::isfinite(m[j]) && m[j] >= 0.0 && m[j] < 1.0, "Mach rows in [0, 1)");
      for (std::size_t i = 0; i < a.size(); ++i) {
        const auto c = t.node(j, i);
        check(std::isfinite(c.cl) && std::isfinite(c.cd) && std::isfinite(c.cm) && c.cd >= 0.0,
              "finite node values, cd >= 0");
      }
    }
    // Lookups anywhere (alpha periodic, Mach held) stay finite.
    for (double alpha : {-10.0, -3.0, 0.0, 0.3, 3.1, 7.0})
      for (double mach : {-1.0, 0.0, 0.5, 0.99, 2.0}) {
        const auto c = t.lookup(alpha, mach);
        check(std::isfinite(c.cl) && std::isfinite(c.cd) && std::isfinite(c.cm), "finite lookup");
      }
  } catch (const rotorsim::InputError&) {
    // A refusal with a located message: the reader's job.
  }
  return 0;
}
