// CLI11 validators for numeric options, written once for the rotorsim commands and rotorsim-inject (issue 18: every
// numeric option parsed strictly, checked finite and in its documented range, a refusal naming the option, the value
// and the range, exit 2). A validator sees the option's text before CLI11 converts it, so "nan", "inf", "", "1e400"
// and trailing text are refused, not turned into a number.
#pragma once

#include "option_numbers.hpp"

#include <CLI/CLI.hpp>

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

namespace rotorsim::cli {

// A finite number in `range` (unit for the message).
inline CLI::Validator finite_in(const Interval& range, const std::string& unit = "") {
  const std::string what = fmt::format("a finite number in {}{}{}", range.describe(), unit.empty() ? "" : " ", unit);
  return CLI::Validator(
      [range, what](std::string& text) -> std::string {
        double v = 0.0;
        if (!parse_double(text, v)) return fmt::format("expected {}, got '{}'", what, text);
        if (!range.contains(v)) return fmt::format("expected {}, got {:g}", what, v);
        return {};
      },
      what);
}

// A whole number in [lo, hi] (counts, priorities): "", "1.5", "1e400", "nan" and trailing text are refused, where
// CLI11 alone reads "" as 0.
inline CLI::Validator whole_in(int lo, int hi, const std::string& unit = "") {
  const std::string what = fmt::format("a whole number in [{}, {}]{}{}", lo, hi, unit.empty() ? "" : " ", unit);
  return CLI::Validator(
      [lo, hi, what](std::string& text) -> std::string {
        double v = 0.0;
        if (!parse_double(text, v) || v != std::floor(v)) return fmt::format("expected {}, got '{}'", what, text);
        if (v < lo || v > hi) return fmt::format("expected {}, got {:g}", what, v);
        return {};
      },
      what);
}

// A whole number, one of `allowed` (e.g. the Peters-He state presets); `what` names them in the message.
inline CLI::Validator one_of(const std::vector<int>& allowed, const std::string& what) {
  return CLI::Validator(
      [allowed, what](std::string& text) -> std::string {
        double v = 0.0;
        const bool whole = parse_double(text, v) && v == std::floor(v);
        for (const int a : allowed)
          if (whole && v == a) return {};
        return fmt::format("expected {}, got '{}'", what, text);
      },
      what);
}

}  // namespace rotorsim::cli
