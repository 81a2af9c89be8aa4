#pragma once
// Reference fluid participant: a compressible fluid of bulk modulus K filling the region the
// walls enclose, fed at a volume rate Q per unit thickness:
//
//     dp/dt = K (Q - dV/dt) / V        (V, dV/dt from the wall mesh)
//
// integrated by forward Euler over each fluid step, with V moved along dV/dt inside a
// coupling window. Returns a uniform pressure on every wall segment.
#include <cstdint>
#include <map>

#include "hydrofrac/messages/solver.hpp"

namespace hydrofrac::reference {

struct CompressibleReservoirParameters {
  double bulk_modulus_pa = 1e6;
  double injection_rate_m2_per_s = 1e-3;
  double initial_pressure_pa = 0.0;
};

class CompressibleReservoir final : public protocol::Solver {
 public:
  protocol::Role role() const override { return protocol::Role::Fluid; }

  protocol::Ack configure(const protocol::Configure& request) override;
  protocol::AdvanceResult advance(const protocol::Advance& request) override;
  void checkpoint(std::uint32_t id) override;
  void restore(std::uint32_t id) override;
  std::vector<std::string> capabilities() const override { return {"checkpoint", "restart"}; }
  void write_restart(const std::string& path) override;
  void read_restart(const std::string& path) override;

  double pressure_pa() const { return state_.pressure_pa; }

 private:
  struct State {
    double pressure_pa = 0;
    double injected_m2 = 0;
  };

  CompressibleReservoirParameters params_;
  State state_;
  std::map<std::uint32_t, State> checkpoints_;
};

}  // namespace hydrofrac::reference
