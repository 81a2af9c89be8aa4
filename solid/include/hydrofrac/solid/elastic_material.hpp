#pragma once
// Linear elastic bulk material of one triangle: E, nu, density; plane strain (default) or
// plane stress. Thickness is one metre throughout (forces are per metre).
#include <Eigen/Core>
#include <string>

namespace hydrofrac::solid {

enum class PlaneModel { Strain, Stress };

struct ElasticMaterial {
  double youngs_modulus_pa = 5e9;
  double poisson_ratio = 0.2;
  double density_kg_per_m3 = 2500;

  // Throws std::invalid_argument naming the value (E <= 0, nu outside (-1, 0.5), rho <= 0).
  void validate(const std::string& where) const;

  // Stress = D strain, Voigt order (xx, yy, xy) with engineering shear strain.
  Eigen::Matrix3d elasticity(PlaneModel model) const;

  // E' = E / (1 - nu^2) in plane strain, E in plane stress (Sneddon, KGD).
  double plane_modulus_pa(PlaneModel model) const;

  // Dilatational (P-) wave speed of the 2D model, for the stable explicit step.
  double p_wave_speed_m_per_s(PlaneModel model) const;
};

}  // namespace hydrofrac::solid
