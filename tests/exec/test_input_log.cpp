// Applied-input logs: exact round trip (hex floats), and every defect of a replay file reported with
// file:line and what was expected (truncation, another configuration, bad values).
#include "rotorsim/exec/input_log.hpp"

#include "exec_test_support.hpp"
#include "input_error_of.hpp"
#include "rotorsim/core/errors.hpp"

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>
#include <rotorsim_lcm/rotorsim_controls_t.hpp>

#include <cmath>
#include <fstream>
#include <vector>

using namespace rotorsim::exec;
using rotorsim::InputError;

namespace {
std::string write_log(const std::string& name, bool finish) {
  const std::string path = test::temp_path(name);
  InputLogWriter w(path, {0x1234abcdULL, 2'000'000, "demo_rigid_body"});
  AppliedInput a;
  a.values = {53.9375 + 1e-13, 50.0, 50.0, 50.0};
  w.write(a);
  a.frame = 17;
  a.sequence = 4;
  a.source_id = 42;
  a.values.lateral_pct = 100.0 / 3.0;  // not representable in short decimal
  w.write(a);
  if (finish) w.finish(100, "completed");
  w.flush();
  return path;
}

std::string expect_error(const std::string& path) {
  const std::string m = rotorsim::test::input_error_message([&] { read_input_log(path); });
  if (m.empty()) ADD_FAILURE() << "no InputError for " << path;
  return m;
}
}  // namespace

TEST(InputLog, RoundTripIsBitExact) {
  const InputLog log = read_input_log(write_log("roundtrip.log", true));
  EXPECT_EQ(log.header.config_fingerprint, 0x1234abcdULL);
  EXPECT_EQ(log.header.frame_period_ns, 2'000'000);
  EXPECT_EQ(log.header.model, "demo_rigid_body");
  ASSERT_EQ(log.inputs.size(), 2u);
  EXPECT_EQ(log.inputs[0].values.collective_pct, 53.9375 + 1e-13);
  EXPECT_EQ(log.inputs[1].values.lateral_pct, 100.0 / 3.0);
  EXPECT_EQ(log.inputs[1].frame, 17);
  EXPECT_EQ(log.inputs[1].source_id, 42);
  EXPECT_EQ(log.end_frame, 100);
  EXPECT_EQ(log.end_reason, "completed");
}

TEST(InputLog, TruncatedLogIsRefusedWithItsLine) {
  const std::string path = write_log("truncated.log", false);
  const std::string msg = expect_error(path);
  EXPECT_NE(msg.find(path + ":8:"), std::string::npos);
  EXPECT_NE(msg.find("truncated"), std::string::npos);
  // Cut in the middle of a line.
  const std::string whole = test::read_file(write_log("whole.log", true));
  const std::string cut_path = test::temp_path("cut.log");
  std::ofstream(cut_path) << whole.substr(0, whole.size() - 30);
  EXPECT_NE(expect_error(cut_path).find("expected"), std::string::npos);
}

TEST(InputLog, BadLinesAreLocated) {
  const std::string whole = test::read_file(write_log("base.log", true));
  auto variant = [&](const std::string& name, const std::string& from, const std::string& to) {
    std::string t = whole;
    t.replace(t.find(from), from.size(), to);
    const std::string p = test::temp_path(name);
    std::ofstream(p) << t;
    return p;
  };
  EXPECT_NE(expect_error(variant("magic.log", "rotorsim applied-input log v1", "something else")).find(":1:"), std::string::npos);
  EXPECT_NE(expect_error(variant("order.log", "input 17", "input 0")).find("a frame after 0"), std::string::npos);
  EXPECT_NE(expect_error(variant("value.log", "input 17 4 42 ", "input 17 4 42 nan ")).find("between 0 and 100"),
            std::string::npos);
  EXPECT_NE(expect_error(variant("kind.log", "end 100", "fin 100")).find("'input ...' or 'end ...'"), std::string::npos);
}

TEST(InputLog, LogOfAnotherConfigurationIsRefused) {
  const std::string path = write_log("other.log", true);
  const InputLog log = read_input_log(path);
  EXPECT_NO_THROW(check_log_matches(log, path, 0x1234abcdULL, 2'000'000));
  try {
    check_log_matches(log, path, 0x99ULL, 2'000'000);
    ADD_FAILURE() << "fingerprint mismatch accepted";
  } catch (const InputError& e) {
    std::printf("  error: %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("another or an edited configuration"), std::string::npos);
  }
}

// Found while writing the fuzz target of the replay readers (tests/fuzz/input_log/regress_*): text after
// the last field of an input or end line was ignored, and an lcm-logger log replayed applied values the
// live session can never have recorded (it drops NaN and clamps to 0..100 %) and negative frames.
TEST(InputLog, TrailingTextOnAnInputOrEndLineIsRefused) {
  const std::string whole = test::read_file(write_log("trail_base.log", true));
  for (const std::string& from : {std::string("end 100 completed"), std::string("input 17 4 42")}) {
    std::string t = whole;
    const std::size_t at = t.find('\n', t.find(from));
    t.insert(at, " 0x1p+0");
    const std::string p = test::temp_path("trail.log");
    std::ofstream(p) << t;
    const std::string msg = expect_error(p);
    EXPECT_NE(msg.find("expected '"), std::string::npos) << msg;
    EXPECT_NE(msg.find("0x1p+0'"), std::string::npos) << msg;
  }
}

TEST(InputLog, LcmLogWithImpossibleAppliedValuesIsRefused) {
  auto log_with = [](const std::string& name, double collective, std::int64_t frame) {
    rotorsim_lcm::rotorsim_controls_t m{};
    m.collective_pct = collective;
    m.longitudinal_pct = m.lateral_pct = m.pedal_pct = 50.0;
    m.apply_frame = frame;
    std::vector<unsigned char> data(static_cast<std::size_t>(m.getEncodedSize()));
    m.encode(data.data(), 0, static_cast<int>(data.size()));
    const std::string path = test::temp_path(name);
    lcm::LogFile f(path, "w");
    lcm::LogEvent ev;
    ev.eventnum = 0;
    ev.timestamp = 0;
    ev.channel = "APPLIED";
    ev.datalen = static_cast<std::int32_t>(data.size());
    ev.data = data.data();
    f.writeEvent(&ev);
    return path;
  };
  auto error_of = [](const std::string& path) {
    return rotorsim::test::input_error_message([&] { read_lcm_input_log(path, "APPLIED", "STATE", "STATS"); });
  };
  EXPECT_NO_THROW(read_lcm_input_log(log_with("ok.lcmlog", 100.0, 0), "APPLIED", "STATE", "STATS"));
  EXPECT_NE(error_of(log_with("nan.lcmlog", std::nan(""), 0)).find("between 0 and 100, got nan"), std::string::npos);
  EXPECT_NE(error_of(log_with("big.lcmlog", 150.0, 0)).find("between 0 and 100, got 150"), std::string::npos);
  EXPECT_NE(error_of(log_with("neg.lcmlog", 50.0, -5)).find("an applied frame >= 0, got -5"), std::string::npos);
}
