// A response scenario file (docs/response_cli.md) and its variants, shared by `rotorsim response` and `rotorsim batch`
// (docs/batch_cli.md) so both read one format and fly each variant with the same session (fly_session.hpp), writing the
// same files: DIR/<scenario>_<variant>.csv and, on a divergence, DIR/<scenario>_<variant>_divergence.txt.
#pragma once

#include "fly_session.hpp"

#include "rotorsim/config/aircraft_options.hpp"

#include <string>
#include <vector>

namespace rotorsim::cli {

struct Variant {
  std::string name;
  config::AircraftSwitches switches;
};

struct Scenario {
  std::string path, name;  // name: the file's stem, the outputs' prefix
  std::string config_path;
  double speed_kt = 0, duration_s = 0;
  Schedule schedule;
  std::vector<Variant> variants;
};

// Reads a scenario strictly (config::ConfigNode: unknown keys refused, errors name file:line:col; InputError, exit 2).
// `command` names the caller in the message of a missing file ("response", "batch").
Scenario read_scenario(const std::string& path, const std::string& command);

// The switches in words, for progress lines and the dump's run line.
std::string describe(const config::AircraftSwitches& s);

// The CSV a variant writes under `out_dir`.
std::string variant_csv(const Scenario& sc, const Variant& v, const std::string& out_dir);

// The flight of one variant as `rotorsim response` runs it (command "response": the dump's text does not depend on
// which command flew it). `sc` must outlive the spec (it points at the schedule).
FlightSpec variant_flight(const Scenario& sc, const Variant& v, const std::string& out_dir);

}  // namespace rotorsim::cli
