#pragma once
// Reference incompressible fluid under volume control: the region the walls enclose must hold
//
//     V(t) = V0 + Q t            (fluid.injection_rate_m2_per_s), or
//     V(t) = the prescribed volume history   (fluid.volume_history = [[t, V], ...], linear)
//
// at a uniform pressure p. An incompressible fluid has no pressure of its own given the walls
// (any p fits a volume that matches, none one that does not), so as a participant it answers
// a correction of the pressure the solid was given (the input's wall loads):
//
//     p_out = p_in + K_c (V_target - V(walls)) / V_target
//
// Its fixed point p_out = p_in is the constraint V = V_target exactly, whatever the constraint
// modulus K_c (fluid.constraint_modulus_pa); K_c only sets how hard the coupling iteration is,
// r = K_c C / V for a crack of compliance C. With K_c above the crack pressure no explicit
// scheme couples it (the incompressibility dilemma: Küttler, Förster & Wall, Comput. Mech. 38,
// 2006); the implicit schemes must (docs/coupling.md).
//
// V0 is the volume the walls enclosed at the start (the first window's walls moved back along
// their velocities). The state — time, V0 — is checkpointed exactly.
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "hydrofrac/messages/solver.hpp"

namespace hydrofrac::reference {

class IncompressibleReservoir final : public protocol::Solver {
 public:
  protocol::Role role() const override { return protocol::Role::Fluid; }

  protocol::Ack configure(const protocol::Configure& request) override;
  protocol::AdvanceResult advance(const protocol::Advance& request) override;
  void checkpoint(std::uint32_t id) override;
  void restore(std::uint32_t id) override;
  std::vector<std::string> capabilities() const override { return {"checkpoint", "restart"}; }
  void write_restart(const std::string& path) override;
  void read_restart(const std::string& path) override;

  // Target volume at t, given V0.
  double target_volume_m2(double t_s, double initial_volume_m2) const;

 private:
  struct State {
    bool have_initial = false;
    double initial_volume_m2 = 0;
  };

  double constraint_modulus_pa_ = 2.2e9;
  double injection_rate_m2_per_s_ = 0;
  double initial_pressure_pa_ = 0;
  std::vector<std::pair<double, double>> volume_history_;  // (t, V), t ascending; empty: rate control
  State state_;
  std::map<std::uint32_t, State> checkpoints_;
};

}  // namespace hydrofrac::reference
