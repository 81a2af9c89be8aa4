#pragma once
// When the first facet ahead of a pressurised notch can break (configs/notch_growth.toml:
// half-length a, elements h along the path, strength sigma_max). The exact elastic stress ahead
// of a crack under uniform pressure p is sigma_yy = p (x / sqrt(x^2 - a^2) - 1) (Sneddon &
// Lowengrub 1969), whose mean over the first element ahead of the tip is
// p (sqrt(2a/h + 1) - 1); the insertion criterion averages the stress of the triangles at the
// facet, which a T3 mesh resolves below that mean. So no facet breaks before
// p = sigma_max / (sqrt(2a/h + 1) - 1), and with the tip stress resolved to that factor or
// better one has broken by p = sigma_max.
#include <cmath>

namespace hydrofrac::testing {

struct PressureBracket {
  double lower_pa, upper_pa;
};

inline PressureBracket first_break_pressure(double half_length_m, double element_m, double sigma_max_pa) {
  return {sigma_max_pa / (std::sqrt(2 * half_length_m / element_m + 1) - 1), sigma_max_pa};
}

}  // namespace hydrofrac::testing
