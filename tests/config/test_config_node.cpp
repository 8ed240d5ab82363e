// ConfigNode: every accessor's error names file:line:col, the key path and what was expected;
// numbers are range-checked (NaN and inf refused unless allowed); unknown keys are errors.
#include "rotorsim/config/aircraft_config.hpp"
#include "rotorsim/config/config_node.hpp"
#include "rotorsim/core/errors.hpp"

#include "input_error_of.hpp"

#include "rotorsim/config/text_file.hpp"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

using rotorsim::config::ConfigNode;
using rotorsim::config::Range;

namespace {
std::string error_of(const std::function<void()>& f) {
  const std::string m = rotorsim::test::input_error_message(f);
  return m.empty() ? "(no error)" : m;
}
const char* kDoc =
    "a:\n"
    "  length_m: 2.5\n"
    "  spring_N_m_per_rad: .inf\n"
    "  count: 3\n"
    "  flag: true\n"
    "  mode: fast\n"
    "  list_m: [1.0, 2.0, 3.0]\n"
    "  bad: .nan\n";
}  // namespace

TEST(ConfigNode, ReadsValuesAndRecordsThem) {
  const auto root = ConfigNode::load_string(kDoc, "doc.yaml");
  const auto a = root.child("a");
  EXPECT_EQ(a.number("length_m", Range::positive()), 2.5);
  EXPECT_TRUE(std::isinf(a.number("spring_N_m_per_rad", Range::positive().with_infinite())));
  EXPECT_EQ(a.integer("count", 1, 5), 3);
  EXPECT_TRUE(a.boolean("flag"));
  EXPECT_EQ(a.choice("mode", {"fast", "slow"}), "fast");
  EXPECT_EQ(a.numbers("list_m", Range::positive(), 3).size(), 3u);
  ASSERT_GE(root.resolved().size(), 8u);
  EXPECT_EQ(root.resolved()[0].key_path, "a.length_m");
  EXPECT_EQ(root.resolved()[0].value, "2.5");
  std::printf("resolved %zu values; first %s = %s\n", root.resolved().size(), root.resolved()[0].key_path.c_str(),
              root.resolved()[0].value.c_str());
}

TEST(ConfigNode, ErrorsAreLocatedAndSayWhatWasExpected) {
  const auto root = ConfigNode::load_string(kDoc, "doc.yaml");
  const auto a = root.child("a");
  EXPECT_EQ(error_of([&] { a.number("spring_N_m_per_rad", Range::positive()); }),
            "doc.yaml:3:23: a.spring_N_m_per_rad: expected a positive number, got inf");
  EXPECT_EQ(error_of([&] { a.number("bad"); }), "doc.yaml:8:8: a.bad: expected a finite number, got nan");
  EXPECT_EQ(error_of([&] { a.number("length_m", Range::closed(0.0, 1.0)); }),
            "doc.yaml:2:13: a.length_m: expected a number in [0, 1], got 2.5");
  EXPECT_EQ(error_of([&] { a.integer("count", 4, 8); }), "doc.yaml:4:10: a.count: expected an integer in [4, 8], got 3");
  EXPECT_EQ(error_of([&] { a.choice("mode", {"slow", "stop"}); }),
            "doc.yaml:6:9: a.mode: expected one of slow | stop, got 'fast'");
  EXPECT_EQ(error_of([&] { a.numbers("list_m", Range::positive(), 4); }),
            "doc.yaml:7:11: a.list_m: expected a list of at least 4 numbers, got 3 elements");
  EXPECT_EQ(error_of([&] { a.child("missing_m"); }),
            "doc.yaml:2:3: a.missing_m: missing required key (expected 'missing_m' inside 'a')");
  EXPECT_EQ(error_of([&] { a.expect_keys({"length_m", "count"}); }),
            "doc.yaml:3:3: a.spring_N_m_per_rad: unknown key (expected one of: length_m, count)");
  EXPECT_EQ(error_of([&] { a.boolean("mode"); }), "doc.yaml:6:9: a.mode: expected true or false, got 'fast'");
}

TEST(ConfigNode, SyntaxErrorsAndTopLevelShape) {
  EXPECT_EQ(error_of([] { ConfigNode::load_string("a: [1, 2\n", "s.yaml"); }),
            "s.yaml:2:1: YAML syntax error: end of sequence flow not found");
  EXPECT_EQ(error_of([] { ConfigNode::load_string("- 1\n- 2\n", "s.yaml"); }),
            "s.yaml:1:1: expected a YAML map of sections at the top level, got a list");
}

TEST(ConfigNode, RangeDescriptionsAndBounds) {
  EXPECT_TRUE(Range::positive().contains(1e-300));
  EXPECT_FALSE(Range::positive().contains(0.0));
  EXPECT_TRUE(Range::non_negative().contains(0.0));
  EXPECT_FALSE(Range::any().contains(std::nan("")));
  EXPECT_FALSE(Range::any().contains(INFINITY));
  EXPECT_TRUE(Range::any().with_infinite().contains(-INFINITY));
  EXPECT_FALSE(Range::open_closed(0.0, 1.0).contains(0.0));
  EXPECT_TRUE(Range::open_closed(0.0, 1.0).contains(1.0));
  EXPECT_EQ(Range::open_closed(0.0, 2.0).describe(), "a number in (0, 2]");
  EXPECT_EQ(Range::positive().with_infinite().describe(), "a positive number (or .inf)");
}

TEST(AircraftConfig, Bo105LoadsWithTheDocumentedValues) {
  const auto a = rotorsim::config::load_aircraft_config(std::string(ROTORSIM_SOURCE_DIR) + "/config/bo105.yaml");
  EXPECT_EQ(a.main_rotor.n_blades, 4);
  EXPECT_DOUBLE_EQ(a.main_rotor.radius_m, 4.91);
  EXPECT_NEAR(a.main_rotor.shaft_tilt_forward_rad, 3.0 * M_PI / 180.0, 1e-15);
  EXPECT_DOUBLE_EQ(a.mass.mass_kg, 2200.0);
  // Inertia tensor: symmetric positive definite with -Ixz off the diagonal.
  const Eigen::Matrix3d I = a.mass.inertia_kg_m2();
  EXPECT_DOUBLE_EQ(I(0, 2), -660.0);
  EXPECT_GT(I.determinant(), 0.0);
  // Control mapping: 50 % collective is mid-range.
  EXPECT_NEAR(a.controls.collective.to_rad(50.0), 9.8 * M_PI / 180.0, 1e-15);  // half the paper's 19.6 deg span
  std::printf("bo105: R = %.2f m, Omega R = %.1f m/s, mass %.0f kg\n", a.main_rotor.radius_m,
              a.main_rotor.radius_m * a.main_rotor.omega_rad_s, a.mass.mass_kg);
}

// Issue 18, silently accepted files: yaml-cpp keeps the first of two equal keys and YAML::Load reads the first
// document only; both are refused where the second one starts.
TEST(ConfigNode, RefusesADuplicateKeyAtItsSecondOccurrence) {
  EXPECT_EQ(error_of([] { ConfigNode::load_string("a:\n  x: 1\n  y: 2\n  x: 3\n", "d.yaml"); }),
            "d.yaml:4:3: a.x: duplicate key (first given at line 2; each key once)");
  // Inside a list element, and at the top level.
  EXPECT_EQ(error_of([] { ConfigNode::load_string("l:\n  - {t: 1, t: 2}\n", "d.yaml"); }),
            "d.yaml:2:12: l[0].t: duplicate key (first given at line 2; each key once)");
  EXPECT_EQ(error_of([] { ConfigNode::load_string("a: 1\nb: 2\na: 3\n", "d.yaml"); }),
            "d.yaml:3:1: a: duplicate key (first given at line 1; each key once)");
  // Equal keys in different maps are fine.
  EXPECT_EQ(error_of([] { ConfigNode::load_string("a: {x: 1}\nb: {x: 2}\n", "d.yaml"); }), "(no error)");
}

TEST(ConfigNode, RefusesASecondDocument) {
  EXPECT_EQ(error_of([] { ConfigNode::load_string("a: 1\n---\nb: 2\n", "d.yaml"); }),
            "d.yaml:3:1: expected one YAML document, got a second one (a '---' line); put every section in one map");
  // An empty second document (a trailing '---') is located at its marker.
  EXPECT_EQ(error_of([] { ConfigNode::load_string("---\na: 1\n---\n", "d.yaml"); }),
            "d.yaml:3:1: expected one YAML document, got a second one (a '---' line); put every section in one map");
  // One document with its start and end markers is fine.
  EXPECT_EQ(error_of([] { ConfigNode::load_string("---\na: 1\n...\n", "d.yaml"); }), "(no error)");
}

TEST(ConfigNode, LoadFileSaysADirectoryIsADirectoryAndStopsOnEndlessFiles) {
  EXPECT_EQ(error_of([] { ConfigNode::load_file(ROTORSIM_SOURCE_DIR "/config"); }),
            ROTORSIM_SOURCE_DIR "/config: YAML file: is a directory, expected a file");
  EXPECT_EQ(error_of([] { ConfigNode::load_file("/dev/zero"); }),
            "/dev/zero: YAML file: expected a file of at most 16 MiB, got more (a device, a pipe or not one of our files?)");
}

// A named pipe nobody writes to held open() for ever (issue 18's "must not read forever"); one with a writer is
// read as a file, so `config check <(...)` still works.
TEST(ConfigNode, LoadFileRefusesANamedPipeWithNoWriterAndReadsOneWithAWriter) {
  const std::string fifo = testing::TempDir() + "/rotorsim_config_fifo_" + std::to_string(::getpid());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(error_of([&] { ConfigNode::load_file(fifo); }),
            fifo + ": YAML file: is a named pipe with nothing written to it (no writer), expected a file");
  ::signal(SIGPIPE, SIG_IGN);  // a write after a reader gave up fails with EPIPE instead of ending the test
  std::thread writer([&] {
    const int w = ::open(fifo.c_str(), O_WRONLY);  // counts as a writer at once, then waits for a reader
    if (w >= 0) {
      EXPECT_EQ(::write(w, "a: 1\n", 5), 5);
      ::close(w);
    }
  });
  // Give the writer time to block in open(): the reader then finds a writer and waits for its data. Should the
  // reader still come first, it reads nothing and is refused, and tries again.
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  std::string text;
  for (int attempt = 0; attempt < 200 && text.empty(); ++attempt) {
    try {
      text = rotorsim::config::read_text_file(fifo, "YAML file");
    } catch (const rotorsim::InputError&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));  // opened before the writer: empty, try again
    }
  }
  writer.join();
  EXPECT_EQ(text, "a: 1\n");
  ::unlink(fifo.c_str());
}
