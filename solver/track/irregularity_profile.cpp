#include "solver/track/irregularity_profile.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "common/error.hpp"
#include "common/csv_table.hpp"

namespace flexrail::track {

RailDeviations to_rails(const ComponentValues& v) {
  const double level = v[0], align = v[1], cross = v[2], gauge = v[3];
  return {align + 0.5 * gauge, level + 0.5 * cross, align - 0.5 * gauge, level - 0.5 * cross};
}

ComponentValues from_rails(const RailDeviations& r) {
  return {0.5 * (r.left_vertical + r.right_vertical), 0.5 * (r.left_lateral + r.right_lateral),
          r.left_vertical - r.right_vertical, r.left_lateral - r.right_lateral};
}

IrregularityProfile::IrregularityProfile(std::vector<double> s,
                                         std::array<std::vector<double>, kComponentCount> v,
                                         const std::string& origin)
    : s_(std::move(s)), v_(std::move(v)) {
  if (s_.size() < 2) fail("{}: needs at least 2 samples, has {}", origin, s_.size());
  for (Component c : kAllComponents)
    if (series(c).size() != s_.size())
      fail("{}: {} has {} values for {} distances", origin, component_name(c), series(c).size(),
           s_.size());
  for (std::size_t i = 1; i < s_.size(); ++i)
    if (!(s_[i] > s_[i - 1]))
      fail("{}: distance is not increasing at sample {} (s = {} after {})", origin, i, s_[i],
           s_[i - 1]);
  const double h = (s_.back() - s_.front()) / static_cast<double>(s_.size() - 1);
  bool uniform = true;
  for (std::size_t i = 0; i < s_.size() && uniform; ++i)
    uniform = std::abs(s_[i] - (s_.front() + static_cast<double>(i) * h)) <= 1e-9 * h;
  step_ = uniform ? h : 0.0;
}

ComponentValues IrregularityProfile::at(double s) const {
  if (!(s >= start() && s <= end()))
    fail("irregularity requested at s = {} m, outside the profile's {}–{} m", s, start(), end());
  std::size_t i = 0;
  double t = 0.0;
  kernels::track::locate(view(), s, i, t);
  ComponentValues out{};
  for (int c = 0; c < kComponentCount; ++c) out[c] = v_[c][i] + t * (v_[c][i + 1] - v_[c][i]);
  return out;
}

kernels::track::ProfileView IrregularityProfile::view() const {
  kernels::track::ProfileView p;
  p.s = s_.data();
  p.n = s_.size();
  p.step = step_;
  for (int c = 0; c < kComponentCount; ++c) p.value[c] = v_[c].data();
  return p;
}

IrregularityProfile read_irregularity_csv(const std::string& path) {
  const CsvTable t = read_csv_table(path);
  const auto& s = t.column("s");
  for (std::size_t i = 1; i < s.size(); ++i)
    if (!(s[i] > s[i - 1]))
      fail("{}: line {}: distance s = {} is not greater than the previous {} (line {})", path,
           t.lines[i], s[i], s[i - 1], t.lines[i - 1]);
  if (t.rows() < 2) fail("{}: needs at least 2 rows of data, has {}", path, t.rows());
  std::array<std::vector<double>, kComponentCount> v;
  const bool rails = t.find("left_vertical") >= 0 || t.find("left_lateral") >= 0 ||
                     t.find("right_vertical") >= 0 || t.find("right_lateral") >= 0;
  if (rails) {
    const auto& yl = t.column("left_lateral");
    const auto& zl = t.column("left_vertical");
    const auto& yr = t.column("right_lateral");
    const auto& zr = t.column("right_vertical");
    for (auto& series : v) series.resize(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
      const auto c = from_rails({yl[i], zl[i], yr[i], zr[i]});
      for (int k = 0; k < kComponentCount; ++k) v[k][i] = c[k];
    }
  } else {
    for (Component c : kAllComponents)
      v[static_cast<int>(c)] = t.column(std::string(component_name(c)));
  }
  for (const auto& series : v)
    for (std::size_t i = 0; i < series.size(); ++i)
      if (!std::isfinite(series[i])) fail("{}: line {}: value is not finite", path, t.lines[i]);
  return IrregularityProfile(s, std::move(v), path);
}

void write_irregularity_csv(const IrregularityProfile& p, const std::string& path,
                            IrregularityFormat format) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "w"), &std::fclose);
  if (!f) fail("{}: cannot open for writing", path);
  const bool rails = format == IrregularityFormat::Rails;
  fmt::print(f.get(), "# flexrail track irregularities, lengths in m\n{}\n",
             rails ? "s,left_lateral,left_vertical,right_lateral,right_vertical"
                   : "s,vertical_level,alignment,cross_level,gauge");
  for (std::size_t i = 0; i < p.size(); ++i) {
    ComponentValues c;
    for (int k = 0; k < kComponentCount; ++k) c[k] = p.series(static_cast<Component>(k))[i];
    if (rails) {
      const auto r = to_rails(c);
      // fmt writes the shortest text that reads back bit for bit.
      fmt::print(f.get(), "{},{},{},{},{}\n", p.s()[i], r.left_lateral, r.left_vertical,
                 r.right_lateral, r.right_vertical);
    } else {
      fmt::print(f.get(), "{},{},{},{},{}\n", p.s()[i], c[0], c[1], c[2], c[3]);
    }
  }
  if (std::ferror(f.get())) fail("{}: write failed", path);
}

}  // namespace flexrail::track
