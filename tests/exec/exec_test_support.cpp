// Shared helpers of the executive tests (see exec_test_support.hpp).
#include "test_files.hpp"
#include "exec_test_support.hpp"

#include "input_error_of.hpp"
#include "rotorsim/config/executive_config.hpp"
#include "rotorsim/exec/input_log.hpp"
#include "rotorsim/math/units.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace rotorsim::exec::test {

std::string aircraft_config() { return std::string(ROTORSIM_SOURCE_DIR) + "/config/bo105.yaml"; }

namespace {
// config/bo105.yaml's text with the executive flying its demonstration rigid body.
std::string demo_text() {
  std::string text = read_file(aircraft_config());
  const std::string from = "  model: bo105 ", to = "  model: demo_rigid_body ";
  const auto pos = text.find(from);
  if (pos == std::string::npos || text.find(from, pos + 1) != std::string::npos)
    throw std::runtime_error("exec tests: '" + from + "' must occur exactly once in config/bo105.yaml");
  text.replace(pos, from.size(), to);
  return text;
}
}  // namespace

std::string source_config() {
  static const std::string path = write_config("bo105_demo_rigid_body.yaml", demo_text());
  return path;
}

std::string temp_path(const std::string& name) { return rotorsim::test::scratch_path("exec_tmp", name); }
std::string read_file(const std::string& path) { return rotorsim::test::read_whole_file(path); }

std::uint64_t file_hash(const std::string& path) {
  const std::string s = read_file(path);
  Fnv1a h;
  h.add(s.data(), s.size());
  return h.h;
}

std::string write_config(const std::string& name, const std::string& text) {
  // Next to links to everything the aircraft file refers to by relative path (config/*, ../meshes).
  namespace fs = std::filesystem;
  const fs::path root = fs::path(temp_path("cfgroot"));
  const fs::path dir = root / "config";
  fs::create_directories(dir);
  const fs::path src = fs::path(ROTORSIM_SOURCE_DIR);
  for (const auto& e : fs::directory_iterator(src / "config")) {
    const fs::path link = dir / e.path().filename();
    std::error_code ec;  // another test process may have made the link a moment ago
    if (e.path().extension() != ".yaml") fs::create_directory_symlink(e.path(), link, ec);
  }
  std::error_code ec;
  fs::create_directory_symlink(src / "meshes", root / "meshes", ec);
  const std::string path = (dir / name).string();
  // Written whole, then renamed: test processes running in parallel write the same files and must never read
  // a half-written one.
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  std::ofstream(tmp) << text;
  fs::rename(tmp, path);
  return path;
}

std::string config_variant(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = demo_text();
  const auto pos = text.find(from);
  if (pos == std::string::npos || text.find(from, pos + 1) != std::string::npos)
    throw std::runtime_error("config_variant: '" + from + "' must occur exactly once in bo105.yaml");
  text.replace(pos, from.size(), to);
  return write_config(name, text);
}

config::AircraftConfig load_config(const std::string& path) { return config::load_aircraft_config(path); }

RigidBodyDemoModel rigid_body_model() {
  const config::AircraftConfig a = load_config(source_config());
  RigidBodyDemoModel m;
  m.mass_kg = a.mass.mass_kg;
  m.inertia_kg_m2 = a.mass.inertia_kg_m2();
  m.inverse_inertia = m.inertia_kg_m2.inverse();
  m.gravity_m_s2 = a.environment.gravity_m_s2;
  m.thrust_N_per_pct = a.executive.rigid_body.thrust_N_per_pct;
  m.roll_moment_N_m_per_pct = a.executive.rigid_body.roll_moment_N_m_per_pct;
  m.pitch_moment_N_m_per_pct = a.executive.rigid_body.pitch_moment_N_m_per_pct;
  m.yaw_moment_N_m_per_pct = a.executive.rigid_body.yaw_moment_N_m_per_pct;
  return m;
}

SpringMassDemoModel spring_mass_model() {
  const config::AircraftConfig a = load_config(source_config());
  return {math::kTwoPi * a.executive.spring_mass.natural_frequency_Hz, a.executive.spring_mass.damping_ratio,
          a.executive.spring_mass.acceleration_m_s2_per_pct};
}

std::string input_error_of(const std::function<void()>& f) {
  const std::string m = rotorsim::test::input_error_message(f);
  if (m.empty()) ADD_FAILURE() << "no InputError";
  return m;
}

}  // namespace rotorsim::exec::test
