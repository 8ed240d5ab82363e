// Fuzz target: the YAML aircraft configuration loader (config::load_aircraft_config, yaml-cpp underneath),
// the reader of config/bo105.yaml. The bytes become <scratch>/config/aircraft.yaml; beside it stand the
// files a configuration names relative to itself: config/airfoils/*_lb.yaml (the shipped Leishman-Beddoes
// files, each with a 2-Mach stand-in table so one input costs microseconds, not a 200 kB CSV read) and
// meshes/ (the shipped meshes, linked). A configuration that loads or an InputError are the outcomes.
// yaml-cpp is the system library, not instrumented: its code adds no coverage feedback.
#include "fuzz_support.hpp"

#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/core/errors.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#ifndef ROTORSIM_SOURCE_DIR
#error "ROTORSIM_SOURCE_DIR must name the source tree (config/airfoils, meshes)"
#endif

namespace {

namespace fs = std::filesystem;

// A valid table: Mach 0 and 0.5, alpha -180, 0, 180 deg (thin-aerofoil-like values, finite).
constexpr const char* kStandInTable =
    "mach,alpha_deg,cl,cd,cm\n"
    "0,-180,0,0.02,0\n0,0,0,0.01,0\n0,180,0,0.02,0\n"
    "0.5,-180,0,0.02,0\n0.5,0,0,0.01,0\n0.5,180,0,0.02,0\n";

const rotorsim::fuzz::ScratchDir& scratch() {
  static const rotorsim::fuzz::ScratchDir dir;
  static const bool ready = [] {
    const fs::path src(ROTORSIM_SOURCE_DIR);
    const fs::path airfoils = dir.path() / "config" / "airfoils";
    fs::create_directories(airfoils);
    for (const auto& e : fs::directory_iterator(src / "config" / "airfoils")) {
      const std::string name = e.path().filename().string();
      if (name.size() > 8 && name.ends_with("_lb.yaml")) {
        fs::copy_file(e.path(), airfoils / name);
        std::ofstream(airfoils / (name.substr(0, name.size() - 8) + ".csv")) << kStandInTable;
      }
    }
    fs::create_directory_symlink(src / "meshes", dir.path() / "meshes");
    fs::create_directory_symlink(src / "config" / "blades", dir.path() / "config" / "blades");
    return true;
  }();
  (void)ready;
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using rotorsim::fuzz::check;
  const auto& dir = scratch();
  const std::string path = dir.write("config/aircraft.yaml", data, size);
  try {
    std::vector<rotorsim::config::ConfigNode::Resolved> resolved;
    const auto a = rotorsim::config::load_aircraft_config(path, &resolved);
    check(a.main_rotor.radius_m > 0.0 && std::isfinite(a.main_rotor.radius_m), "a positive finite rotor radius");
    check(a.mass.mass_kg > 0.0 && std::isfinite(a.mass.mass_kg), "a positive finite mass");
    check(!resolved.empty(), "the resolved record lists what was read");
  } catch (const rotorsim::InputError& e) {
    // ROTORSIM_FUZZ_VERBOSE=1 prints each refusal: shows how far an input (a seed) gets.
    static const bool verbose = std::getenv("ROTORSIM_FUZZ_VERBOSE") != nullptr;
    if (verbose) std::fprintf(stderr, "refused: %s\n", e.what());
  }
  return 0;
}
