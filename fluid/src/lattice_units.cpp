#include "hydrofrac/fluid/lattice_units.hpp"

#include <sstream>
#include <stdexcept>

namespace hydrofrac::fluid {

void LatticeUnits::validate() const {
  auto check = [](const char* name, double v) {
    if (!(v > 0) || !std::isfinite(v)) {
      std::ostringstream os;
      os << "fluid: " << name << " = " << v << " must be > 0";
      throw std::invalid_argument(os.str());
    }
  };
  check("dx_m", dx_m);
  check("dt_s", dt_s);
  check("density_kg_per_m3", density_kg_per_m3);
  check("viscosity_m2_per_s", viscosity_m2_per_s);
}

}  // namespace hydrofrac::fluid
