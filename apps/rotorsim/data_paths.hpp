// Where the CLI finds its shipped data (aerofoil files, plotting scripts): the source tree it was built
// from while that exists, else the installed copy under <prefix>/share/rotorsim.
#pragma once

#include <filesystem>

namespace rotorsim::cli {

// `relative` below the source tree (e.g. "config/airfoils", "tools") or, failing that, the install.
inline std::filesystem::path shipped_data(const std::filesystem::path& relative) {
  const std::filesystem::path source = std::filesystem::path(ROTORSIM_SOURCE_DIR) / relative;
  if (std::filesystem::exists(source)) return source;
  return std::filesystem::path(ROTORSIM_DATA_DIR) / relative;
}

}  // namespace rotorsim::cli
