// Shared by the fuzz targets (tests/fuzz/*.cpp): a scratch directory for readers that take a path, and the
// check that turns a broken promise of a reader into a crash libFuzzer (or the corpus replay) reports.
// A reader may refuse any input with rotorsim::InputError (exit 2 at the CLI); anything else escaping it
// (another exception, a sanitizer report, a failed check below) is a bug.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace rotorsim::fuzz {

// Aborts with a message: libFuzzer saves the input as crash-<sha1>, the replay test fails on it.
[[noreturn]] inline void broken(const char* what) {
  std::fprintf(stderr, "fuzz target: reader broke its promise: %s\n", what);
  std::abort();
}
inline void check(bool ok, const char* what) {
  if (!ok) broken(what);
}

// One directory per process under the system temp directory, removed at exit.
class ScratchDir {
 public:
  ScratchDir() {
    std::string templ = (std::filesystem::temp_directory_path() / "rotorsim-fuzz-XXXXXX").string();
    if (!mkdtemp(templ.data())) broken("cannot create a scratch directory");
    dir_ = templ;
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return dir_; }
  // Writes the bytes to `name` in the directory (replacing it) and returns its path.
  std::string write(const std::string& name, const std::uint8_t* data, std::size_t size) const {
    const std::filesystem::path p = dir_ / name;
    std::ofstream f(p, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    f.close();
    if (!f) broken("cannot write the scratch file");
    return p.string();
  }

 private:
  std::filesystem::path dir_;
};

}  // namespace rotorsim::fuzz
