// Scratch files of the tests: a path in a per-suite directory under the build tree, and a whole file read back.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace rotorsim::test {

// <build>/tests/<subdir>/<name>, the directory created.
inline std::string scratch_path(const std::string& subdir, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(ROTORSIM_BINARY_DIR) / "tests" / subdir;
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

inline std::string read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace rotorsim::test
