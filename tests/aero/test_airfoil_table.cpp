// Unit tests of the static aerofoil tables and of the table and parameter readers' located errors.
#include "aero_test_util.hpp"
#include "input_error_of.hpp"

#include "rotorsim/config/airfoil_csv.hpp"
#include "rotorsim/config/lb_parameters_file.hpp"
#include "rotorsim/core/errors.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace rotorsim::aero {
namespace {

using math::deg_to_rad;
using config::load_airfoil;
using config::load_airfoil_table;
using config::parse_airfoil_table;
using config::parse_lb_parameters;

std::string read(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// Error text of parse_airfoil_table on `text` (empty if it parsed).
std::string table_error(const std::string& text) {
  return rotorsim::test::input_error_message([&] { parse_airfoil_table(text, "bad.csv", "bad"); });
}

// A small valid table: Mach 0 and 0.5, alpha -180, 0, 180.
std::string small_table(const std::string& row_override = "", int which = -1) {
  std::vector<std::string> rows = {"mach,alpha_deg,cl,cd,cm", "0,-180,0,0.02,0", "0,0,0.1,0.01,-0.01",
                                   "0,180,0,0.02,0",           "0.5,-180,0,0.02,0", "0.5,0,0.12,0.012,-0.012",
                                   "0.5,180,0,0.02,0"};
  if (which >= 0) rows[static_cast<std::size_t>(which)] = row_override;
  std::string s = "# test table\n";
  for (const auto& r : rows) s += r + "\n";
  return s;
}

TEST(AirfoilTable, NodesOfTheCsvAreReturnedExactlyAndMidpointsBilinearly) {
  const AirfoilTable t = load_airfoil_table(test::airfoil_path("naca0012.csv"), "NACA 0012");
  // Line of the file for M = 0.3, alpha = 10 deg, read independently of the parser.
  std::istringstream in(read(test::airfoil_path("naca0012.csv")));
  std::string line;
  double cl = 0, cd = 0, cm = 0, cl2 = 0;
  while (std::getline(in, line)) {
    if (line.rfind("0.3,10,", 0) == 0) std::sscanf(line.c_str(), "0.3,10,%lf,%lf,%lf", &cl, &cd, &cm);
    if (line.rfind("0.3,10.25,", 0) == 0) std::sscanf(line.c_str(), "0.3,10.25,%lf", &cl2);
  }
  const StaticCoefficients s = t.lookup(deg_to_rad(10.0), 0.3);
  std::printf("node (10 deg, M 0.3): cl %.6f vs file %.6f, cd %.6f vs %.6f, cm %.6f vs %.6f\n", s.cl, cl, s.cd, cd,
              s.cm, cm);
  EXPECT_NEAR(s.cl, cl, 1e-12);
  EXPECT_NEAR(s.cd, cd, 1e-12);
  EXPECT_NEAR(s.cm, cm, 1e-12);
  EXPECT_NEAR(t.lookup(deg_to_rad(10.125), 0.3).cl, 0.5 * (cl + cl2), 1e-12);
}

TEST(AirfoilTable, AlphaIsPeriodicAndMachIsHeldOutsideTheTable) {
  const AirfoilTable t = load_airfoil_table(test::airfoil_path("naca23012.csv"), "NACA 23012");
  const auto a = t.lookup(deg_to_rad(-170.0), 0.4), b = t.lookup(deg_to_rad(190.0), 0.4);
  EXPECT_NEAR(a.cl, b.cl, 1e-12);
  EXPECT_NEAR(a.cd, b.cd, 1e-12);
  EXPECT_NEAR(t.lookup(deg_to_rad(4.0), 0.95).cl, t.lookup(deg_to_rad(4.0), 0.9).cl, 1e-15);
  EXPECT_NEAR(t.lookup(deg_to_rad(4.0), -0.1).cl, t.lookup(deg_to_rad(4.0), 0.0).cl, 1e-15);
  // Both ends of the circle carry the same values (the tables are closed).
  EXPECT_NEAR(t.lookup(-math::kPi, 0.3).cl, t.lookup(math::kPi - 1e-12, 0.3).cl, 1e-9);
}

TEST(AirfoilTable, FlatPlateInterpolationErrorIsWithinTheLinearInterpolationBound) {
  const AirfoilData d = flat_plate_airfoil(IndicialForm::Compressible);
  double max_err = 0.0;
  const double h = deg_to_rad(0.25);
  for (double a = -3.0; a < 3.0; a += 0.0123) {
    const double M = 0.25;  // between rows 0.2 and 0.3: Mach interpolation error is included
    const double exact = math::kTwoPi * std::sin(a) / std::sqrt(1 - M * M);
    max_err = std::max(max_err, std::abs(d.table.lookup(a, M).cl - exact));
  }
  // alpha: |f''| h^2/8 with |f''| <= 2 pi/beta; Mach: |d2/dM2 (1/beta)| dM^2/8 * 2 pi, dM = 0.1.
  const double bound = math::kTwoPi / std::sqrt(1 - 0.09) * h * h / 8 + math::kTwoPi * 1.6 * 0.01 / 8;
  std::printf("flat plate cl: max interpolation error %.3e, bound %.3e\n", max_err, bound);
  EXPECT_LT(max_err, bound);
  EXPECT_GT(max_err, 0.0);
}

TEST(AirfoilCsv, ValidSmallTableParses) { EXPECT_EQ(table_error(small_table()), ""); }

TEST(AirfoilCsv, NonMonotonicAlphaIsALocatedError) {
  const std::string e = table_error(small_table("0,-190,0.1,0.01,0", 2));
  std::printf("%s\n", e.c_str());
  EXPECT_NE(e.find("bad.csv:4:"), std::string::npos);
  EXPECT_NE(e.find("alpha_deg"), std::string::npos);
  EXPECT_NE(e.find("strictly increasing"), std::string::npos);
}

TEST(AirfoilCsv, NonMonotonicMachIsALocatedError) {
  std::string s = small_table();
  s += "0.2,-180,0,0.02,0\n0.2,0,0.1,0.01,0\n0.2,180,0,0.02,0\n";
  const std::string e = table_error(s);
  std::printf("%s\n", e.c_str());
  EXPECT_NE(e.find("bad.csv:9:"), std::string::npos);
  EXPECT_NE(e.find("'mach'"), std::string::npos);
}

TEST(AirfoilCsv, MissingColumnIsALocatedError) {
  const std::string e = table_error(small_table("mach,alpha_deg,cl,cd", 0));
  std::printf("%s\n", e.c_str());
  EXPECT_NE(e.find("bad.csv:2:"), std::string::npos);
  EXPECT_NE(e.find("no column 'cm'"), std::string::npos);
}

TEST(AirfoilCsv, NanIsALocatedErrorNamingTheColumn) {
  const std::string e = table_error(small_table("0,0,nan,0.01,-0.01", 2));
  std::printf("%s\n", e.c_str());
  EXPECT_NE(e.find("bad.csv:4:"), std::string::npos);
  EXPECT_NE(e.find("column 'cl'"), std::string::npos);
  const std::string e2 = table_error(small_table("0,0,0.1,abc,-0.01", 2));
  EXPECT_NE(e2.find("column 'cd'"), std::string::npos);
}

TEST(AirfoilCsv, FewerThanTwoMachRowsIsAnError) {
  const std::string e = table_error("mach,alpha_deg,cl,cd,cm\n0,-180,0,0.02,0\n0,0,0.1,0.01,0\n0,180,0,0.02,0\n");
  std::printf("%s\n", e.c_str());
  EXPECT_NE(e.find("bad.csv:4:"), std::string::npos);
  EXPECT_NE(e.find("at least two Mach blocks"), std::string::npos);
}

TEST(AirfoilCsv, AlphaGridMustCoverTheCircleAndMatchBetweenBlocks) {
  const std::string e = table_error(small_table("0,170,0,0.02,0", 3));
  std::printf("%s\n", e.c_str());
  EXPECT_NE(e.find("-180 to 180"), std::string::npos);
  const std::string e2 = table_error(small_table("0.5,1,0.12,0.012,-0.012", 5));
  std::printf("%s\n", e2.c_str());
  EXPECT_NE(e2.find("bad.csv:7:"), std::string::npos);
  EXPECT_NE(e2.find("alpha grid of the first Mach block"), std::string::npos);
  EXPECT_NE(table_error(small_table("0,0,0.1,-0.01,-0.01", 2)).find("'cd'"), std::string::npos);
}

// --- Leishman-Beddoes parameter files -------------------------------------------------------------
std::string lb_error(const std::string& yaml) {
  return rotorsim::test::input_error_message([&] { parse_lb_parameters(config::ConfigNode::load_string(yaml, "bad_lb.yaml"), "."); });
}

std::string lb_yaml(const std::string& form = "compressible", const std::string& a2 = "0.7",
                    const std::string& tp = "[1.7, 1.8]", const std::string& mach = "[0.3, 0.4]") {
  return "airfoil: X\ntable_file: x.csv\nindicial:\n  form: " + form + "\n  A1: 0.3\n  A2: " + a2 +
         "\n  b1: 0.14\n  b2: 0.53\n  A5: 1.0\n  b5: 5.0\nvortex:\n  strouhal_shedding: 0.19\n  cp_travel_chord: 0.2\n"
         "unsteady_cutout_deg: 45\nmin_speed_m_s: 1.0\nby_mach:\n  mach: " + mach +
         "\n  cn_alpha_per_rad: [6.5, 6.5]\n  alpha0_deg: [0, 0]\n  cn1: [1.45, 1.2]\n  cn2: [-1.45, -1.2]\n"
         "  Tp: " + tp + "\n  Tf: [3, 2.5]\n  Tv: [6, 6]\n  Tvl: [7, 9]\n  eta: [0.965, 0.96]\n  K0: [0.0025, 0.006]\n"
         "  K1: [-0.135, -0.135]\n  K2: [0.04, 0.05]\n";
}

TEST(LbParameterFile, ValidFileParsesAndInterpolatesInMach) {
  ASSERT_EQ(lb_error(lb_yaml()), "");
  const LbParameters p = parse_lb_parameters(config::ConfigNode::load_string(lb_yaml(), "ok.yaml"), "dir");
  EXPECT_EQ(p.table_file, "dir/x.csv");
  EXPECT_NEAR(p.at_mach(0.35).Tp, 1.75, 1e-12);
  EXPECT_NEAR(p.at_mach(0.1).Tp, 1.7, 1e-12);
  EXPECT_NEAR(p.at_mach(0.9).Tvl, 9.0, 1e-12);
}

TEST(LbParameterFile, NonPositiveTimeConstantIsALocatedError) {
  const std::string e = lb_error(lb_yaml("compressible", "0.7", "[1.7, 0.0]"));
  std::printf("%s\n", e.c_str());
  EXPECT_NE(e.find("bad_lb.yaml:"), std::string::npos);
  EXPECT_NE(e.find("by_mach.Tp[1]"), std::string::npos);
  EXPECT_NE(e.find("positive"), std::string::npos);
}

TEST(LbParameterFile, IndicialConstantsMustSumAsTheirFormRequires) {
  const std::string e = lb_error(lb_yaml("compressible", "0.6"));
  std::printf("%s\n", e.c_str());
  EXPECT_NE(e.find("bad_lb.yaml:6:"), std::string::npos);
  EXPECT_NE(e.find("indicial.A2"), std::string::npos);
  EXPECT_NE(e.find("A1 + A2 = 1"), std::string::npos);
  EXPECT_NE(lb_error(lb_yaml("incompressible_wagner", "0.7")).find("A1 + A2 = 0.5"), std::string::npos);
  EXPECT_EQ(lb_error(lb_yaml("incompressible_wagner", "0.2")), "");
}

TEST(LbParameterFile, MachMustIncreaseAndColumnsMatchIt) {
  const std::string e = lb_error(lb_yaml("compressible", "0.7", "[1.7, 1.8]", "[0.4, 0.3]"));
  std::printf("%s\n", e.c_str());
  EXPECT_NE(e.find("by_mach.mach[1]"), std::string::npos);
  const std::string e2 = lb_error(lb_yaml("compressible", "0.7", "[1.7]"));
  std::printf("%s\n", e2.c_str());
  EXPECT_NE(e2.find("by_mach.Tp"), std::string::npos);
  EXPECT_NE(e2.find("2 values"), std::string::npos);
}

TEST(LbParameterFile, ShippedAerofoilsLoad) {
  for (const char* f : {"naca0012_lb.yaml", "naca23012_lb.yaml"}) {
    const AirfoilData d = load_airfoil(test::airfoil_path(f));
    EXPECT_GE(d.table.mach_rows().size(), 2u);
    EXPECT_GE(d.params.by_mach.size(), 1u);
    EXPECT_EQ(d.table.mach_rows().front(), 0.0);
    EXPECT_NEAR(d.table.mach_rows().back(), 0.9, 1e-12);
  }
}

}  // namespace
}  // namespace rotorsim::aero

#include "rotorsim/config/aero_config.hpp"

namespace rotorsim::aero {
namespace {

TEST(AeroConfigSection, ResolvesTheAerofoilRelativeToTheAircraftFileAndReadsTheMode) {
  const std::string file = std::string(ROTORSIM_SOURCE_DIR) + "/config/aircraft_under_test.yaml";
  const auto cfg = config::parse_aero(config::ConfigNode::load_string(
      "blade_airfoil_file: airfoils/naca23012_lb.yaml\nlb_mode: attached_only\nshed_wake_lag: false\n", file));
  EXPECT_EQ(cfg.options.mode, LbMode::AttachedOnly);
  EXPECT_FALSE(cfg.options.shed_wake_lag);
  EXPECT_EQ(cfg.blade_airfoil.params.airfoil, "NACA 23012");
  const LbModel m = cfg.blade_model();
  EXPECT_EQ(m.options().mode, LbMode::AttachedOnly);
  std::string e;
  try {
    config::parse_aero(config::ConfigNode::load_string(
        "blade_airfoil_file: airfoils/none_lb.yaml\nlb_mode: full\nshed_wake_lag: true\n", file));
  } catch (const InputError& err) {
    e = err.what();
  }
  std::printf("%s\n", e.c_str());
  EXPECT_NE(e.find("aircraft_under_test.yaml:1:"), std::string::npos);
  EXPECT_NE(e.find("blade_airfoil_file"), std::string::npos);
  std::string e2;
  try {
    config::parse_aero(config::ConfigNode::load_string(
        "blade_airfoil_file: airfoils/naca23012_lb.yaml\nlb_mode: fast\nshed_wake_lag: true\n", file));
  } catch (const InputError& err) {
    e2 = err.what();
  }
  EXPECT_NE(e2.find("full | attached_only | quasi_steady"), std::string::npos);
}

}  // namespace
}  // namespace rotorsim::aero

// Found while writing the fuzz target (tests/fuzz/airfoil_table/regress_alpha_snaps_to_neighbour.csv):
// the end rows may sit within 1e-9 deg of -180/180 and are snapped to -pi/pi, so a first row at
// -180.0000000005 followed by one at exactly -180 (-pi after conversion) left two equal nodes and the
// table constructor's std::invalid_argument escaped the reader (exit 1, no file or line).
TEST(AirfoilCsv, AlphaThatSnapsOntoItsNeighbourIsALocatedError) {
  const std::string text =
      "mach,alpha_deg,cl,cd,cm\n"
      "0,-180.0000000005,0,0.02,0\n0,-180,0,0.02,0\n0,180,0,0.02,0\n"
      "0.5,-180.0000000005,0,0.02,0\n0.5,-180,0,0.02,0\n0.5,180,0,0.02,0\n";
  const std::string e = rotorsim::aero::table_error(text);
  EXPECT_NE(e.find("bad.csv:3:1: column 'alpha_deg'"), std::string::npos) << e;
  EXPECT_NE(e.find("at least 1e-9 deg from -180"), std::string::npos) << e;
}
