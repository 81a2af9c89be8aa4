#pragma once
// Extrinsic Park-Paulino-Roesler cohesive law (paper eqs. 3-7; Park, Paulino & Roesler, JMPS 57,
// 2009; Park & Paulino, EFM 93, 2012): the lambda -> 0 limit of the intrinsic potential, i.e.
// softening from the strength at insertion, with
//   * energy constants Gamma_n, Gamma_t for phi_n = phi_t, phi_n > phi_t, phi_n < phi_t,
//   * conjugate final widths so that no traction changes sign (PHYSICS §1),
//   * unloading / reloading linearly towards the origin from the largest separation reached,
//   * a contact penalty in closing (Dn < 0), with Tt evaluated at Dn = 0,
//   * complete failure once Dn >= dn or |Dt| >= dt (then only contact is left).
// All formulas: ../shared/PHYSICS.md §1.
#include "hydrofrac/solid/cohesive_law.hpp"
#include "hydrofrac/solid/fracture_properties.hpp"

namespace hydrofrac::solid {

class PprLaw final : public CohesiveLaw {
 public:
  // contact_stiffness: penalty k_p for interpenetration; it also caps the unloading slope just
  // after insertion (Tn(Dn_max)/Dn_max grows without bound as Dn_max -> 0), which keeps the
  // explicit DR step finite.
  PprLaw(const FractureProperties& properties, double contact_stiffness_pa_per_m);

  CohesiveState evaluate(double dn_m, double dt_m, const CohesiveHistory& history) const override;
  double max_stiffness_pa_per_m() const override { return contact_stiffness_; }

  // The potential Psi(Dn, Dt) on the softening branch (eq. 3), for checks: T = grad Psi.
  double potential(double dn_m, double dt_m) const;

  double gamma_n() const { return gamma_n_; }
  double gamma_t() const { return gamma_t_; }
  double normal_width_m() const { return dn_; }
  double tangential_width_m() const { return dt_; }
  double normal_conjugate_width_m() const { return dn_bar_; }
  double tangential_conjugate_width_m() const { return dt_bar_; }

 private:
  // Softening-branch tractions (eqs. 5-6), with the conjugate-width cut-offs.
  double softening_normal(double dn, double dt_abs) const;
  double softening_tangential(double dn, double dt_abs) const;  // magnitude, for |Dt|
  double softening_normal_tangent(double dn, double dt_abs) const;
  double softening_tangential_tangent(double dn, double dt_abs) const;

  FractureProperties p_;
  double contact_stiffness_;
  double dn_, dt_;          // final widths
  double dn_bar_, dt_bar_;  // conjugate final widths
  double gamma_n_, gamma_t_;
  double excess_n_, excess_t_;  // <phi_n - phi_t>, <phi_t - phi_n>
};

}  // namespace hydrofrac::solid
