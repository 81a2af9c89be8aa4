#pragma once
// The paper's scheme (sec. 4, eq. 27, fig. 6): per window the fluid advances k steps on the
// walls it was last given; the solid then runs k * n_sc sub-steps with those loads held fixed
// and returns the new walls, which the fluid sees in the next window. No iteration.
#include "hydrofrac/coupler/coupling_scheme.hpp"

namespace hydrofrac::coupler {

class SerialExplicitScheme final : public CouplingScheme {
 public:
  SerialExplicitScheme(const CouplingSettings& settings, Participant* solid, Participant* fluid)
      : settings_(settings), solid_(solid), fluid_(fluid) {}

  std::string_view name() const override { return "serial-explicit"; }
  void initialize(const protocol::InterfaceData& solid_initial, const protocol::InterfaceData& fluid_initial) override;
  WindowResult advance(const Window& window) override;
  const protocol::InterfaceData& walls() const override { return walls_; }
  const protocol::InterfaceData& loads() const override { return loads_; }

 private:
  CouplingSettings settings_;
  Participant* solid_;
  Participant* fluid_;
  protocol::InterfaceData walls_;  // latest solid output
  protocol::InterfaceData loads_;  // latest fluid output
};

}  // namespace hydrofrac::coupler
