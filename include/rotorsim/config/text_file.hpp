// Reading a whole input file for the config readers (YAML, CSV, schedule and point files), written once: a
// directory, a missing file, a device or pipe that never ends (`config check /dev/zero`) and a file larger than the
// cap are refused with an InputError that says which (exit 2), instead of "got nothing" or reading forever.
#pragma once

#include <cstddef>
#include <string>

namespace rotorsim::config {

// The largest text input read (16 MiB): the shipped configuration files are under 20 kB and the largest table
// (an airfoil CSV) under 100 kB, so a bigger file is not one of ours.
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{16} << 20;

// "" when `path` can be read as an input file, else why not: "is a directory", "not found", "is not a regular file".
std::string input_file_problem(const std::string& path);

// The file's bytes; InputError "<path>: <what>: ..." when it is a directory, missing, unreadable or holds more than
// `max_bytes` (only max_bytes + 1 bytes are ever read, so /dev/zero stops at once).
std::string read_text_file(const std::string& path, const std::string& what,
                           std::size_t max_bytes = kMaxTextFileBytes);

}  // namespace rotorsim::config
