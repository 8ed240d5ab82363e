// Aerofoil table CSV reader with located errors (non-monotonic alpha or Mach, missing columns,
// NaN, fewer than two Mach rows, alpha grid not -180..180 deg or differing between Mach rows).
#include "rotorsim/config/airfoil_csv.hpp"
#include "rotorsim/config/text_file.hpp"

#include "rotorsim/core/errors.hpp"
#include "rotorsim/math/units.hpp"

#include <fmt/format.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rotorsim::config {

using aero::AirfoilTable;

namespace {

constexpr std::array<const char*, 5> kColumns = {"mach", "alpha_deg", "cl", "cd", "cm"};

struct Field {
  std::string text;
  int column;  // 1-based character column of the field's start
};

std::vector<Field> split(const std::string& line) {
  std::vector<Field> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    std::string f = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    // Trim blanks and a trailing carriage return (files edited on Windows).
    std::size_t b = f.find_first_not_of(" \t\r"), e = f.find_last_not_of(" \t\r");
    out.push_back({b == std::string::npos ? std::string() : f.substr(b, e - b + 1), static_cast<int>(start) + 1});
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

[[noreturn]] void fail(const std::string& file, int line, int col, const std::string& what,
                       const std::string& expected, const std::string& got) {
  throw InputError(fmt::format("{}:{}:{}: {}: expected {}{}", file, line, col, what, expected,
                               got.empty() ? std::string() : ", got " + got));
}

}  // namespace

AirfoilTable parse_airfoil_table(const std::string& text, const std::string& file, const std::string& name) {
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  std::array<int, 5> col_index{-1, -1, -1, -1, -1};
  std::size_t n_fields = 0;
  bool have_header = false;

  std::vector<double> mach_rows, alpha_first, alpha_block, cl, cd, cm;
  std::vector<int> alpha_first_lines, alpha_block_lines;  // file line of each alpha of the first block
  int block_start_line = 0, last_line = 0;
  auto close_block = [&](int at_line) {
    if (alpha_block.empty()) return;
    if (std::abs(alpha_block.front() + 180.0) > 1e-9 || std::abs(alpha_block.back() - 180.0) > 1e-9)
      fail(file, at_line, 1, "column 'alpha_deg'",
           fmt::format("the Mach {:g} block to run from -180 to 180 deg", mach_rows.back()),
           fmt::format("{:g} .. {:g} deg (block from line {})", alpha_block.front(), alpha_block.back(),
                       block_start_line));
    if (alpha_first.empty()) {
      alpha_first = alpha_block;
      alpha_first_lines = alpha_block_lines;
    } else if (alpha_block.size() != alpha_first.size()) {
      fail(file, at_line, 1, "column 'alpha_deg'",
           fmt::format("the same {} alpha values in every Mach block", alpha_first.size()),
           fmt::format("{} in the Mach {:g} block", alpha_block.size(), mach_rows.back()));
    }
    alpha_block.clear();
    alpha_block_lines.clear();
  };

  while (std::getline(in, line)) {
    ++line_no;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::vector<Field> fields = split(line);
    if (!have_header) {
      n_fields = fields.size();
      for (std::size_t c = 0; c < kColumns.size(); ++c)
        for (std::size_t k = 0; k < fields.size(); ++k)
          if (fields[k].text == kColumns[c]) col_index[c] = static_cast<int>(k);
      for (std::size_t c = 0; c < kColumns.size(); ++c)
        if (col_index[c] < 0)
          fail(file, line_no, 1, "header", "columns mach, alpha_deg, cl, cd, cm",
               fmt::format("no column '{}' in '{}'", kColumns[c], line));
      have_header = true;
      continue;
    }
    last_line = line_no;
    if (fields.size() != n_fields)
      fail(file, line_no, 1, "row", fmt::format("{} comma-separated values as in the header", n_fields),
           fmt::format("{}", fields.size()));
    std::array<double, 5> v{};
    for (std::size_t c = 0; c < kColumns.size(); ++c) {
      const Field& f = fields[static_cast<std::size_t>(col_index[c])];
      const std::string what = fmt::format("column '{}'", kColumns[c]);
      char* end = nullptr;
      errno = 0;
      const double x = std::strtod(f.text.c_str(), &end);
      if (f.text.empty() || end != f.text.c_str() + f.text.size() || errno == ERANGE)
        fail(file, line_no, f.column, what, "a number", fmt::format("'{}'", f.text));
      if (!std::isfinite(x)) fail(file, line_no, f.column, what, "a finite number", fmt::format("'{}'", f.text));
      v[c] = x;
    }
    const double M = v[0], a = v[1];
    const Field& fm = fields[static_cast<std::size_t>(col_index[0])];
    const Field& fa = fields[static_cast<std::size_t>(col_index[1])];
    if (M < 0.0 || M >= 1.0) fail(file, line_no, fm.column, "column 'mach'", "a Mach number in [0, 1)", fm.text);
    if (v[3] < 0.0)
      fail(file, line_no, fields[static_cast<std::size_t>(col_index[3])].column, "column 'cd'",
           "a drag coefficient >= 0", fields[static_cast<std::size_t>(col_index[3])].text);
    if (mach_rows.empty() || M != mach_rows.back()) {
      if (!mach_rows.empty() && !(M > mach_rows.back()))
        fail(file, line_no, fm.column, "column 'mach'",
             fmt::format("Mach blocks in strictly increasing order (after {:g})", mach_rows.back()), fm.text);
      close_block(line_no - 1);
      mach_rows.push_back(M);
      block_start_line = line_no;
    }
    if (!alpha_block.empty() && !(a > alpha_block.back()))
      fail(file, line_no, fa.column, "column 'alpha_deg'",
           fmt::format("alpha strictly increasing within the Mach {:g} block (after {:g})", M, alpha_block.back()),
           fa.text);
    if (!alpha_first.empty()) {
      const std::size_t i = alpha_block.size();
      if (i >= alpha_first.size() || alpha_first[i] != a)
        fail(file, line_no, fa.column, "column 'alpha_deg'",
             i < alpha_first.size() ? fmt::format("{:g} (the alpha grid of the first Mach block)", alpha_first[i])
                                    : std::string("no more rows in this Mach block (the first block is shorter)"),
             fa.text);
    }
    alpha_block.push_back(a);
    alpha_block_lines.push_back(line_no);
    cl.push_back(v[2]);
    cd.push_back(v[3]);
    cm.push_back(v[4]);
  }
  if (!have_header) fail(file, line_no, 1, "header", "a header line naming mach, alpha_deg, cl, cd, cm", "none");
  close_block(last_line);
  if (mach_rows.size() < 2)
    fail(file, last_line, 1, "column 'mach'", "at least two Mach blocks",
         fmt::format("{}", mach_rows.size()));
  std::vector<double> alpha_rad(alpha_first.size());
  for (std::size_t i = 0; i < alpha_first.size(); ++i) alpha_rad[i] = math::deg_to_rad(alpha_first[i]);
  alpha_rad.front() = -math::kPi;
  alpha_rad.back() = math::kPi;
  // The ends snap to -pi and pi (within 1e-9 deg): a neighbour as close as that would no longer increase.
  for (std::size_t i = 1; i < alpha_rad.size(); ++i)
    if (!(alpha_rad[i] > alpha_rad[i - 1]))
      fail(file, alpha_first_lines[i], 1, "column 'alpha_deg'",
           "alpha values at least 1e-9 deg from -180 and 180 except the end rows",
           fmt::format("{:.17g} next to {:.17g}", alpha_first[i], alpha_first[i - 1]));
  try {
    return AirfoilTable(name, std::move(alpha_rad), std::move(mach_rows), std::move(cl), std::move(cd), std::move(cm));
  } catch (const std::invalid_argument& e) {  // every rule is checked above; this names the file if one is missed
    throw InputError(fmt::format("{}: aerofoil table: {}", file, e.what()));
  }
}

AirfoilTable load_airfoil_table(const std::string& path, const std::string& name) {
  return parse_airfoil_table(read_text_file(path, "aerofoil table"), path, name);
}

}  // namespace rotorsim::config
