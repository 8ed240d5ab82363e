// Shared helpers of the executive tests: configuration files, temporary paths, file hashing.
#pragma once

#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/exec/demo_models.hpp"

#include <cstdint>
#include <functional>
#include <string>

namespace rotorsim::exec::test {

// config/bo105.yaml with `executive.model: demo_rigid_body` (the executive's tests fly its demonstration model,
// selected explicitly: the file's default is the aircraft), written once into the build tree.
std::string source_config();
std::string aircraft_config();  // config/bo105.yaml itself
// A copy of source_config() (the demo-model file) in the build tree with `from` replaced by `to` (must occur once).
std::string config_variant(const std::string& name, const std::string& from, const std::string& to);
// Writes an aircraft file where its relative paths (airfoils/, ../meshes/) resolve; returns its path.
std::string write_config(const std::string& name, const std::string& text);
std::string temp_path(const std::string& name);  // in <build>/tests/exec_tmp/
std::string read_file(const std::string& path);
// Runs f; returns the message of the InputError it throws (and prints it), or records a failure.
std::string input_error_of(const std::function<void()>& f);
std::uint64_t file_hash(const std::string& path);
config::AircraftConfig load_config(const std::string& path);
// The demo models with the executive section's parameters of config/bo105.yaml.
RigidBodyDemoModel rigid_body_model();
SpringMassDemoModel spring_mass_model();

}  // namespace rotorsim::exec::test
