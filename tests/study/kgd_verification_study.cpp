// The verification study of configs/kgd_verification.toml as it stands (0.5 mm elements, 1.5 s,
// about 8 min on 2 cores; label `study`, not in the default test command: `ctest -L study`):
// crack half-length and wellbore opening against the toughness-regime KGD solution at the
// crack's own volume (PHYSICS §4), after the crack has grown past the notch by 2 l_cz.
#include <gtest/gtest.h>

#include "support/kgd_comparison.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::testing {
namespace {

TEST(KgdVerificationStudy, FullSceneMatchesTheToughnessSolutionAfterTheCohesiveTransient) {
  const std::string scene = replace_all(read_config("kgd_verification.toml"), "end_time_s = 1.5", "end_time_s = 1.5\nfields = false");
  const double h = 0.0005;
  const KgdComparison c = compare_with_toughness_solution(run_to_result(scene, "kgd_verification_full", 1800), scene);
  ASSERT_GE(c.time_s.size(), 100u) << "compared windows";
  ASSERT_GT(c.last_compared_m, c.first_compared_m + 0.03) << "growth after the transient";
  // The same argument as tests/integration/kgd_verification_test.cpp, with h = 0.5 mm:
  // half-length (l_cz + h) / l = 7.6 %, opening l_cz / l + 2.4 % = 9.2 % at l ~ 58 mm.
  // Measured: half-length +2..+4 %, opening +1..+2.3 %.
  EXPECT_EQ(c.first_violation(h), "") << "tolerances " << c.length_tolerance(h) << " / " << c.opening_tolerance();
}

}  // namespace
}  // namespace hydrofrac::testing
