// bench_fem_modes [step_deg] [fmax_hz]: the shipped wheelset meshed at step_deg (default 2, the
// reference mesh), free-free modes up to fmax (default 2500 Hz) by flexrail, then ccx
// *FREQUENCY on the same mesh with the same mode count (C3D8I/C3D6). Prints wall time and peak
// resident memory of each, and the ratios (goal: flexrail ≤ 0.5 × ccx time, ≤ 4 GB).
#include <fmt/format.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "common/paths.hpp"
#include "solver/fem/modal_analysis.hpp"
#include "solver/fem/wheelset_mesh.hpp"
#include "tests/fem_solve/ccx_reference.hpp"

namespace {
double cpu_seconds(const rusage& r) {
  return static_cast<double>(r.ru_utime.tv_sec + r.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(r.ru_utime.tv_usec + r.ru_stime.tv_usec);
}
}  // namespace

int main(int argc, char** argv) {
  using namespace flexrail::fem;
  const double step = argc > 1 ? std::atof(argv[1]) : 2.0;
  const double fmax = argc > 2 ? std::atof(argv[2]) : 2500.0;
  auto g = read_wheelset(flexrail::data_path("wheelsets/passenger-920-s1002.yaml"));
  g.mesh.step_deg = step;
  const auto wm = generate_wheelset_mesh(g);
  fmt::print("mesh: step {}°, {} nodes, {} elements\n", step, wm.mesh.node_count(),
             wm.mesh.element_count());
  ModalOptions o;
  o.free_free = true;
  o.max_frequency = fmax;
  const auto t0 = std::chrono::steady_clock::now();
  const auto ours = run_modal_analysis(wm.mesh, g.material, wm.layout, o);
  const double t_ours =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rusage self{};
  getrusage(RUSAGE_SELF, &self);
  const int modes = static_cast<int>(ours.table.size());
  const double cpu_ours = cpu_seconds(self);
  fmt::print("flexrail: {} modes (incl. 6 rigid) to {} Hz in {:.1f} s wall, {:.1f} s CPU, peak {:.2f} GB\n",
             modes, fmax, t_ours, cpu_ours, self.ru_maxrss / 1048576.0);
  std::fflush(stdout);
  const auto dir = (std::filesystem::temp_directory_path() / "flexrail_bench_fem").string();
  const auto t1 = std::chrono::steady_clock::now();
  const auto ref = flexrail::fem::testing::ccx_frequencies(wm.mesh, g.material, modes, dir);
  const double t_ccx = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  rusage child{};
  getrusage(RUSAGE_CHILDREN, &child);
  if (static_cast<int>(ref.size()) < modes) {
    fmt::print("ccx failed (see {}/ccx.log)\n", dir);
    return 1;
  }
  double worst = 0;
  for (int k = 6; k < modes; ++k) {
    worst = std::max(worst, std::abs(ours.table[k].frequency_hz / ref[k] - 1));
    fmt::print("  mode {:2d}  flexrail {:8.2f} Hz  ccx {:8.2f} Hz  {:+.3f}%  {}\n", k + 1,
               ours.table[k].frequency_hz, ref[k], 100 * (ours.table[k].frequency_hz / ref[k] - 1),
               ours.table[k].classification);
  }
  const double cpu_ccx = cpu_seconds(child);
  fmt::print("ccx:      {} modes in {:.1f} s wall, {:.1f} s CPU, peak {:.2f} GB\n", modes, t_ccx,
             cpu_ccx, child.ru_maxrss / 1048576.0);
  // On a shared machine the wall-time ratio moves with the other jobs' load; the CPU-time
  // ratio (user + system, both programs may use threads) is the steadier one.
  fmt::print(
      "ratio flexrail/ccx: wall time {:.2f}, CPU time {:.2f}, peak memory {:.2f}; worst "
      "frequency difference {:.3f}%\n",
      t_ours / t_ccx, cpu_ours / cpu_ccx, static_cast<double>(self.ru_maxrss) / child.ru_maxrss,
      100 * worst);
  return 0;
}
