// Applied-input logs: the text file `rotorsim run --record` writes (hex floats, exact) and the reader
// of it and of lcm-logger files (ROTORSIM_APPLIED channel) for `--replay`. Both carry the config
// fingerprint so a log of another configuration is refused.
#pragma once

#include "rotorsim/exec/controls.hpp"

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace rotorsim::exec {

struct InputLogHeader {
  std::uint64_t config_fingerprint = 0;
  std::int64_t frame_period_ns = 0;
  std::string model;
};

struct InputLog {
  InputLogHeader header;
  std::vector<AppliedInput> inputs;  // in frame order
  std::int64_t end_frame = -1;       // frames the recorded run completed
  std::string end_reason;            // completed | stopped | aborted
};

// Writes a log as inputs come; `finish` writes the end line that marks the file complete.
class InputLogWriter {
 public:
  // Throws InputError when the file cannot be created.
  InputLogWriter(const std::string& path, const InputLogHeader& header);
  ~InputLogWriter();
  InputLogWriter(const InputLogWriter&) = delete;
  InputLogWriter& operator=(const InputLogWriter&) = delete;
  void write(const AppliedInput& in);
  void finish(std::int64_t end_frame, const std::string& reason);
  void flush();

 private:
  std::string path_;
  std::FILE* f_ = nullptr;
};

// Reads a --record file. Throws InputError "file:line: expected ..., got ..." on any defect,
// including a missing end line (a truncated file).
InputLog read_input_log(const std::string& path);

// Reads the applied inputs of an lcm-logger file (channel `applied_channel`); the run length is the
// last frame seen on `state_channel` or `stats_channel` (the final statistics carry the frame count).
// Throws InputError on a truncated or undecodable file.
InputLog read_lcm_input_log(const std::string& path, const std::string& applied_channel,
                            const std::string& state_channel, const std::string& stats_channel);

// True when the file starts with the lcm-logger magic number.
bool is_lcm_log_file(const std::string& path);

// Throws InputError unless the log was recorded with this configuration and frame period.
void check_log_matches(const InputLog& log, const std::string& path, std::uint64_t config_fingerprint,
                       std::int64_t frame_period_ns);

// Throws InputError unless the log names `model` (the model `config_path` flies), naming both. Logs without
// a model name (lcm-logger files) pass: their fingerprint still has to match.
void check_log_model(const InputLog& log, const std::string& path, const std::string& model,
                     const std::string& config_path);

// 64-bit FNV-1a, for config fingerprints and state-log hashes.
struct Fnv1a {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void add(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= p[i];
      h *= 0x100000001b3ull;
    }
  }
  void add(const std::string& s) { add(s.data(), s.size() + 1); }  // the terminator separates fields
};

}  // namespace rotorsim::exec
