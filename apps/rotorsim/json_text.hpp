// JSON text for the commands that print one JSON document (rotor, trim, ...): numbers (non-finite as null) and
// strings (quotes and backslashes escaped), written once.
#pragma once

#include <fmt/format.h>

#include <cmath>
#include <string>

namespace rotorsim::cli {

inline std::string json_number(double v) { return std::isfinite(v) ? fmt::format("{:.10g}", v) : "null"; }

inline std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

}  // namespace rotorsim::cli
