#pragma once
// Parallel (Jacobi) explicit coupling: per window both participants advance at the same time,
// each on the other's output of the last window — the solid on the loads the fluid computed,
// the fluid on the walls the solid published. No iteration: both lag by one window, so it is
// stable only where the serial explicit scheme is, with the lag on both sides; its use is
// concurrency (the solvers on separate cores or machines compute at once).
#include <optional>

#include "hydrofrac/coupler/coupling_scheme.hpp"
#include "hydrofrac/coupler/explicit_stability_watch.hpp"

namespace hydrofrac::coupler {

class ParallelExplicitScheme final : public CouplingScheme {
 public:
  ParallelExplicitScheme(const CouplingSettings& settings, Participant* solid, Participant* fluid);

  std::string_view name() const override { return "parallel-explicit"; }
  void initialize(const protocol::InterfaceData& solid_initial, const protocol::InterfaceData& fluid_initial) override;
  WindowResult advance(const Window& window) override;
  const protocol::InterfaceData& walls() const override { return walls_; }
  const protocol::InterfaceData& loads() const override { return loads_; }
  void save(protocol::StateWriter& w) const override;
  void load(const protocol::StateReader& r) override;

 private:
  CouplingSettings settings_;
  Participant* solid_;
  Participant* fluid_;
  protocol::InterfaceData walls_, loads_;
  std::optional<protocol::WallMesh> fluid_walls_;  // the walls loads_ was computed on
  ExplicitStabilityWatch watch_{"parallel-explicit"};
};

}  // namespace hydrofrac::coupler
