// bench_rig [RIG.yaml] [seconds] [approaches] [nolane]: the rig file (default
// data/rigs/curve-r300-erri-high.yaml: 80 km/h, R 300 m, ERRI B176 high, modes to 2.5 kHz on the
// 15° mesh) run for the given simulated time (default 10 s) once per approach in one process —
// rigid wheelset, Lagrange, Euler, or the comma-separated subset given — on one core, printing
// wall seconds per simulated second, integrator steps, right-hand sides (of them, those spent on
// difference-quotient Jacobians), Jacobians, Newton-matrix factorizations, failed error tests
// and failed Newton iterations, the ratios to the rigid wheelset, and process CPU seconds per
// simulated second (the wall time includes waiting for a core). The reduced model is built
// (or read from the cache) first and not timed. `nolane` evaluates the difference-quotient
// Jacobians a column per right-hand side instead of kDefaultLanes columns per lane call (the
// same Jacobian; for comparison). With FLEXRAIL_BENCH_DUMP=PREFIX set, every output sample of
// every signal (and the modal coordinates every 10th sample) is written to PREFIX-APPROACH.csv
// with 17 significant digits, to compare two builds' histories.
#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <sstream>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/paths.hpp"
#include "solver/vehicle/wheelset_rig.hpp"

int main(int argc, char** argv) {
  using namespace flexrail;
  using namespace flexrail::vehicle;
  try {
    const std::string file = argc > 1 ? argv[1] : data_path("rigs/curve-r300-erri-high.yaml");
    const double seconds = argc > 2 ? std::stod(argv[2]) : 10.0;
    std::vector<Approach> approaches;
    {
      std::istringstream list(argc > 3 ? argv[3] : "rigid,lagrange,euler");
      for (std::string name; std::getline(list, name, ',');) {
        if (name == "rigid")
          approaches.push_back(Approach::Rigid);
        else if (name == "lagrange")
          approaches.push_back(Approach::Lagrange);
        else if (name == "euler")
          approaches.push_back(Approach::Euler);
        else
          fail("bench_rig: unknown approach '{}' (rigid, lagrange, euler)", name);
      }
    }
    const bool lane_jacobian = !(argc > 4 && std::string(argv[4]) == "nolane");
    fmt::print("rig {} for {} s simulated{}\n", file, seconds,
               lane_jacobian ? "" : " (Jacobian columns one per right-hand side)");
    fmt::print("{:<9} {:>5} {:>9} {:>10} {:>9} {:>6} {:>7} {:>6} {:>6} {:>9} {:>9} {:>9} {:>8}\n",
               "approach", "modes", "steps", "rhs", "rhs(jac)", "jacs", "setups", "errf", "nlsf",
               "wall s", "wall/sim", "vs rigid", "cpu/sim");
    double rigid_rate = 0;
    for (Approach a : approaches) {
      RigSpec spec = read_rig_yaml(file);
      spec.wheelset.approach = a;
      spec.ode.lane_jacobian = lane_jacobian;
      if (a == Approach::Rigid) spec.rings.clear(), spec.sensors.clear();
      const auto model = build_rig_model(spec);
      RigCaseOverrides o;
      o.duration = seconds;
      const RigCase rc = make_rig_case(*model, o);
      const std::clock_t cpu0 = std::clock();
      const char* dump = std::getenv("FLEXRAIL_BENCH_DUMP");
      const RigResult r = run_rig(*model, rc, dump ? 10 : 0);
      // Process CPU time as well: on a shared machine the wall time includes waiting for a core.
      const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
      const double rate = r.wall_seconds / seconds;
      if (a == Approach::Rigid) rigid_rate = rate;
      const std::string vs = rigid_rate > 0 ? fmt::format("{:.1f}x", rate / rigid_rate) : "-";
      fmt::print(
          "{:<9} {:>5} {:>9} {:>10} {:>9} {:>6} {:>7} {:>6} {:>6} {:>9.2f} {:>9.3f} {:>9} "
          "{:>8.3f}\n",
          approach_name(a), model->nm(), r.stats.steps, r.stats.rhs_evals,
          r.stats.jacobian_rhs_evals, r.stats.jacobian_evals, r.stats.linear_setups,
          r.stats.error_test_failures, r.stats.nonlinear_failures, r.wall_seconds, rate, vs,
          cpu / seconds);
      std::fflush(stdout);
      if (dump) {
        const std::string path = fmt::format("{}-{}.csv", dump, approach_name(a));
        std::FILE* f = std::fopen(path.c_str(), "w");
        if (!f) fail("bench_rig: cannot write {}", path);
        for (const auto& s : r.signals)
          for (std::size_t i = 0; i < s.values.size(); ++i)
            fmt::print(f, "{},{:.17g},{:.17g}\n", s.id, r.time[i], s.values[i]);
        for (std::size_t i = 0; i < r.modal.size(); ++i)
          for (Eigen::Index k = 0; k < r.modal[i].size(); ++k)
            fmt::print(f, "q{},{:.17g},{:.17g}\n", k, r.modal_time[i], r.modal[i](k));
        std::fclose(f);
      }
    }
    fmt::print("goal: flexible wall/sim below 1 (faster than real time on one core)\n");
  } catch (const Error& e) {
    fmt::print(stderr, "bench_rig: {}\n", e.what());
    return 1;
  }
  return 0;
}
