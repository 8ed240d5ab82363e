// Recording and reading of applied-input logs (text with hex floats; lcm-logger files), see input_log.hpp.
#include "rotorsim/exec/input_log.hpp"

#include "rotorsim/config/text_file.hpp"
#include "rotorsim/core/errors.hpp"

#include <rotorsim_lcm/rotorsim_controls_t.hpp>
#include <rotorsim_lcm/rotorsim_exec_stats_t.hpp>
#include <rotorsim_lcm/rotorsim_state_t.hpp>

#include <lcm/lcm-cpp.hpp>

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

namespace rotorsim::exec {
namespace {

constexpr const char* kMagicLine = "# rotorsim applied-input log v1";

[[noreturn]] void fail(const std::string& path, int line, const std::string& expected, const std::string& got) {
  throw InputError(fmt::format("{}:{}: expected {}, got {}", path, line, expected, got));
}

}  // namespace

InputLogWriter::InputLogWriter(const std::string& path, const InputLogHeader& h) : path_(path) {
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) throw InputError(fmt::format("{}: cannot create the input record: {}", path, std::strerror(errno)));
  fmt::print(f_, "{}\n", kMagicLine);
  fmt::print(f_, "config_fingerprint {:016x}\n", h.config_fingerprint);
  fmt::print(f_, "frame_period_ns {}\n", h.frame_period_ns);
  fmt::print(f_, "model {}\n", h.model);
  fmt::print(f_, "# input <frame> <sequence> <source> <collective_pct> <longitudinal_pct> <lateral_pct> <pedal_pct> (hex floats)\n");
  std::fflush(f_);
}

InputLogWriter::~InputLogWriter() {
  if (f_) std::fclose(f_);
}

void InputLogWriter::write(const AppliedInput& in) {
  // %a round-trips every double exactly, so the replay applies bit-identical values.
  std::fprintf(f_, "input %lld %lld %d %a %a %a %a\n", static_cast<long long>(in.frame),
               static_cast<long long>(in.sequence), in.source_id, in.values.collective_pct,
               in.values.longitudinal_pct, in.values.lateral_pct, in.values.pedal_pct);
}

void InputLogWriter::finish(std::int64_t end_frame, const std::string& reason) {
  fmt::print(f_, "end {} {}\n", end_frame, reason);
  flush();
}

void InputLogWriter::flush() { std::fflush(f_); }

InputLog read_input_log(const std::string& path) {
  if (const std::string p = config::input_file_problem(path); !p.empty())
    throw InputError(fmt::format("{}: the replay file: {}", path, p));
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("{}: cannot open the replay file: {}", path, std::strerror(errno)));
  InputLog log;
  std::string line;
  int n = 0;
  auto next = [&](const std::string& what) {
    if (!std::getline(in, line)) fail(path, n + 1, what, "end of file (truncated log)");
    ++n;
  };
  next(fmt::format("the first line '{}'", kMagicLine));
  if (line != kMagicLine) fail(path, n, fmt::format("'{}' (a rotorsim --record file or an lcm-logger file)", kMagicLine),
                               fmt::format("'{}'", line.substr(0, 60)));
  auto header_value = [&](const std::string& key) {
    next(fmt::format("'{} <value>'", key));
    std::istringstream s(line);
    std::string k, v;
    s >> k >> v;
    if (k != key || v.empty()) fail(path, n, fmt::format("'{} <value>'", key), fmt::format("'{}'", line));
    return v;
  };
  const std::string fp = header_value("config_fingerprint");
  char* endp = nullptr;
  log.header.config_fingerprint = std::strtoull(fp.c_str(), &endp, 16);
  if (*endp != '\0') fail(path, n, "a hexadecimal fingerprint", fp);
  const std::string period = header_value("frame_period_ns");
  log.header.frame_period_ns = std::strtoll(period.c_str(), &endp, 10);
  if (*endp != '\0' || log.header.frame_period_ns <= 0) fail(path, n, "a positive integer period in ns", period);
  log.header.model = header_value("model");
  bool ended = false;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    if (ended) fail(path, n, "nothing after the 'end' line", fmt::format("'{}'", line));
    std::istringstream s(line);
    std::string kind;
    s >> kind;
    if (kind == "end") {
      if (!(s >> log.end_frame >> log.end_reason) || log.end_frame < 0 || !(s >> std::ws).eof())
        fail(path, n, "'end <frames> <reason>'", fmt::format("'{}'", line));
      ended = true;
      continue;
    }
    if (kind != "input") fail(path, n, "'input ...' or 'end ...'", fmt::format("'{}'", line));
    AppliedInput a;
    std::string v[4];
    if (!(s >> a.frame >> a.sequence >> a.source_id >> v[0] >> v[1] >> v[2] >> v[3]))
      fail(path, n, "'input <frame> <sequence> <source> <4 controls in %>'", fmt::format("'{}'", line));
    double* dst[4] = {&a.values.collective_pct, &a.values.longitudinal_pct, &a.values.lateral_pct, &a.values.pedal_pct};
    for (int i = 0; i < 4; ++i) {
      *dst[i] = std::strtod(v[i].c_str(), &endp);
      if (*endp != '\0' || !std::isfinite(*dst[i]) || *dst[i] < 0.0 || *dst[i] > 100.0)
        fail(path, n, "a control value in % of travel between 0 and 100", v[i]);
    }
    if (!(s >> std::ws).eof())  // checked after the values, so a bad value is named first
      fail(path, n, "'input <frame> <sequence> <source> <4 controls in %>' and nothing after", fmt::format("'{}'", line));
    if (!log.inputs.empty() && a.frame <= log.inputs.back().frame)
      fail(path, n, fmt::format("a frame after {} (one applied input per frame, in order)", log.inputs.back().frame),
           std::to_string(a.frame));
    if (a.frame < 0) fail(path, n, "a frame >= 0", std::to_string(a.frame));
    log.inputs.push_back(a);
  }
  if (!ended) fail(path, n + 1, "the 'end <frames> <reason>' line of a complete log", "end of file (truncated log)");
  if (!log.inputs.empty() && log.inputs.back().frame > log.end_frame)
    fail(path, n, fmt::format("inputs at frames up to the end frame {}", log.end_frame),
         fmt::format("an input at frame {}", log.inputs.back().frame));
  return log;
}

bool is_lcm_log_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char m[4] = {0, 0, 0, 0};
  in.read(reinterpret_cast<char*>(m), 4);
  return in.gcount() == 4 && m[0] == 0xED && m[1] == 0xA1 && m[2] == 0xDA && m[3] == 0x01;
}

InputLog read_lcm_input_log(const std::string& path, const std::string& applied_channel,
                            const std::string& state_channel, const std::string& stats_channel) {
  lcm::LogFile file(path, "r");
  if (!file.good()) throw InputError(fmt::format("{}: cannot open the lcm log: {}", path, std::strerror(errno)));
  std::FILE* fp = file.getFilePtr();
  std::fseek(fp, 0, SEEK_END);
  const long size = std::ftell(fp);
  std::fseek(fp, 0, SEEK_SET);
  InputLog log;
  log.end_reason = "lcm-log";
  long events = 0, end_of_last = 0;
  bool have_fp = false;
  std::int64_t last_state_frame = -1;
  while (const lcm::LogEvent* ev = file.readNextEvent()) {
    ++events;
    end_of_last = std::ftell(fp);
    if (ev->channel == applied_channel) {
      rotorsim_lcm::rotorsim_controls_t m;
      if (m.decode(ev->data, 0, ev->datalen) < 0)
        throw InputError(fmt::format("{}: event {} (channel {}): expected a rotorsim_controls_t message, got {} "
                                     "undecodable bytes (unknown type on this channel)", path, events, ev->channel, ev->datalen));
      const auto fpv = static_cast<std::uint64_t>(m.config_fingerprint);
      if (have_fp && fpv != log.header.config_fingerprint)
        throw InputError(fmt::format("{}: event {}: expected config fingerprint {:016x} as in earlier events, got {:016x} "
                                     "(two sessions in one log?)", path, events, log.header.config_fingerprint, fpv));
      log.header.config_fingerprint = fpv;
      have_fp = true;
      AppliedInput a;
      a.frame = m.apply_frame;
      a.sequence = m.sequence;
      a.source_id = m.source_id;
      a.values = {m.collective_pct, m.longitudinal_pct, m.lateral_pct, m.pedal_pct};
      // The session applied these after clamping, so a value outside 0..100 % (or NaN) is a corrupt log.
      for (double v : {a.values.collective_pct, a.values.longitudinal_pct, a.values.lateral_pct, a.values.pedal_pct})
        if (!std::isfinite(v) || v < 0.0 || v > 100.0)
          throw InputError(fmt::format("{}: event {} (channel {}): expected control values in % of travel between 0 "
                                       "and 100, got {} (a corrupt log)", path, events, ev->channel, v));
      if (a.frame < 0)
        throw InputError(fmt::format("{}: event {} (channel {}): expected an applied frame >= 0, got {}", path,
                                     events, ev->channel, a.frame));
      if (!log.inputs.empty() && a.frame <= log.inputs.back().frame)
        throw InputError(fmt::format("{}: event {}: expected applied frames in increasing order, got frame {} after {} "
                                     "(two sessions in one log?)", path, events, a.frame, log.inputs.back().frame));
      log.inputs.push_back(a);
    } else if (ev->channel == state_channel) {
      rotorsim_lcm::rotorsim_state_t s;
      if (s.decode(ev->data, 0, ev->datalen) < 0)
        throw InputError(fmt::format("{}: event {} (channel {}): expected a rotorsim_state_t message, got {} "
                                     "undecodable bytes", path, events, ev->channel, ev->datalen));
      last_state_frame = std::max(last_state_frame, s.frame);
    } else if (ev->channel == stats_channel) {
      rotorsim_lcm::rotorsim_exec_stats_t s;
      if (s.decode(ev->data, 0, ev->datalen) < 0)
        throw InputError(fmt::format("{}: event {} (channel {}): expected a rotorsim_exec_stats_t message, got {} "
                                     "undecodable bytes", path, events, ev->channel, ev->datalen));
      last_state_frame = std::max(last_state_frame, s.frame);
    }
  }
  if (end_of_last != size)
    throw InputError(fmt::format("{}: expected whole lcm-logger events to the end of the file ({} bytes), got a "
                                 "truncated event after byte {} (event {})", path, size, end_of_last, events + 1));
  if (log.inputs.empty())
    throw InputError(fmt::format("{}: expected applied inputs on channel {}, got none in {} events", path,
                                 applied_channel, events));
  log.end_frame = std::max(last_state_frame, log.inputs.back().frame);
  log.header.frame_period_ns = 0;  // not carried by the lcm messages; the fingerprint covers the period
  return log;
}

void check_log_matches(const InputLog& log, const std::string& path, std::uint64_t fp, std::int64_t period_ns) {
  if (log.header.config_fingerprint != fp)
    throw InputError(fmt::format("{}: expected a log recorded with this configuration (fingerprint {:016x}), got one "
                                 "recorded with fingerprint {:016x} (another or an edited configuration)",
                                 path, fp, log.header.config_fingerprint));
  if (log.header.frame_period_ns != 0 && log.header.frame_period_ns != period_ns)
    throw InputError(fmt::format("{}: expected frame_period_ns {}, got {}", path, period_ns, log.header.frame_period_ns));
}

void check_log_model(const InputLog& log, const std::string& path, const std::string& model,
                     const std::string& config_path) {
  if (log.header.model.empty() || log.header.model == model) return;
  throw InputError(fmt::format("{}: expected a log recorded with model '{}' (what {} flies), got one recorded with "
                               "model '{}'", path, model, config_path, log.header.model));
}

}  // namespace rotorsim::exec
