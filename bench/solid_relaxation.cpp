// Dynamic relaxation throughput and iterations to tolerance, fixed against adaptive damping, on
// meshes of about 1e4 and 1e5 triangles; and the cost of one insertion check pass (facet
// tractions and criterion over every facet). Prints a Markdown table (docs/performance.md).
//
// Then the same static solve by Newton against adaptive DR ("newton vs DR: <ratio>x").
//
// Usage: hydrofrac-bench-solid [max_triangles] [newton]   (default 1e5; "newton": only
// adaptive DR and Newton, without the fixed-damping rows, which take 15 min at 1e5)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "hydrofrac/solid/dynamic_relaxation.hpp"
#include "hydrofrac/solid/insertion.hpp"
#include "hydrofrac/solid/newton_solver.hpp"

namespace {

using namespace hydrofrac::solid;
using Clock = std::chrono::steady_clock;

// A 2 x 1 plate of about `triangles` triangles, clamped left, pulled and sheared on the right.
std::unique_ptr<SolidModel> plate(int triangles) {
  const int ny = static_cast<int>(std::round(std::sqrt(triangles / 4.0)));
  const int nx = 2 * ny;
  Mesh mesh = structured_rectangle(0, 0, 2, 1, nx, ny);
  Topology probe(mesh);
  auto model = std::make_unique<SolidModel>(std::move(mesh), std::vector<ElasticMaterial>{{5e9, 0.2, 2500}},
                                            std::vector<FractureProperties>{{}}, std::vector<int>(probe.facet_count(), 0));
  for (int n = 0; n < model->mesh().node_count(); ++n) {
    const Vec2& p = model->mesh().nodes[n];
    if (p.x() < 1e-12) model->fix(n, 0), model->fix(n, 1);
    if (p.x() > 2 - 1e-12) model->f_ext[2 * n] = 1e5 / (ny + 1), model->f_ext[2 * n + 1] = -3e4 / (ny + 1);
  }
  return model;
}

struct Run {
  std::uint64_t iterations;
  double seconds, damping;
  bool converged;
};

Run relax(int triangles, Damping mode, double damping, double tolerance, std::uint64_t cap) {
  auto model = plate(triangles);
  RelaxationSettings s;
  s.damping = mode;
  s.damping_per_s = damping;
  s.tolerance = tolerance;
  DynamicRelaxation dr(*model, s);
  const auto start = Clock::now();
  const RelaxationResult r = dr.run_until_converged(cap);
  return {r.iterations, std::chrono::duration<double>(Clock::now() - start).count(), r.damping_per_s, r.converged};
}

}  // namespace

int main(int argc, char** argv) {
  const int max_triangles = argc > 1 ? std::atoi(argv[1]) : 100000;
  const bool newton_only = argc > 2 && std::string(argv[2]) == "newton";
  const double tolerance = 1e-4;
  std::vector<std::pair<int, double>> dr_seconds;  // adaptive DR's time per size, for the Newton rows
  std::printf("| triangles | damping | c [1/s] | iterations to 1e-4 | time [s] | element updates / s |\n");
  std::printf("|---:|---|---:|---:|---:|---:|\n");
  for (int triangles : {10000, 100000}) {
    if (triangles > max_triangles) break;
    const std::uint64_t cap = 2000000;
    const Run adaptive = relax(triangles, Damping::Adaptive, 0, tolerance, cap);
    if (newton_only) {
      const int actual = plate(triangles)->mesh().triangle_count();
      dr_seconds.emplace_back(triangles, adaptive.seconds);
      std::printf("| %d | adaptive (Rayleigh quotient) | %.0f | %llu | %.2f | %.3g |\n", actual, adaptive.damping,
                  static_cast<unsigned long long>(adaptive.iterations), adaptive.seconds,
                  adaptive.iterations * static_cast<double>(actual) / adaptive.seconds);
      continue;
    }
    // The best constant damping is the one adaptive damping settles on (2 omega_min).
    const Run best_fixed = relax(triangles, Damping::Fixed, adaptive.damping, tolerance, cap);
    // The naive estimate converges so slowly that it is capped at 10x the adaptive count.
    const Run naive_fixed = relax(triangles, Damping::Fixed, 0, tolerance, 10 * adaptive.iterations);
    const int actual = plate(triangles)->mesh().triangle_count();
    dr_seconds.emplace_back(triangles, adaptive.seconds);
    for (auto [name, r] : {std::pair{"adaptive (Rayleigh quotient)", adaptive},
                           std::pair{"fixed at adaptive's final c", best_fixed},
                           std::pair{"fixed, estimated at iteration 10", naive_fixed}})
      std::printf("| %d | %s | %.0f | %llu%s | %.2f | %.3g |\n", actual, name, r.damping,
                  static_cast<unsigned long long>(r.iterations), r.converged ? "" : " (cap)", r.seconds,
                  r.iterations * static_cast<double>(actual) / r.seconds);
    std::fflush(stdout);
  }
  // The same static solve by Newton (solid.solver = "newton"), to the same residual: one
  // sparse LDL^T of the linear problem (plus a check step), against adaptive DR above.
  std::printf("\n| triangles | solver | iterations | factorisations | time [s] | residual |\n|---:|---|---:|---:|---:|---:|\n");
  std::vector<std::pair<int, double>> ratios;
  for (auto [triangles, dr_s] : dr_seconds) {
    auto model = plate(triangles);
    const auto start = Clock::now();
    NewtonSolver newton(*model);
    const RelaxationResult r = newton.solve(tolerance);
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    std::printf("| %d | Newton (SimplicialLDLT) | %llu | %llu | %.3f | %.2g |\n", model->mesh().triangle_count(),
                static_cast<unsigned long long>(r.iterations),
                static_cast<unsigned long long>(newton.statistics().factorizations), seconds, r.residual);
    ratios.emplace_back(model->mesh().triangle_count(), dr_s / seconds);
  }
  for (auto [triangles, ratio] : ratios) std::printf("newton vs DR: %.1fx at %d triangles\n", ratio, triangles);
  std::fflush(stdout);

  std::printf("\n| triangles | facets | insertion check pass [ms] | facets / s |\n|---:|---:|---:|---:|\n");
  for (int triangles : {10000, 100000}) {
    if (triangles > max_triangles) break;
    auto model = plate(triangles);
    model->u.setRandom();
    model->u *= 1e-6;
    const int reps = triangles > 50000 ? 5 : 20;
    const auto start = Clock::now();
    std::size_t found = 0;
    for (int r = 0; r < reps; ++r) found += facets_at_strength(*model, 1.0).size();
    const double s = std::chrono::duration<double>(Clock::now() - start).count() / reps;
    std::printf("| %d | %d | %.2f | %.3g |\n", model->mesh().triangle_count(), model->topology().facet_count(), 1e3 * s,
                model->topology().facet_count() / s);
    (void)found;
  }
  return 0;
}
