// Strict parsing of numeric command-line options, written once for the commands (rotor, trim, fly, ...): the whole
// text one finite number (no empty string, no trailing text, no overflow), inside a documented interval; a refusal
// is an InputError "rotorsim <command>: <option>: expected <what and range>, got <text or value>" (exit 2).
#pragma once

#include "rotorsim/core/errors.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace rotorsim::cli {

struct Interval {
  double lo, hi;
  bool lo_open = false, hi_open = false;
  std::string describe() const { return fmt::format("{}{:g}, {:g}{}", lo_open ? "(" : "[", lo, hi, hi_open ? ")" : "]"); }
  bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi); }
};

// The whole text one finite number (strtod); false otherwise.
inline bool parse_double(const std::string& text, double& v) {
  const char* s = text.c_str();
  char* end = nullptr;
  errno = 0;
  v = std::strtod(s, &end);
  return !text.empty() && end != s && *end == '\0' && errno != ERANGE && std::isfinite(v);
}

[[noreturn]] inline void bad_option_of(const std::string& command, const std::string& option, const std::string& expected,
                                       const std::string& got) {
  throw InputError(fmt::format("rotorsim {}: {}: expected {}, got {}", command, option, expected, got));
}

inline double parse_number_of(const std::string& command, const std::string& option, const std::string& text,
                              const Interval& range, const char* unit = "") {
  const std::string what = fmt::format("a finite number in {}{}{}", range.describe(), *unit ? " " : "", unit);
  double v = 0.0;
  if (!parse_double(text, v)) bad_option_of(command, option, what, "'" + text + "'");
  if (!range.contains(v)) bad_option_of(command, option, what, fmt::format("{:g}", v));
  return v;
}

}  // namespace rotorsim::cli
