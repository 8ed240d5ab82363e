// Whole-file reads with a size cap and a clear word for directories (see text_file.hpp).
#include "rotorsim/config/text_file.hpp"

#include "rotorsim/core/errors.hpp"

#include <fmt/format.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <system_error>

namespace rotorsim::config {

std::string input_file_problem(const std::string& path) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (path.empty()) return "no file name given";
  if (ec || st.type() == std::filesystem::file_type::not_found) return "not found (does it exist?)";
  if (st.type() == std::filesystem::file_type::directory) return "is a directory, expected a file";
  return "";
}

std::string read_text_file(const std::string& path, const std::string& what, std::size_t max_bytes) {
  if (const std::string p = input_file_problem(path); !p.empty())
    throw InputError(fmt::format("{}: {}: {}", path, what, p));
  // Opened without blocking, then read blocking: a named pipe with no writer would otherwise hold open() for ever
  // (`config check my.fifo`); now it reads as empty and is refused below, while a pipe that has a writer
  // (`config check <(cat x.yaml)`) reads as usual.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw InputError(fmt::format("{}: {}: cannot open the file (is it readable?)", path, what));
  struct stat st {};
  const bool is_pipe = ::fstat(fd, &st) == 0 && S_ISFIFO(st.st_mode);
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  std::FILE* f = ::fdopen(fd, "rb");
  if (!f) {
    ::close(fd);
    throw InputError(fmt::format("{}: {}: cannot open the file (is it readable?)", path, what));
  }
  std::string text;
  char buf[65536];
  std::size_t n = 0;
  // Read at most max_bytes + 1: enough to know the file is too big, and a never-ending device stops here.
  while (text.size() <= max_bytes && (n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
  const bool read_error = std::ferror(f) != 0;
  std::fclose(f);
  if (text.size() > max_bytes)
    throw InputError(fmt::format("{}: {}: expected a file of at most {} MiB, got more (a device, a pipe or not one of "
                                 "our files?)", path, what, max_bytes >> 20));
  if (read_error) throw InputError(fmt::format("{}: {}: read error", path, what));
  if (is_pipe && text.empty())
    throw InputError(fmt::format("{}: {}: is a named pipe with nothing written to it (no writer), expected a file",
                                 path, what));
  return text;
}

}  // namespace rotorsim::config
