#include "hydrofrac/coupler/acceleration.hpp"

#include <stdexcept>

#include "hydrofrac/coupler/aitken_relaxation.hpp"
#include "hydrofrac/coupler/constant_relaxation.hpp"
#include "hydrofrac/coupler/iqn_ils.hpp"

namespace hydrofrac::coupler {

std::unique_ptr<Acceleration> make_acceleration(const AccelerationSettings& settings) {
  if (settings.kind == "constant") return std::make_unique<ConstantRelaxation>(settings.initial_relaxation);
  if (settings.kind == "aitken") return std::make_unique<AitkenRelaxation>(settings.initial_relaxation);
  if (settings.kind == "iqn-ils") return std::make_unique<IqnIls>(settings);
  throw std::invalid_argument("unknown coupling acceleration '" + settings.kind +
                              "' (known: \"constant\", \"aitken\", \"iqn-ils\")");
}

}  // namespace hydrofrac::coupler
