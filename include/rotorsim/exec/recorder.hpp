// The recording thread: writes the applied-input log (--record) and the trajectory CSV (--out) from
// the executive's lossless queues, hashes the CSV bytes, flushes on stop (end of run, signal, abort).
#pragma once

#include "rotorsim/exec/executive.hpp"
#include "rotorsim/exec/input_log.hpp"

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

namespace rotorsim::exec {

// Column header of traj.csv (one line, no newline).
const char* trajectory_csv_header();
// One traj.csv row for `r` (frame period in ns for the time column), with a newline.
std::string trajectory_csv_row(const StateRecord& r, std::int64_t frame_period_ns);

class Recorder {
 public:
  // Empty paths disable that output. Throws InputError when a file cannot be created.
  Recorder(Executive& exec, const std::string& input_log_path, const InputLogHeader& header,
           const std::string& trajectory_path);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  void start();
  // Drains both queues, writes the end line of the input log and closes the files.
  void finish(std::int64_t end_frame, const std::string& reason);

  // FNV-1a of every trajectory byte written (header included).
  std::uint64_t trajectory_hash() const { return hash_.h; }
  std::int64_t trajectory_rows() const { return rows_; }
  std::int64_t inputs_written() const { return inputs_; }

 private:
  void loop();
  bool drain();

  Executive& exec_;
  std::unique_ptr<InputLogWriter> inputs_log_;
  std::FILE* traj_ = nullptr;
  std::string traj_path_;
  Fnv1a hash_;
  std::int64_t rows_ = 0, inputs_ = 0;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  bool finished_ = false;
};

}  // namespace rotorsim::exec
