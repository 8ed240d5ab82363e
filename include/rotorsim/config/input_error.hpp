// The one exception type for bad input at the engine's boundary (config files, meshes, tables, CLI
// values, LCM logs). Its message is complete and located: "file:line:col: key.path: expected ..., got ...".
// The CLI maps it to exit code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace rotorsim {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace rotorsim
