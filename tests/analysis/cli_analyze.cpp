// `flexrail analyze rainflow | safety` end to end: outputs checked against known answers,
// errors against their one-line messages and exit code 1.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"

using flexrail::test::run_flexrail;
using flexrail::test::test_file;
using flexrail::test::test_path;

namespace {
nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::string forces_csv(std::size_t n, double q_right) {
  std::string s = "# t [s], s [m], forces [N]\nt,s,Y1L,Q1L,Y1R,Q1R\n";
  for (std::size_t i = 0; i < n; ++i)
    s += std::to_string(i / 200.0) + "," + std::to_string(i * 0.1) + ",30000,90000,-10000," +
         std::to_string(q_right) + "\n";
  return s;
}
}  // namespace

TEST(AnalyzeCli, RainflowAstmExampleWithDamage) {
  // The ASTM E1049 example scaled by 1e8 (ranges 300..900 MPa) on EN 1993-1-9 detail 160: all
  // ranges lie above its 117.9 MPa knee, so D = sum n_i (S_i / 160 MPa)^3 / 2e6 exactly.
  const auto csv = test_file("astm.csv",
                             "t,stress,s\n0,-2,0\n1,1,1\n2,-3,2\n3,5,3\n4,-1,4\n"
                             "5,3,5\n6,-4,6\n7,4,7\n8,-2,8\n");
  const auto json = test_path("astm.json");
  const auto r = run_flexrail("analyze rainflow " + csv +
                              " --column stress --scale 1e8 --sn en1993_detail_160 --json " + json);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = read_json(json);
  const std::vector<std::pair<double, double>> expected = {
      {3e8, 0.5}, {4e8, 1.5}, {6e8, 0.5}, {8e8, 1.0}, {9e8, 0.5}};
  ASSERT_EQ(j["count_by_range"].size(), expected.size());
  double damage = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(j["count_by_range"][i]["range"].get<double>(), expected[i].first);
    EXPECT_EQ(j["count_by_range"][i]["count"].get<double>(), expected[i].second);
    damage += expected[i].second * std::pow(expected[i].first / 160e6, 3) / 2e6;
  }
  EXPECT_NEAR(j["damage"].get<double>() / damage, 1.0, 1e-12);
  // Distance from column s: 8 m.
  EXPECT_NEAR(j["damage_per_km"].get<double>(), damage / 0.008, damage / 0.008 * 1e-12);
  EXPECT_NE(r.output.find("4 cycles"), std::string::npos) << r.output;
}

TEST(AnalyzeCli, RainflowErrors) {
  const auto csv = test_file("short.csv", "x\n1\n");
  auto r = run_flexrail("analyze rainflow " + csv + " --column x");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.output, "flexrail: error: rainflow: a series needs at least 2 points, got 1\n");
  const auto ok = test_file("two.csv", "x\n1\n2\n");
  r = run_flexrail("analyze rainflow " + ok + " --column x --sn no_such_curve");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.output.rfind("flexrail: error: unknown S-N curve 'no_such_curve' (known: ", 0), 0u)
      << r.output;
  const auto bad = test_file("bad.csv", "x\n1\ninf\n");
  r = run_flexrail("analyze rainflow " + bad + " --column x");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.output, "flexrail: error: " + bad + ": line 3: column 'x': value 'inf' is not finite\n");
}

TEST(AnalyzeCli, SafetyOfSteadyForces) {
  // Steady forces: Y/Q left 1/3, SumY 20 kN, limit 10 + 2 x 80 / 3 kN with --q0 80e3.
  const auto csv = test_file("steady_forces.csv", forces_csv(400, 70000));
  const auto json = test_path("steady_safety.json");
  const auto r = run_flexrail("analyze safety " + csv + " --q0 80e3 --json " + json);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = read_json(json);
  bool seen = false;
  for (const auto& c : j["checks"])
    if (c["name"] == "ws1.L.YQ_2m") {
      seen = true;
      EXPECT_NEAR(c["value"].get<double>(), 1.0 / 3.0, 1e-9);
      EXPECT_NEAR(c["margin"].get<double>(), 0.8 - 1.0 / 3.0, 1e-9);
    } else if (c["name"] == "ws1.SumY_2m") {
      EXPECT_NEAR(c["limit"].get<double>(), 10e3 + 2 * 80e3 / 3, 1e-6);
    }
  EXPECT_TRUE(seen);
  EXPECT_EQ(j["processing"]["percentile_method"], "linear");
}

TEST(AnalyzeCli, SafetyErrors) {
  const auto csv = test_file("short_forces.csv", forces_csv(16, 70000));
  const auto r = run_flexrail("analyze safety " + csv);
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.output,
            "flexrail: error: sliding mean: window 2 m is longer than the series (1.5 m)\n");
  const auto r2 = run_flexrail("analyze safety " + test_file("f.csv", forces_csv(400, 70000)) +
                               " --flange-angle-deg 70");
  EXPECT_EQ(r2.code, 1);
  EXPECT_EQ(r2.output, "flexrail: error: Nadal limit needs both --flange-angle-deg and --mu\n");
}
