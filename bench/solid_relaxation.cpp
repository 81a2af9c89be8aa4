// Dynamic relaxation throughput and iterations to tolerance, fixed against adaptive damping, on
// meshes of about 1e4 and 1e5 triangles; and the cost of one insertion check pass (facet
// tractions and criterion over every facet). Prints a Markdown table (docs/performance.md).
//
// Then the same static solve by Newton against adaptive DR ("newton vs DR: <ratio>x"), and
// Newton's two linear solves over load steps of a plate cut through by cohesive elements
// ("krylov vs direct: <ratio>x").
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

// The plate cut through at y = 0.5 by cohesive elements, bottom clamped, top pulled and
// sheared: its points carry a history (largest separation 2e-5 m, past the peak) so that they
// unload along their secants, which depend on both modes: J is not symmetric and changes with
// the state, as on a crack behind its process zone.
std::unique_ptr<SolidModel> cut_plate(int triangles) {
  const int ny = 2 * static_cast<int>(std::round(std::sqrt(triangles / 16.0)));  // even: a grid line at y = 0.5
  const int nx = 2 * ny;
  Mesh mesh = structured_rectangle(0, 0, 2, 1, nx, ny);
  Topology probe(mesh);
  auto model = std::make_unique<SolidModel>(std::move(mesh), std::vector<ElasticMaterial>{{5e9, 0.2, 2500}},
                                            std::vector<FractureProperties>{{}}, std::vector<int>(probe.facet_count(), 0));
  SolidModel& m = *model;
  for (int f = 0; f < m.topology().facet_count(); ++f) {
    const auto& nodes = m.topology().facets()[f].origin_nodes;
    if (std::abs(m.mesh().nodes[nodes[0]].y() - 0.5) < 1e-12 && std::abs(m.mesh().nodes[nodes[1]].y() - 0.5) < 1e-12)
      m.insert_interface(f);
  }
  for (InterfaceElement& ie : m.interfaces())
    for (CohesiveHistory& h : ie.history) h.max_normal_m = h.max_tangential_m = 2e-5;
  for (int n = 0; n < m.mesh().node_count(); ++n) {
    const Vec2& p = m.mesh().nodes[n];
    if (p.y() < 1e-12) m.fix(n, 0), m.fix(n, 1);
    // 20 kPa pull and 10 kPa shear over the 2 m top edge (the unit test's plate): openings far
    // below the history's.
    if (p.y() > 1 - 1e-12) m.f_ext[2 * n] = 2e4 / (nx + 1), m.f_ext[2 * n + 1] = 4e4 / (nx + 1);
  }
  return model;
}

struct SteppedSolve {
  double seconds = 0;
  std::uint64_t iterations = 0, factorizations = 0, products = 0;
  std::vector<Eigen::VectorXd> states;
};

// 20 load steps of +1 %, each to a relative residual of 1e-8, from the first solve's state.
SteppedSolve stepped(int triangles, NewtonSettings::LinearSolve linear) {
  auto model = cut_plate(triangles);
  NewtonSettings settings;
  settings.linear_solve = linear;
  NewtonSolver newton(*model, settings);
  newton.solve(1e-8);  // from rest (the contact kink): not timed
  model->commit();
  SteppedSolve out;
  const NewtonStatistics before = newton.statistics();
  const auto start = Clock::now();
  for (int k = 0; k < 20; ++k) {
    model->f_ext *= 1.01;
    const RelaxationResult r = newton.solve(1e-8);
    if (!r.converged) std::fprintf(stderr, "bench: step %d did not converge (%.3g)\n", k, r.residual);
    model->commit();
    out.states.push_back(model->u);
  }
  out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  const NewtonStatistics& s = newton.statistics();
  out.iterations = s.iterations - before.iterations;
  out.factorizations = s.factorizations + s.pivoted_factorizations - before.factorizations - before.pivoted_factorizations;
  out.products = s.krylov_iterations - before.krylov_iterations;
  return out;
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

  // Newton's linear solves (solid.newton.linear_solve) over 20 load steps of the cut plate.
  std::printf("\n| triangles | linear solve | iterations | factorisations | GMRES products | time [s] | max |u - u_direct| / |u| |\n"
              "|---:|---|---:|---:|---:|---:|---:|\n");
  std::vector<std::pair<int, double>> krylov_ratios;
  for (int triangles : {10000, 100000}) {
    if (triangles > max_triangles) break;
    const int actual = cut_plate(triangles)->mesh().triangle_count();
    const SteppedSolve direct = stepped(triangles, NewtonSettings::LinearSolve::direct);
    const SteppedSolve krylov = stepped(triangles, NewtonSettings::LinearSolve::krylov);
    double difference = 0;
    for (std::size_t k = 0; k < direct.states.size(); ++k)
      difference = std::max(difference, (krylov.states[k] - direct.states[k]).norm() / direct.states[k].norm());
    for (auto [name, r] : {std::pair{"direct", &direct}, std::pair{"krylov", &krylov}}) {
      char diff[32] = "";
      if (r == &krylov) std::snprintf(diff, sizeof diff, "%.1e", difference);
      std::printf("| %d | %s | %llu | %llu | %llu | %.3f | %s |\n", actual, name,
                  static_cast<unsigned long long>(r->iterations), static_cast<unsigned long long>(r->factorizations),
                  static_cast<unsigned long long>(r->products), r->seconds, diff);
    }
    krylov_ratios.emplace_back(actual, direct.seconds / krylov.seconds);
    std::fflush(stdout);
  }
  for (auto [triangles, ratio] : krylov_ratios) std::printf("krylov vs direct: %.1fx at %d triangles\n", ratio, triangles);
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
