// The CLI's two-column numeric CSV files (`rotorsim rotor --points`, `rotorsim inflow --shape`): a header line that
// must match, then rows "a,b" of two finite numbers with no other text; blank lines and lines starting with '#'
// are skipped, a trailing '\r' is dropped. Every refusal names the file and line (InputError, exit 2). The callers
// add their own range checks with the row's line number.
#pragma once

#include "rotorsim/config/text_file.hpp"
#include "rotorsim/core/errors.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace rotorsim::cli {

struct CsvPair {
  double a, b;
  int line;
};

struct CsvPairs {
  std::vector<CsvPair> rows;
  int last_line = 0;  // the file's last line number (for "none after the header" messages)
};

inline CsvPairs read_csv_pairs(const std::string& path, const std::string& header) {
  std::istringstream in(config::read_text_file(path, "CSV file with columns " + header));
  CsvPairs out;
  std::string line;
  bool seen_header = false;
  while (std::getline(in, line)) {
    ++out.last_line;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (!seen_header) {
      if (line != header)
        throw InputError(fmt::format("{}:{}: expected the header '{}', got '{}'", path, out.last_line, header, line));
      seen_header = true;
      continue;
    }
    const auto comma = line.find(',');
    const std::string x = line.substr(0, comma), y = comma == std::string::npos ? "" : line.substr(comma + 1);
    char* ex = nullptr;
    char* ey = nullptr;
    const double a = std::strtod(x.c_str(), &ex), b = std::strtod(y.c_str(), &ey);
    if (comma == std::string::npos || x.empty() || y.empty() || *ex != '\0' || *ey != '\0' || !std::isfinite(a) ||
        !std::isfinite(b))
      throw InputError(fmt::format("{}:{}: expected two finite numbers '{}', got '{}'", path, out.last_line, header, line));
    out.rows.push_back({a, b, out.last_line});
  }
  return out;
}

}  // namespace rotorsim::cli
