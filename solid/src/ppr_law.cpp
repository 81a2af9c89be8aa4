#include "hydrofrac/solid/ppr_law.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hydrofrac::solid {

namespace {
double macaulay(double x) { return x > 0 ? x : 0.0; }
}  // namespace

PprLaw::PprLaw(const FractureProperties& properties, double contact_stiffness_pa_per_m)
    : p_(properties), contact_stiffness_(contact_stiffness_pa_per_m) {
  p_.validate("PPR law");
  if (!(contact_stiffness_ > 0))
    throw std::invalid_argument("PPR law: contact stiffness must be > 0, got " + std::to_string(contact_stiffness_));
  const double phi_n = p_.phi_n_j_per_m2, phi_t = p_.phi_t_j_per_m2;
  dn_ = p_.normal_final_width_m();      // eq. 7
  dt_ = p_.tangential_final_width_m();  // eq. 7
  excess_n_ = macaulay(phi_n - phi_t);
  excess_t_ = macaulay(phi_t - phi_n);
  // Energy constants so that Psi(0, 0) = 0 (PHYSICS §1): the general form
  // Gn = (-phi_n)^(<phi_n-phi_t>/(phi_n-phi_t)), Gt = (-phi_t)^(<phi_t-phi_n>/(phi_t-phi_n)),
  // with the phi_n = phi_t limit Gn = -phi_n, Gt = 1.
  if (phi_n >= phi_t) {
    gamma_n_ = -phi_n;
    gamma_t_ = 1.0;
  } else {
    gamma_n_ = 1.0;
    gamma_t_ = -phi_t;
  }
  // Conjugate final widths: where the other traction's bracket vanishes.
  dn_bar_ = dn_ * (1.0 - std::pow(excess_n_ / phi_n, 1.0 / p_.alpha));
  dt_bar_ = dt_ * (1.0 - std::pow(excess_t_ / phi_t, 1.0 / p_.beta));
}

double PprLaw::potential(double dn, double dt) const {
  const double a = std::clamp(dn / dn_, 0.0, 1.0), b = std::clamp(std::abs(dt) / dt_, 0.0, 1.0);
  return std::min(p_.phi_n_j_per_m2, p_.phi_t_j_per_m2) +
         (gamma_n_ * std::pow(1 - a, p_.alpha) + excess_n_) * (gamma_t_ * std::pow(1 - b, p_.beta) + excess_t_);
}

double PprLaw::softening_normal(double dn, double dt_abs) const {
  if (dn >= dn_ || dt_abs >= dt_bar_) return 0.0;
  // eq. 5
  return -(p_.alpha * gamma_n_ / dn_) * std::pow(1 - dn / dn_, p_.alpha - 1) *
         (gamma_t_ * std::pow(1 - dt_abs / dt_, p_.beta) + excess_t_);
}

double PprLaw::softening_tangential(double dn, double dt_abs) const {
  if (dt_abs >= dt_ || dn >= dn_bar_) return 0.0;
  // eq. 6 (magnitude; the sign of Dt is applied by the caller)
  return -(p_.beta * gamma_t_ / dt_) * std::pow(1 - dt_abs / dt_, p_.beta - 1) *
         (gamma_n_ * std::pow(1 - dn / dn_, p_.alpha) + excess_n_);
}

double PprLaw::softening_normal_tangent(double dn, double dt_abs) const {
  if (dn >= dn_ || dt_abs >= dt_bar_) return 0.0;
  return std::abs((p_.alpha * (p_.alpha - 1) * gamma_n_ / (dn_ * dn_)) * std::pow(1 - dn / dn_, p_.alpha - 2) *
                  (gamma_t_ * std::pow(1 - dt_abs / dt_, p_.beta) + excess_t_));
}

double PprLaw::softening_tangential_tangent(double dn, double dt_abs) const {
  if (dt_abs >= dt_ || dn >= dn_bar_) return 0.0;
  return std::abs((p_.beta * (p_.beta - 1) * gamma_t_ / (dt_ * dt_)) * std::pow(1 - dt_abs / dt_, p_.beta - 2) *
                  (gamma_n_ * std::pow(1 - dn / dn_, p_.alpha) + excess_n_));
}

CohesiveState PprLaw::evaluate(double dn, double dt, const CohesiveHistory& h) const {
  CohesiveState s;
  s.history = h;
  const double dt_abs = std::abs(dt);
  const double sign_t = dt > 0 ? 1.0 : (dt < 0 ? -1.0 : 0.0);
  if (dn >= dn_ || dt_abs >= dt_) s.history.failed = true;  // complete failure, for good

  // Contact in closing, in every state (PHYSICS §1).
  if (dn < 0) {
    s.normal_pa = contact_stiffness_ * dn;
    s.normal_stiffness_pa_per_m = contact_stiffness_;
  }
  if (s.history.failed) return s;

  // The shortest unloading branch is the one that reaches the strength at the penalty
  // stiffness: below it the law rises linearly at k_p instead of jumping to sigma_max at
  // Dn = 0+ (and likewise in shear), so tractions are continuous and the explicit step finite.
  const double dn_floor = p_.sigma_max_pa / contact_stiffness_;
  const double dt_floor = p_.tau_max_pa / contact_stiffness_;

  const double dn_pos = std::max(dn, 0.0);  // Tt is evaluated at Dn = 0 in contact
  // Tangential first: its history uses the normal separation of this state.
  const double dt_ref = std::max(h.max_tangential_m, dt_floor);
  if (dt_abs >= dt_ref) {
    s.tangential_pa = sign_t * softening_tangential(dn_pos, dt_abs);
    s.tangential_stiffness_pa_per_m = softening_tangential_tangent(dn_pos, dt_abs);
    s.history.max_tangential_m = dt_abs;
  } else {
    const double secant = softening_tangential(dn_pos, dt_ref) / dt_ref;  // towards the origin
    s.tangential_pa = secant * dt;
    s.tangential_stiffness_pa_per_m = secant;
  }

  if (dn >= 0) {
    const double dn_ref = std::max(h.max_normal_m, dn_floor);
    if (dn >= dn_ref) {
      s.normal_pa = softening_normal(dn, dt_abs);
      s.normal_stiffness_pa_per_m = softening_normal_tangent(dn, dt_abs);
      s.history.max_normal_m = dn;
    } else {
      const double secant = softening_normal(dn_ref, dt_abs) / dn_ref;
      s.normal_pa = secant * dn;
      s.normal_stiffness_pa_per_m = secant;
    }
  }
  return s;
}

}  // namespace hydrofrac::solid
