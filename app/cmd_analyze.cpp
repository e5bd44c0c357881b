// `flexrail analyze rainflow | safety`: post-processing of time series from any source
// (docs/analysis.md). Parses options, calls analysis/, prints; no processing here.
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "common/csv_table.hpp"
#include "analysis/plots.hpp"
#include "analysis/rainflow_report.hpp"
#include "analysis/safety.hpp"
#include "app/commands.hpp"
#include "common/error.hpp"

namespace flexrail::app {
namespace {

namespace fa = flexrail::analysis;

void write_json(const std::string& path, const nlohmann::json& j) {
  std::ofstream out(path);
  if (!out) fail("cannot write {}", path);
  out << j.dump(1) << "\n";
}

struct RainflowArgs {
  std::string csv, column, sn, sn_file, json, cycles_csv, plot,
      method = "astm", residue = "half_cycles", mean_stress = "none";
  bool interior_only = false;
  double scale = 1.0, distance = 0.0, ultimate = 0.0, yield = 0.0, sf = 0.0, walker = 0.5,
         reference_cycles = 2e6;
  std::size_t range_bins = 32, mean_bins = 16;
};

void run_rainflow(const RainflowArgs& a) {
  const auto table = read_csv_table(a.csv);
  const auto& series = table.column(a.column);
  fa::RainflowReportOptions o;
  if (a.method == "astm")
    o.rainflow.method = fa::RainflowMethod::astm;
  else if (a.method == "four_point")
    o.rainflow.method = fa::RainflowMethod::four_point;
  else
    fail("--method: expected astm or four_point, got '{}'", a.method);
  if (a.residue == "half_cycles")
    o.rainflow.residue = fa::Residue::half_cycles;
  else if (a.residue == "repeat")
    o.rainflow.residue = fa::Residue::repeat;
  else
    fail("--residue: expected half_cycles or repeat, got '{}'", a.residue);
  o.rainflow.end_points = a.interior_only ? fa::EndPoints::interior_only : fa::EndPoints::reversals;
  o.scale = a.scale;
  o.range_bins = a.range_bins;
  o.mean_bins = a.mean_bins;
  o.reference_cycles = a.reference_cycles;
  if (!a.sn.empty()) {
    auto lib = fa::SNCurveLibrary::shipped();
    if (!a.sn_file.empty()) lib.merge(fa::SNCurveLibrary::load(a.sn_file));
    o.curve = lib.get(a.sn);
  } else if (!a.sn_file.empty()) {
    fail("--sn-file given without --sn CURVE");
  }
  o.correction.kind = fa::mean_stress_kind(a.mean_stress);
  o.correction.ultimate_strength = a.ultimate;
  o.correction.yield_strength = a.yield;
  o.correction.fatigue_strength_coefficient = a.sf;
  o.correction.walker_exponent = a.walker;
  if (a.distance > 0)
    o.distance_m = a.distance;
  else if (table.has("s") && table.rows() >= 2)
    o.distance_m = table.column("s").back() - table.column("s").front();

  const auto report = fa::rainflow_report(series, o);
  const auto j = report.to_json(o);
  fmt::print("{}: column '{}', {} points, {} cycles ({})\n", a.csv, a.column, series.size(),
             j["cycle_count"].get<double>(), j["method"].get<std::string>());
  if (report.damage) {
    fmt::print("S-N curve {}: Miner damage {:.6g}, equivalent range {:.6g} at {:.3g} cycles\n",
               a.sn, *report.damage, *report.equivalent_range, o.reference_cycles);
    if (report.damage_per_km)
      fmt::print("distance {:.6g} m: damage per km {:.6g}\n", *o.distance_m, *report.damage_per_km);
  }
  if (!a.json.empty()) write_json(a.json, j);
  if (!a.cycles_csv.empty()) {
    std::ofstream out(a.cycles_csv);
    if (!out) fail("cannot write {}", a.cycles_csv);
    out << "from,to,range,mean,count\n";
    for (const auto& c : report.cycles)
      out << fmt::format("{},{},{},{},{}\n", c.from, c.to, c.range(), c.mean(), c.count);
  }
  if (!a.plot.empty()) {
    const auto& m = report.matrix;
    std::vector<double> edges;
    for (std::size_t i = 0; i <= m.range_bins(); ++i)
      edges.push_back(m.range_max() * static_cast<double>(i) / static_cast<double>(m.range_bins()));
    fa::plot_histogram(a.plot, fmt::format("Rainflow ranges of {} ({})", a.column, a.csv), "range",
                       edges, m.range_histogram(), true);
  }
}

struct SafetyArgs {
  std::string csv, json, plot, method = "linear", cutoff_mode = "as_designed";
  double q0 = 0.0, alpha = 1.0, yq_limit = 0.0, flange_angle_deg = 0.0, mu = -1.0, q_cap = 200e3,
         q_offset = 90e3, qqst = 145e3, yqst = 60e3, cutoff = 20.0, window = 2.0, step = 0.5;
  int order = 4;
};

void run_safety(const SafetyArgs& a) {
  const auto rec = fa::read_force_csv(a.csv);
  fa::SafetyLimits lim;
  if (a.q0 > 0) lim.static_wheel_force = a.q0;
  lim.alpha = a.alpha;
  lim.q_cap = a.q_cap;
  lim.q_offset = a.q_offset;
  lim.qqst = a.qqst;
  lim.yqst = a.yqst;
  if (a.flange_angle_deg > 0 || a.mu >= 0) {
    if (!(a.flange_angle_deg > 0) || !(a.mu >= 0))
      fail("Nadal limit needs both --flange-angle-deg and --mu");
    if (a.yq_limit > 0) fail("give either --yq-limit or --flange-angle-deg/--mu, not both");
    lim.yq = fa::nadal_limit(a.flange_angle_deg * std::numbers::pi / 180.0, a.mu);
    lim.yq_source = fmt::format("Nadal, flange angle {} deg, mu {}", a.flange_angle_deg, a.mu);
  } else if (a.yq_limit > 0) {
    lim.yq = a.yq_limit;
    lim.yq_source = "user (--yq-limit)";
  }
  fa::SafetyProcessing p;
  p.cutoff_hz = a.cutoff;
  p.filter_order = a.order;
  if (a.cutoff_mode == "corrected")
    p.cutoff_mode = fa::ZeroPhaseCutoff::corrected;
  else if (a.cutoff_mode != "as_designed")
    fail("--cutoff-mode: expected as_designed or corrected, got '{}'", a.cutoff_mode);
  p.window_m = a.window;
  p.step_m = a.step;
  p.method = fa::quantile_method(a.method);

  const auto r = fa::assess_running_safety(rec, lim, p);
  fmt::print("{}: {} wheelsets, {} samples at {:.6g} Hz; Q0 = {:.6g} N{}\n", a.csv,
             rec.wheelsets.size(), rec.time.size(), r.sample_rate_hz, r.static_wheel_force,
             r.static_wheel_force_estimated ? " (estimated: mean of (QL+QR)/2; give --q0)" : "");
  fmt::print("{:<16} {:>12} {:>12} {:>12} {:>7}\n", "check", "value", "limit", "margin", "use");
  for (const auto& c : r.checks)
    fmt::print("{:<16} {:>12.5g} {:>12.5g} {:>12.5g} {:>6.1f}%\n", c.name, c.value, c.limit,
               c.margin, 100.0 * c.utilisation);
  auto j = r.to_json();
  j["processing"] = {
      {"cutoff_Hz", p.cutoff_hz},     {"filter_order", p.filter_order},
      {"cutoff_mode", a.cutoff_mode}, {"window_m", p.window_m},
      {"step_m", p.step_m},           {"percentile_method", fa::to_string(p.method)}};
  if (!a.json.empty()) write_json(a.json, j);
  if (!a.plot.empty()) {
    std::vector<fa::ExceedanceCurve> curves;
    for (const auto& [name, values] : fa::processed_safety_signals(rec, p))
      if (name.find("YQ_2m") != std::string::npos) {
        std::vector<double> mag(values.size());
        for (std::size_t i = 0; i < values.size(); ++i) mag[i] = std::fabs(values[i]);
        curves.push_back(fa::exceedance_curve(name, mag));
      }
    fa::plot_exceedance(a.plot, fmt::format("|Y/Q|_2m exceedance ({})", a.csv), "|Y/Q|_2m", curves,
                        {{"(Y/Q)lim", lim.yq}});
  }
}

}  // namespace

void add_analyze_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("analyze", "Post-process time series: rainflow, running safety");
  cmd->require_subcommand(1);

  auto ra = std::make_shared<RainflowArgs>();
  auto* rf = cmd->add_subcommand("rainflow",
                                 "Rainflow cycles, histogram and fatigue damage of a CSV column");
  rf->add_option("series", ra->csv, "CSV file with a header row")->required();
  rf->add_option("--column", ra->column, "Column to count (stress in Pa for damage)")->required();
  rf->add_option("--sn", ra->sn, "S-N curve name (data/fatigue/sn_curves.json or --sn-file)");
  rf->add_option("--sn-file", ra->sn_file,
                 "JSON file of S-N curves adding to / replacing shipped ones");
  rf->add_option("--method", ra->method, "astm (E1049 5.4.4) or four_point")->capture_default_str();
  rf->add_option("--residue", ra->residue, "four-point residue: half_cycles or repeat")
      ->capture_default_str();
  rf->add_flag("--interior-only", ra->interior_only,
               "Do not count the first and last points as reversals");
  rf->add_option("--scale", ra->scale, "Factor applied to the column (e.g. 1e6 for MPa)")
      ->capture_default_str();
  rf->add_option("--distance", ra->distance,
                 "Distance covered [m] for damage per km (default: from column s)");
  rf->add_option("--mean-stress", ra->mean_stress,
                 "none, goodman, gerber, soderberg, morrow, swt, walker")
      ->capture_default_str();
  rf->add_option("--ultimate", ra->ultimate, "Ultimate strength [Pa] (goodman, gerber)");
  rf->add_option("--yield", ra->yield, "Yield strength [Pa] (soderberg)");
  rf->add_option("--fatigue-coefficient", ra->sf, "Fatigue strength coefficient [Pa] (morrow)");
  rf->add_option("--walker-exponent", ra->walker, "Walker exponent")->capture_default_str();
  rf->add_option("--reference-cycles", ra->reference_cycles, "Cycles of the equivalent range")
      ->capture_default_str();
  rf->add_option("--range-bins", ra->range_bins, "Range bins of the matrix")->capture_default_str();
  rf->add_option("--mean-bins", ra->mean_bins, "Mean bins of the matrix")->capture_default_str();
  rf->add_option("--json", ra->json, "Write cycles, histogram and damage as JSON");
  rf->add_option("-o,--output", ra->cycles_csv,
                 "Write the cycles as CSV (from,to,range,mean,count)");
  rf->add_option("--plot", ra->plot, "Write a PNG histogram of the ranges");
  rf->callback([ra] { run_rainflow(*ra); });

  auto sa = std::make_shared<SafetyArgs>();
  auto* sf = cmd->add_subcommand("safety", "Running safety (EN 14363) from wheel forces in a CSV");
  sf->add_option("forces", sa->csv, "CSV with t, s, Y1L, Q1L, Y1R, Q1R, ... (s, m, N)")->required();
  sf->add_option("--q0", sa->q0, "Static wheel force Q0 [N] (default: estimated from the record)");
  sf->add_option("--alpha", sa->alpha, "SumY limit factor (1 passenger, 0.85 freight)")
      ->capture_default_str();
  sf->add_option("--yq-limit", sa->yq_limit, "Y/Q limit (default 0.8, EN 14363)");
  sf->add_option("--flange-angle-deg", sa->flange_angle_deg,
                 "Flange angle for Nadal's Y/Q limit [deg]");
  sf->add_option("--mu", sa->mu, "Friction coefficient for Nadal's Y/Q limit");
  sf->add_option("--q-offset", sa->q_offset, "Q limit = offset + Q0 [N]")->capture_default_str();
  sf->add_option("--q-cap", sa->q_cap, "Upper bound of the Q limit [N]")->capture_default_str();
  sf->add_option("--qqst-limit", sa->qqst, "Quasi-static Q limit [N]")->capture_default_str();
  sf->add_option("--yqst-limit", sa->yqst, "Quasi-static Y limit [N]")->capture_default_str();
  sf->add_option("--cutoff", sa->cutoff, "Low-pass cut-off [Hz]")->capture_default_str();
  sf->add_option("--order", sa->order, "Butterworth order")->capture_default_str();
  sf->add_option("--cutoff-mode", sa->cutoff_mode,
                 "as_designed (-6 dB at cut-off) or corrected (-3 dB)")
      ->capture_default_str();
  sf->add_option("--window", sa->window, "Sliding-mean window [m]")->capture_default_str();
  sf->add_option("--step", sa->step, "Sliding-mean step [m]")->capture_default_str();
  sf->add_option("--percentile-method", sa->method, "numpy quantile method")->capture_default_str();
  sf->add_option("--json", sa->json, "Write statistics, limits and margins as JSON");
  sf->add_option("--plot", sa->plot, "Write a PNG of the |Y/Q|_2m exceedance curves");
  sf->callback([sa] { run_safety(*sa); });
}

}  // namespace flexrail::app
