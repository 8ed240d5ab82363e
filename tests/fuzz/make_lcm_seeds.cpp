// Writes the binary seeds of the LCM fuzz targets (run once by hand; the files are in the repository):
//   fuzz_make_lcm_seeds <tests/fuzz dir>
// controls_decoder/: an encoded rotorsim_controls_t in range, one out of range (clamped), one foreign type.
// input_log/: an lcm-logger file with applied inputs and a state event, as `lcm-logger` records a session,
// and the regress_lcm_* logs below.
#include <rotorsim_lcm/rotorsim_controls_t.hpp>
#include <rotorsim_lcm/rotorsim_state_t.hpp>

#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace {

rotorsim_lcm::rotorsim_controls_t controls(std::int64_t frame, double collective) {
  rotorsim_lcm::rotorsim_controls_t m{};
  m.sequence = frame + 1;
  m.source_id = 7;
  m.collective_pct = collective;
  m.longitudinal_pct = 50.0;
  m.lateral_pct = 48.5;
  m.pedal_pct = 51.25;
  m.apply_frame = frame;
  m.config_fingerprint = 0x1234abcd5678ef01;
  return m;
}

template <class M>
std::vector<unsigned char> encode(const M& m) {
  std::vector<unsigned char> b(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

void write(const std::string& path, const std::vector<unsigned char>& b) {
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(b.data()),
                                               static_cast<std::streamsize>(b.size()));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_make_lcm_seeds <tests/fuzz directory>\n");
    return 2;
  }
  const std::string dir = argv[1];
  write(dir + "/controls_decoder/seed_in_range.bin", encode(controls(-1, 55.0)));
  write(dir + "/controls_decoder/seed_clamped.bin", encode(controls(12, 130.0)));
  rotorsim_lcm::rotorsim_state_t st{};
  st.frame = 40;
  write(dir + "/controls_decoder/seed_foreign_type.bin", encode(st));
  {
    lcm::LogFile log(dir + "/input_log/seed_lcm_session.lcmlog", "w");
    std::int64_t n = 0;
    auto event = [&](const std::string& channel, std::vector<unsigned char> data) {
      lcm::LogEvent ev;
      ev.eventnum = n++;
      ev.timestamp = 1000 * n;
      ev.channel = channel;
      ev.datalen = static_cast<std::int32_t>(data.size());
      ev.data = data.data();
      log.writeEvent(&ev);
    };
    event("ROTORSIM_APPLIED", encode(controls(0, 55.0)));
    event("ROTORSIM_STATE", encode(st));
    event("ROTORSIM_APPLIED", encode(controls(20, 60.0)));
    event("OTHER_CHANNEL", {1, 2, 3});
  }
  // Regressions (found by reading the reader for the fuzz target): applied values the live session can
  // never have recorded (it clamps to 0..100 % and drops NaN) were replayed as they were.
  auto one_event_log = [&](const std::string& name, const rotorsim_lcm::rotorsim_controls_t& m) {
    lcm::LogFile log(dir + "/input_log/" + name, "w");
    std::vector<unsigned char> data = encode(m);
    lcm::LogEvent ev;
    ev.eventnum = 0;
    ev.timestamp = 0;
    ev.channel = "ROTORSIM_APPLIED";
    ev.datalen = static_cast<std::int32_t>(data.size());
    ev.data = data.data();
    log.writeEvent(&ev);
  };
  one_event_log("regress_lcm_nan_control.lcmlog", controls(3, std::nan("")));
  one_event_log("regress_lcm_control_150pct.lcmlog", controls(3, 150.0));
  one_event_log("regress_lcm_negative_frame.lcmlog", controls(-5, 50.0));
  return 0;
}
