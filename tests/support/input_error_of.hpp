// Shared by the bad-input tests: the message of the rotorsim::InputError a call throws.
#pragma once

#include "rotorsim/core/errors.hpp"

#include <cstdio>
#include <functional>
#include <string>

namespace rotorsim::test {

// Runs f; returns the message of the InputError it throws, printed so the test log shows the text a
// user would see, or "" when it throws none (callers decide whether that is a failure).
inline std::string input_error_message(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    std::printf("  error: %s\n", e.what());
    return e.what();
  }
  return "";
}

}  // namespace rotorsim::test
