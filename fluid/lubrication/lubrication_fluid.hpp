#pragma once
// hydrofrac-lubrication: a fluid participant that flows along the crack network by the cubic
// law (DESIGN §12; the solver GEOS, PyFrac and the FEM-DEM codes the seed cites use). Role
// Fluid over the same protocol as the LB: wall mesh in, wall loads out, so a scene swaps fluids
// by its [fluid] executable line.
//
// Per window: the crack network from the walls (crack_network.hpp), then `steps_per_window`
// backward Euler steps of compressible cubic-law flow (cubic_law_flow.hpp) with the openings
// moving linearly from the window's start (the walls moved back along their velocities) to its
// end; the pressure of each wetted cell on both its faces, with conservative nodal forces.
// The first walls the fluid is given hold fluid at fluid.initial_pressure_pa; every iteration
// of the first window starts from that fluid.
//
// Front: every element connected to the injection point is wetted, as in the KGD reference
// (scripts/kgd_reference.py) and cohesive-zone models of hydraulic fracture; a just-inserted
// element starts empty (mass 0) and fills through its conductivity floor
// (fluid.minimum_opening_m) — at whatever suction that takes, or, with
// fluid.cavitation_pressure_pa, partly empty at that pressure until it fills (a lag). Viscous shear on the faces, (w/2) dp/ds, is not applied: against
// the pressure it is of order (w / 2l)(dp_viscous / p), small where the viscous drop is (the
// toughness regime; at K = 4 the reference's drop is ~3 %), not near the M-vertex's tip.
//
// Scene keys ([fluid]): injection_rate_m2_per_s (total, m^2/s at the reference density),
// density_kg_per_m3 (1000), viscosity_m2_per_s (kinematic, as the LB's; or viscosity_pa_s),
// bulk_modulus_pa (2.2e9, water), initial_pressure_pa (0: the fluid already in the crack at
// the start), minimum_opening_m (1e-6), steps_per_window (1), equation_of_state
// ("exponential", or "linear" as the LB's), cavitation_pressure_pa (absent: no lag; else the
// pressure of the partly empty cells the fluid lags in, cubic_law_flow.hpp), coupling_plane_modulus_pa (absent: off; E' of the
// solid, whose response under serial-implicit coupling the fluid then anticipates:
// crack_compliance.hpp). The LB's own keys (dx_m, window,
// collision, ...) are ignored, so the LB's [fluid] section runs with the executable swapped.
//
// State — per element id the fluid mass and pressure, the time, the initial and injected
// masses — is checkpointed exactly, in memory and in restart files.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "fluid/lubrication/crack_compliance.hpp"
#include "fluid/lubrication/cubic_law_flow.hpp"
#include "hydrofrac/messages/solver.hpp"

namespace hydrofrac::lubrication {

class LubricationFluid final : public protocol::Solver {
 public:
  protocol::Role role() const override { return protocol::Role::Fluid; }
  std::vector<std::string> capabilities() const override { return {"checkpoint", "restart"}; }
  protocol::Ack configure(const protocol::Configure& request) override;
  protocol::AdvanceResult advance(const protocol::Advance& request) override;
  void checkpoint(std::uint32_t id) override;
  void restore(std::uint32_t id) override;
  void write_restart(const std::string& path) override;
  void read_restart(const std::string& path) override;

 private:
  struct CellState {
    double mass_kg_per_m = 0;
    double pressure_pa = 0;
  };
  struct State {
    bool started = false;
    double initial_mass_kg_per_m = 0;  // in the crack at the start
    double injected_kg_per_m = 0;
    std::map<std::uint32_t, CellState> cells;  // by interface element id
  };

  // The anticipated response's input: the compliance and the pressure the solid was given per cell.
  OpeningResponse loaded_pressures(const CrackNetwork& net, const protocol::WallLoads& loads);

  FluidProperties fluid_;
  double injection_rate_m2_per_s_ = 0;
  double initial_pressure_pa_ = 0;
  std::uint32_t steps_per_window_ = 1;
  State state_;
  std::map<std::uint32_t, State> checkpoints_;
  std::map<std::uint32_t, double> initial_fill_;  // kg/m per element id: the first walls, full
  double coupling_plane_modulus_pa_ = 0;  // > 0: anticipate a straight crack's compliance
  CrackCompliance compliance_;            // of the last wetted cells (not state: rebuilt on demand)
  bool warned_no_loads_ = false;
};

}  // namespace hydrofrac::lubrication
