#include "analysis/safety.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/csv_table.hpp"
#include "analysis/sliding_mean.hpp"
#include "common/error.hpp"

namespace flexrail::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double sample_rate(const std::vector<double>& t) {
  if (t.size() < 2) fail("running safety: a record needs at least 2 samples, got {}", t.size());
  const double dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  if (!(dt > 0)) fail("running safety: time must increase (t = {} s to {} s)", t.front(), t.back());
  for (std::size_t i = 1; i < t.size(); ++i)
    if (std::fabs((t[i] - t[i - 1]) - dt) > 1e-3 * dt)
      fail(
          "running safety: time step must be uniform (filtering needs it): step {} at sample {} "
          "differs from the mean step {} s",
          t[i] - t[i - 1], i, dt);
  return 1.0 / dt;
}

struct Processed {
  std::string name;
  std::vector<double> values;
};

std::vector<double> divide(const std::vector<double>& y, const std::vector<double>& q,
                           const std::vector<double>& t, const std::string& wheel) {
  std::vector<double> r(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (!(q[i] > 0))
      fail(
          "running safety: wheel {} has Q = {} N at t = {} s (sample {}): Y/Q is undefined for an "
          "unloaded wheel",
          wheel, q[i], t[i], i);
    r[i] = y[i] / q[i];
  }
  return r;
}

}  // namespace

double nadal_limit(double flange_angle_rad, double mu) {
  if (!(flange_angle_rad > 0 && flange_angle_rad < 1.5707963267948966))
    fail("Nadal limit: flange angle must lie in (0, 90) degrees, got {} rad", flange_angle_rad);
  if (!(mu >= 0) || !std::isfinite(mu))
    fail("Nadal limit: friction coefficient must be >= 0, got {}", mu);
  const double t = std::tan(flange_angle_rad);
  return (t - mu) / (1.0 + mu * t);
}

double sum_y_limit(double alpha, double q0) {
  if (!(alpha > 0)) fail("SumY limit: alpha must be positive, got {}", alpha);
  if (!(q0 > 0)) fail("SumY limit: static wheel force must be positive, got {} N", q0);
  return alpha * (10e3 + 2.0 * q0 / 3.0);
}

ForceRecord read_force_csv(const std::string& path) {
  const auto table = read_csv_table(path);
  ForceRecord r;
  r.time = table.column("t");
  r.distance = table.column("s");
  for (int k = 1;; ++k) {
    const std::string p = std::to_string(k);
    const bool any = table.has("Y" + p + "L") || table.has("Q" + p + "L") ||
                     table.has("Y" + p + "R") || table.has("Q" + p + "R");
    if (!any) break;
    WheelsetForces w;
    w.y_left = table.column("Y" + p + "L");
    w.q_left = table.column("Q" + p + "L");
    w.y_right = table.column("Y" + p + "R");
    w.q_right = table.column("Q" + p + "R");
    r.wheelsets.push_back(std::move(w));
  }
  if (r.wheelsets.empty())
    fail("{}: no wheel forces (expected columns Y1L, Q1L, Y1R, Q1R, ...)", path);
  return r;
}

std::vector<std::pair<std::string, std::vector<double>>> processed_safety_signals(
    const ForceRecord& rec, const SafetyProcessing& p) {
  const double fs = sample_rate(rec.time);
  const auto lowpass = [&](const std::vector<double>& x) {
    return zero_phase_lowpass(x, fs, p.cutoff_hz, p.filter_order, p.cutoff_mode);
  };
  const auto window = [&](const std::vector<double>& x) {
    return sliding_mean(rec.distance, x, p.window_m, p.step_m).mean;
  };
  std::vector<std::pair<std::string, std::vector<double>>> out;
  for (std::size_t k = 0; k < rec.wheelsets.size(); ++k) {
    const auto& w = rec.wheelsets[k];
    const std::string ws = "ws" + std::to_string(k + 1);
    for (const auto* v : {&w.y_left, &w.q_left, &w.y_right, &w.q_right})
      if (v->size() != rec.time.size())
        fail("running safety: {} has {} force samples for {} times", ws, v->size(),
             rec.time.size());
    const auto yl = lowpass(w.y_left), ql = lowpass(w.q_left);
    const auto yr = lowpass(w.y_right), qr = lowpass(w.q_right);
    std::vector<double> sum(yl.size());
    for (std::size_t i = 0; i < sum.size(); ++i) sum[i] = yl[i] + yr[i];
    out.emplace_back(ws + ".SumY_2m", window(sum));
    out.emplace_back(ws + ".L.YQ_2m", window(divide(yl, ql, rec.time, ws + ".L")));
    out.emplace_back(ws + ".R.YQ_2m", window(divide(yr, qr, rec.time, ws + ".R")));
    out.emplace_back(ws + ".L.Q", ql);
    out.emplace_back(ws + ".R.Q", qr);
    out.emplace_back(ws + ".L.Y", yl);
    out.emplace_back(ws + ".R.Y", yr);
  }
  return out;
}

SafetyResult assess_running_safety(const ForceRecord& rec, const SafetyLimits& lim,
                                   const SafetyProcessing& p) {
  SafetyResult res;
  res.sample_rate_hz = sample_rate(rec.time);
  if (rec.distance.size() != rec.time.size())
    fail("running safety: {} distances for {} times", rec.distance.size(), rec.time.size());
  if (rec.wheelsets.empty()) fail("running safety: no wheelsets in the record");
  const auto signals = processed_safety_signals(rec, p);

  if (lim.static_wheel_force) {
    res.static_wheel_force = *lim.static_wheel_force;
  } else {
    // Mean of (QL + QR) / 2 over all wheelsets and samples: the static wheel force when the
    // record's load transfers average out. Reported as estimated.
    double sum = 0.0;
    std::size_t n = 0;
    for (const auto& w : rec.wheelsets)
      for (std::size_t i = 0; i < w.q_left.size(); ++i, ++n)
        sum += 0.5 * (w.q_left[i] + w.q_right[i]);
    res.static_wheel_force = sum / static_cast<double>(n);
    res.static_wheel_force_estimated = true;
  }
  const double q0 = res.static_wheel_force;
  const double sumy_lim = sum_y_limit(lim.alpha, q0);
  const double q_lim = std::min(lim.q_offset + q0, lim.q_cap);

  const double qs[] = {0.0015, 0.5, 0.9985};
  for (const auto& [name, values] : signals) {
    const auto f = quantiles(values, qs, p.method);
    SafetyCheck c;
    c.name = name;
    c.f1 = f[0];
    c.f0 = f[1];
    c.f2 = f[2];
    const bool is_q = name.size() >= 2 && name.compare(name.size() - 2, 2, ".Q") == 0;
    const bool is_y = name.size() >= 2 && name.compare(name.size() - 2, 2, ".Y") == 0;
    if (name.find("SumY_2m") != std::string::npos) {
      c.value = std::max(std::fabs(c.f1), std::fabs(c.f2));
      c.f0 = kNaN;
      c.limit = sumy_lim;
      c.limit_source = "alpha (10 kN + 2 Q0 / 3), alpha = " + std::to_string(lim.alpha);
    } else if (name.find("YQ_2m") != std::string::npos) {
      c.value = std::max(std::fabs(c.f1), std::fabs(c.f2));
      c.f0 = kNaN;
      c.limit = lim.yq;
      c.limit_source = lim.yq_source;
    } else if (is_q) {
      // Two checks from one signal: the 99.85 % maximum and the 50 % quasi-static value.
      SafetyCheck qst = c;
      qst.name = name + "qst";
      qst.f1 = qst.f2 = kNaN;
      qst.value = c.f0;
      qst.limit = lim.qqst;
      qst.limit_source = "EN 14363 Q_qst,lim";
      c.f1 = c.f0 = kNaN;
      c.value = c.f2;
      c.limit = q_lim;
      c.limit_source = "90 kN + Q0, capped (UIC 518 / EN 14363 Q_lim)";
      c.margin = c.limit - c.value;
      c.utilisation = c.value / c.limit;
      res.checks.push_back(c);
      qst.margin = qst.limit - qst.value;
      qst.utilisation = qst.value / qst.limit;
      res.checks.push_back(qst);
      continue;
    } else if (is_y) {
      c.name = name + "qst";
      c.f1 = c.f2 = kNaN;
      c.value = std::fabs(c.f0);
      c.limit = lim.yqst;
      c.limit_source = "EN 14363 Y_qst,lim";
    }
    c.margin = c.limit - c.value;
    c.utilisation = c.value / c.limit;
    res.checks.push_back(c);
  }
  return res;
}

nlohmann::json SafetyResult::to_json() const {
  const auto num = [](double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
  };
  nlohmann::json j;
  j["static_wheel_force_N"] = static_wheel_force;
  j["static_wheel_force_estimated"] = static_wheel_force_estimated;
  j["sample_rate_Hz"] = sample_rate_hz;
  j["worst_utilisation"] = worst_utilisation();
  j["checks"] = nlohmann::json::array();
  for (const auto& c : checks)
    j["checks"].push_back({{"name", c.name},
                           {"F1_0.15", num(c.f1)},
                           {"F0_50", num(c.f0)},
                           {"F2_99.85", num(c.f2)},
                           {"value", c.value},
                           {"limit", c.limit},
                           {"margin", c.margin},
                           {"utilisation", c.utilisation},
                           {"limit_source", c.limit_source}});
  return j;
}

MetricValues SafetyResult::metrics() const {
  MetricValues m;
  for (const auto& c : checks) {
    m[c.name + ".value"] = c.value;
    m[c.name + ".margin"] = c.margin;
    m[c.name + ".utilisation"] = c.utilisation;
  }
  return m;
}

double SafetyResult::worst_utilisation() const {
  double w = 0.0;
  for (const auto& c : checks) w = std::max(w, c.utilisation);
  return w;
}

}  // namespace flexrail::analysis
