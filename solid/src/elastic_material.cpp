#include "hydrofrac/solid/elastic_material.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hydrofrac::solid {

void ElasticMaterial::validate(const std::string& where) const {
  std::ostringstream os;
  if (!(youngs_modulus_pa > 0) || !std::isfinite(youngs_modulus_pa))
    os << where << ": youngs_modulus_pa = " << youngs_modulus_pa << " must be > 0";
  else if (!(poisson_ratio > -1 && poisson_ratio < 0.5))
    os << where << ": poisson_ratio = " << poisson_ratio << " must lie in (-1, 0.5)";
  else if (!(density_kg_per_m3 > 0) || !std::isfinite(density_kg_per_m3))
    os << where << ": density_kg_per_m3 = " << density_kg_per_m3 << " must be > 0";
  if (!os.str().empty()) throw std::invalid_argument(os.str());
}

Eigen::Matrix3d ElasticMaterial::elasticity(PlaneModel model) const {
  const double E = youngs_modulus_pa, nu = poisson_ratio;
  Eigen::Matrix3d D = Eigen::Matrix3d::Zero();
  if (model == PlaneModel::Strain) {
    const double f = E / ((1 + nu) * (1 - 2 * nu));
    D << f * (1 - nu), f * nu, 0, f * nu, f * (1 - nu), 0, 0, 0, f * (1 - 2 * nu) / 2;
  } else {
    const double f = E / (1 - nu * nu);
    D << f, f * nu, 0, f * nu, f, 0, 0, 0, f * (1 - nu) / 2;
  }
  return D;
}

double ElasticMaterial::plane_modulus_pa(PlaneModel model) const {
  return model == PlaneModel::Strain ? youngs_modulus_pa / (1 - poisson_ratio * poisson_ratio) : youngs_modulus_pa;
}

double ElasticMaterial::p_wave_speed_m_per_s(PlaneModel model) const {
  // The largest diagonal of D is the P-wave modulus of the 2D model.
  return std::sqrt(elasticity(model)(0, 0) / density_kg_per_m3);
}

}  // namespace hydrofrac::solid
