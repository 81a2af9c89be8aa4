#pragma once
// A cohesive law: traction and tangent as a pure function of the separation and the history it
// is handed, returning the history the state would leave (accepted by the caller only once the
// state is accepted: PHYSICS §1, "update the history only from accepted states").
namespace hydrofrac::solid {

// Per integration point.
struct CohesiveHistory {
  double max_normal_m = 0;      // largest normal separation reached, Dn_max
  double max_tangential_m = 0;  // largest |tangential separation| reached, Dt_max
  bool failed = false;          // complete failure: only contact is left
};

struct CohesiveState {
  double normal_pa = 0;       // Tn, positive in tension
  double tangential_pa = 0;   // Tt, same sign as the slip
  double normal_stiffness_pa_per_m = 0;      // |dTn/dDn| at this state (for stable steps)
  double tangential_stiffness_pa_per_m = 0;  // |dTt/dDt|
  CohesiveHistory history;    // the history after this state
};

class CohesiveLaw {
 public:
  virtual ~CohesiveLaw() = default;
  // dn_m: normal separation (negative = interpenetration); dt_m: tangential separation.
  virtual CohesiveState evaluate(double dn_m, double dt_m, const CohesiveHistory& history) const = 0;
  // Largest stiffness the law can present (contact penalty, unloading slopes), for the DR step.
  virtual double max_stiffness_pa_per_m() const = 0;
};

}  // namespace hydrofrac::solid
