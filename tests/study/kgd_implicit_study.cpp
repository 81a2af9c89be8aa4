// kgd_verification (1 mm elements, 0.6 s) coupled implicitly: serial-implicit IQN-ILS with no
// load relaxation, beside the shipped explicit scheme (serial-explicit-relaxed, omega = 0.1),
// the same solid (the gel's real density; n_sc = 16 implicit, as characterised, the shipped 2
// explicit: the same crack, configs/kgd_verification.toml), both against the
// toughness-regime KGD solution at the crack's own volume with the tolerances of
// tests/integration/kgd_verification_test.cpp. Prints iterations per window, run times and the
// two schemes' half-length, opening and crack pressure side by side (docs/coupling.md).
// About 22 min on 2 cores: label `study`.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numeric>

#include "support/h5_reader.hpp"
#include "support/kgd_comparison.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::testing {
namespace {

TEST(KgdImplicitStudy, ImplicitCouplingWithTheRealDensityMatchesTheToughnessSolution) {
  const double h = 0.001;
  const std::string implicit_scene = implicit_kgd_verification_scene(0.6);
  const std::string explicit_scene = replace_all(read_config("kgd_verification.toml"), "end_time_s = 1.5", "end_time_s = 0.6\nfields = false");
  const std::string implicit_file = run_to_result(implicit_scene, "kgd_implicit_study", 3600);
  const std::string explicit_file = run_to_result(explicit_scene, "kgd_explicit_study", 1800);

  const KgdComparison ci = compare_with_toughness_solution(implicit_file, implicit_scene);
  const KgdComparison ce = compare_with_toughness_solution(explicit_file, explicit_scene);
  H5Reader hi(implicit_file), he(explicit_file);
  const auto iterations = hi.column("history/coupler/iterations");
  const double mean_iterations = std::accumulate(iterations.begin(), iterations.end(), 0.0) / iterations.size();
  auto range = [](const std::vector<double>& v) {
    return std::make_pair(*std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end()));
  };
  const auto [li0, li1] = range(ci.length_error);
  const auto [wi0, wi1] = range(ci.opening_error);
  const auto [le0, le1] = range(ce.length_error);
  const auto [we0, we1] = range(ce.opening_error);
  std::printf("[ study    ] implicit: %.2f iterations per window, %.0f s; half-length %+.2f..%+.2f %%, opening %+.2f..%+.2f %%\n",
              mean_iterations, hi.number_attribute("wall_s"), 100 * li0, 100 * li1, 100 * wi0, 100 * wi1);
  std::printf("[ study    ] explicit-relaxed: %.0f s; half-length %+.2f..%+.2f %%, opening %+.2f..%+.2f %%\n",
              he.number_attribute("wall_s"), 100 * le0, 100 * le1, 100 * we0, 100 * we1);
  for (const char* c : {"solid/crack_span_m", "solid/wellbore_opening_m", "solid/crack_pressure_pa", "fluid/mean_pressure_pa"}) {
    const auto a = hi.column(std::string("history/") + c), b = he.column(std::string("history/") + c);
    std::printf("[ study    ] %s at the end: implicit %.6g, explicit %.6g (%+.2f %%)\n", c, a.back(), b.back(),
                100 * (a.back() / b.back() - 1));
  }
  ASSERT_GE(ci.time_s.size(), 20u) << "compared windows";
  // The bounds of the shipped scene plus the clamped edge's share of this variant's 1 m square
  // (support/kgd_comparison.hpp). Measured (2026-12-22, at the solid's volume): mean pressure
  // +2.9..+4.3 % of the vertex against an upper bound of 4.7..4.9 % (without the edge's share,
  // 4.16 %: exceeded at 0.54 s); opening -0.4..-0.2 %. The 1 m square's pressure is ~2 points
  // above the 4 m square's, more than the (l / W)^2 / 3 = 0.5..0.7 % share accounts for: the
  // estimate is the leading term only.
  EXPECT_EQ(ci.first_bracket_violation(h), "");
  // The interface quasi-Newton goal of docs/coupling.md for a stiff fluid: at most 8 per window.
  EXPECT_LE(mean_iterations, 8.0);
}

}  // namespace
}  // namespace hydrofrac::testing
