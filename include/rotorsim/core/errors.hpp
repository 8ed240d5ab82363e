// The error kinds every module may throw, below all modules (no module dependency): bad data at the
// boundary, and a state that stopped being finite inside a step. The CLI maps them to exit codes.
#pragma once

#include <stdexcept>
#include <string>

namespace rotorsim {

// Bad input at the engine's boundary (config files, meshes, tables, CLI values, LCM logs, option
// structs checked on construction). Its message is complete and located: "file:line:col: key.path:
// expected ..., got ...". Exit code 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

// A quantity computed inside a step is not finite (or a solution ran away) although every input was
// checked at the boundary: the model diverged. Never reported as bad input. Exit code 3, with a dump.
class DivergenceError : public std::runtime_error {
 public:
  explicit DivergenceError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace rotorsim
