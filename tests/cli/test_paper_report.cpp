// tools/paper_report.py --quick (issue 16, item 4): the script runs the CLI on the fast model (15 states, modes 2,1,1)
// into a scratch directory and writes paper.md; the report must hold its sections and the numbers the CLI printed:
// derivatives read from the JSON documents the script kept (formatted as the report formats them, C's %.4g), the sign
// and range counts the CLI's own --table1 line prints (a second computation, in C++, of what the script counts in
// Python), the trim sweep's hover power, the response's time ratio and pre-input rates from its stdout.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "test_files.hpp"

namespace {

using rotorsim::test::json_values;
using rotorsim::test::read_whole_file;
using rotorsim::test::scratch_path;

std::string g4(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

std::string python() { return std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3"; }

TEST(PaperReport, QuickReportHoldsTheCliNumbers) {
  const std::string dir = scratch_path("paper_report", "quick");
  std::filesystem::remove_all(dir);
  const std::string raw = dir + "/raw";
  const std::string cmd = "cd '" ROTORSIM_SOURCE_DIR "' && " + python() + " tools/paper_report.py --quick --rotorsim '" ROTORSIM_CLI
                          "' --out-dir '" + dir + "' --work-dir '" + raw + "' 2>'" + dir + ".log'";
  const int status = std::system(cmd.c_str());
  ASSERT_EQ(status, 0) << cmd << "\n" << read_whole_file(dir + ".log");
  const std::string md = read_whole_file(dir + "/paper.md");
  ASSERT_FALSE(md.empty());

  // The sections, the blade-load section naming its command.
  for (const char* h : {"## What we lack", "## Fig. 9: trim", "## Table 1: stability and control derivatives",
                        "### The fuselage-interaction trends", "### Which fuselage method should be the default?",
                        "## Figs 10–15: oscillatory blade loads", "## Figs 16–17: nonlinear control response",
                        "## Computational time", "## The commands this report ran"})
    EXPECT_NE(md.find(h), std::string::npos) << "no section '" << h << "'";
  EXPECT_NE(md.find("`rotorsim loads`"), std::string::npos);
  for (const char* png : {"/paper_fig9_trim.png", "/paper_fig17_response.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + png)) << png;
    if (std::filesystem::exists(dir + png)) {
      EXPECT_GT(std::filesystem::file_size(dir + png), 10000u) << png;
    }
  }

  // Derivatives of both fuselage methods and of the fuselage-off set, from the JSON documents the script ran on.
  const std::string jd = read_whole_file(raw + "/derivs_direct.json"), jn = read_whole_file(raw + "/derivs_neumann.json");
  const std::vector<std::string> names = {"Xu", "Mw", "Lp", "Mq", "Lq", "M_theta1s", "L_theta1c"};
  std::string expr_d = "' '.join(repr(x) for x in (", expr_o = expr_d, expr_n = expr_d;
  for (const std::string& n : names) {
    expr_d += "d['derivatives']['" + n + "'], ";
    expr_o += "d['table1_other']['derivatives']['" + n + "'], ";
    expr_n += "d['derivatives']['" + n + "'], ";
  }
  const std::vector<double> vd = json_values(jd, expr_d + "))"), vo = json_values(jd, expr_o + "))"),
                            vn = json_values(jn, expr_n + "))");
  ASSERT_EQ(vd.size(), names.size());
  ASSERT_EQ(vo.size(), names.size());
  ASSERT_EQ(vn.size(), names.size());
  EXPECT_EQ(json_values(jd, "d['model']['fuselage'] == 'direct', d['table1_other']['model']['fuselage'] == 'off'"),
            (std::vector<double>{1, 1}));
  EXPECT_EQ(json_values(jn, "d['model']['fuselage'] == 'neumann'"), std::vector<double>{1});
  for (std::size_t i = 0; i < names.size(); ++i) {
    // A Table 1 row: "| name | unit | off | direct | rel | neumann | ...".
    const std::regex row("\\| " + names[i] + " \\| [^|]+ \\| " + std::regex_replace(g4(vo[i]), std::regex("[.+]"), "\\$&") +
                         " \\| " + std::regex_replace(g4(vd[i]), std::regex("[.+]"), "\\$&") + " \\| [^|]+ \\| " +
                         std::regex_replace(g4(vn[i]), std::regex("[.+]"), "\\$&") + " \\|");
    EXPECT_TRUE(std::regex_search(md, row)) << names[i] << ": off " << g4(vo[i]) << ", direct " << g4(vd[i]) << ", neumann "
                                            << g4(vn[i]) << " not in its Table 1 row";
    std::printf("%s: off %s, direct %s, neumann %s (from the CLI's JSON) found in the report's row\n", names[i].c_str(),
                g4(vo[i]).c_str(), g4(vd[i]).c_str(), g4(vn[i]).c_str());
  }

  // The CLI's own counts (its --table1 line on stderr, computed in C++) against the report's count table (Python).
  const std::string err = read_whole_file(raw + "/derivs_direct.err");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(err, m, std::regex("majority: (\\d+)/19 \\(nf\\), (\\d+)/19 \\(wf\\); inside the AFDD-DLR-NAE "
                                                   "range: (\\d+)/19 \\(nf\\), (\\d+)/19 \\(wf\\)")));
  const std::string sign_row = "| sign of the identification majority | " + m[1].str() + " | " + m[2].str() + " |";
  const std::string range_row = "| inside the AFDD–DLR–NAE range | " + m[3].str() + " | " + m[4].str() + " |";
  EXPECT_NE(md.find(sign_row), std::string::npos) << sign_row;
  EXPECT_NE(md.find(range_row), std::string::npos) << range_row;
  std::printf("CLI counts: signs %s/%s, in range %s/%s (off/direct): in the report\n", m[1].str().c_str(), m[2].str().c_str(),
              m[3].str().c_str(), m[4].str().c_str());

  // Fig. 9: the hover point's power of each sweep, "%.1f" in the trim table's "off / direct / neumann" cell.
  char cell[128];
  const auto hover_kW = [&](const std::string& fus) {
    const std::vector<double> v = json_values(read_whole_file(raw + "/trim_sweep_" + fus + ".out"), "d['points'][0]['mu'], d['points'][0]['power_kW']");
    EXPECT_EQ(v.size(), 2u);
    EXPECT_EQ(v.at(0), 0.0);
    return v.at(1);
  };
  std::snprintf(cell, sizeof cell, "| %.1f / %.1f / %.1f |", hover_kW("off"), hover_kW("direct"), hover_kW("neumann"));
  EXPECT_NE(md.find(cell), std::string::npos) << "hover power " << cell;
  std::printf("hover power off / direct / neumann %s: in the report\n", cell);

  // Figs 16-17: every variant's time ratio and largest pre-input rate, as `rotorsim response` printed them.
  const std::string rout = read_whole_file(raw + "/response_fig16.out");
  const std::regex ratio("(\\S+): trim .*time ratio ([0-9.]+) \\(trim"), pre("(\\S+): largest rate before the input ([0-9.]+) deg/s");
  int n_ratio = 0, n_pre = 0;
  for (std::sregex_iterator it(rout.begin(), rout.end(), ratio), end; it != end; ++it, ++n_ratio)
    EXPECT_NE(md.find((*it)[2].str()), std::string::npos) << (*it)[1] << " time ratio " << (*it)[2];
  for (std::sregex_iterator it(rout.begin(), rout.end(), pre), end; it != end; ++it, ++n_pre) {
    EXPECT_NE(md.find("| " + std::regex_replace((*it)[1].str(), std::regex("_"), " ") + " | " + (*it)[2].str() + " ("),
              std::string::npos) << (*it)[1] << " pre-input rate " << (*it)[2];
    EXPECT_LE(std::stod((*it)[2].str()), 0.5) << "issue 16: started from trim, rates <= 0.5 deg/s before the input";
  }
  EXPECT_EQ(n_ratio, 3);
  EXPECT_EQ(n_pre, 3);
  EXPECT_NE(md.find("initial off-axis ratio q/p"), std::string::npos);

  // Figs 10-15: the root flap moment's 1P amplitude of every case and setting, as `rotorsim loads --json` gave it,
  // in the case's table row "| flap 0.144 R | fuselage | mean | 1P |".
  const std::string lj = read_whole_file(raw + "/loads.out");
  const std::vector<double> n_runs = json_values(lj, "sum(len(c['runs']) for c in d['cases'])");
  ASSERT_EQ(n_runs.size(), 1u);
  EXPECT_EQ(n_runs[0], 4.0) << "two cases, without and with the fuselage";
  for (int k = 0; k < static_cast<int>(n_runs[0]); ++k) {
    const std::string run = "[r for c in d['cases'] for r in c['runs']][" + std::to_string(k) + "]";
    const std::vector<double> v = json_values(lj, run + "['loads']['flap_0.144']['mean_N_m'], " + run + "['loads']['flap_0.144']['amplitude_N_m'][0]");
    ASSERT_EQ(v.size(), 2u);
    std::snprintf(cell, sizeof cell, "| %.1f | %.1f |", v[0], v[1]);
    EXPECT_NE(md.find(cell), std::string::npos) << "root flap mean and 1P " << cell;
  }
}

}  // namespace
