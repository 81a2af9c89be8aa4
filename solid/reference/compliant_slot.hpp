#pragma once
// Reference solid participant: a slot of length L whose opening follows the pressure,
// w_eq(p) = w0 + c_w p, reached by a damped relaxation iteration
//
//     w <- w + omega (w_eq(p) - w)        (one "DR sub-step")
//
// so that the number of sub-steps per fluid step (n_sc) and the residual matter, as in the
// real solid. It publishes its walls as a closed, counter-clockwise wall mesh (bottom wall,
// right end, top wall, left end) with nodal velocities from the last window.
// Together with CompressibleReservoir it has a closed-form answer (docs/reference-problem.md).
#include <cstdint>
#include <map>

#include "hydrofrac/messages/solver.hpp"

namespace hydrofrac::reference {

struct CompliantSlotParameters {
  double length_m = 1.0;
  double opening_m = 1e-3;                // w0, opening at zero pressure
  double compliance_m_per_pa = 5e-10;     // c_w = dw/dp
  double relaxation = 0.5;                // omega in (0, 1]
  std::uint32_t wall_nodes = 11;          // nodes per wall, >= 2
  double prescribed_pressure_pa = 0.0;    // used while no fluid loads arrive
};

class CompliantSlot final : public protocol::Solver {
 public:
  protocol::Role role() const override { return protocol::Role::Solid; }
  std::vector<std::string> capabilities() const override { return {"checkpoint", "until-converged", "restart"}; }

  protocol::Ack configure(const protocol::Configure& request) override;
  protocol::AdvanceResult advance(const protocol::Advance& request) override;
  void checkpoint(std::uint32_t id) override;
  void restore(std::uint32_t id) override;
  void write_restart(const std::string& path) override;
  void read_restart(const std::string& path) override;

  // For in-process use and tests.
  void set_parameters(const CompliantSlotParameters& p) { params_ = p; state_ = {p.opening_m, 0.0}; }
  double opening_m() const { return state_.opening_m; }

 private:
  struct State {
    double opening_m = 0;
    double opening_rate_m_per_s = 0;
  };

  protocol::WallMesh wall_mesh() const;
  double pressure_from(const protocol::InterfaceData& input) const;
  double residual(double pressure_pa) const;

  CompliantSlotParameters params_;
  State state_;
  std::map<std::uint32_t, State> checkpoints_;
};

}  // namespace hydrofrac::reference
