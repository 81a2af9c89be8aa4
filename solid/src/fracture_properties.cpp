#include "hydrofrac/solid/fracture_properties.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hydrofrac::solid {

void FractureProperties::validate(const std::string& where) const {
  auto fail = [&](const char* name, double v, const char* rule) {
    std::ostringstream os;
    os << where << ": " << name << " = " << v << " " << rule;
    throw std::invalid_argument(os.str());
  };
  if (!(sigma_max_pa > 0) || !std::isfinite(sigma_max_pa)) fail("sigma_max_pa", sigma_max_pa, "must be > 0");
  if (!(tau_max_pa > 0) || !std::isfinite(tau_max_pa)) fail("tau_max_pa", tau_max_pa, "must be > 0");
  if (!(phi_n_j_per_m2 > 0) || !std::isfinite(phi_n_j_per_m2)) fail("phi_n", phi_n_j_per_m2, "must be > 0");
  if (!(phi_t_j_per_m2 > 0) || !std::isfinite(phi_t_j_per_m2)) fail("phi_t", phi_t_j_per_m2, "must be > 0");
  if (!(alpha >= 2) || !std::isfinite(alpha))
    fail("alpha", alpha, "must be >= 2 (below 2 the PPR tangent is unbounded near failure and no explicit step is stable)");
  if (!(beta >= 2) || !std::isfinite(beta))
    fail("beta", beta, "must be >= 2 (below 2 the PPR tangent is unbounded near failure and no explicit step is stable)");
}

}  // namespace hydrofrac::solid
