#pragma once
// The paper's scheme (sec. 4, eq. 27, fig. 6): per window the fluid advances k steps on the
// walls it was last given; the solid then runs k * n_sc sub-steps with those loads held fixed
// and returns the new walls, which the fluid sees in the next window. No iteration. The fluid
// is also given the loads the solid last had (an incompressible fluid corrects them). A run
// that turns unstable (explicit_stability_watch.hpp) is stopped with the cause named.
#include <optional>

#include "hydrofrac/coupler/coupling_scheme.hpp"
#include "hydrofrac/coupler/explicit_stability_watch.hpp"
#include "hydrofrac/coupler/load_relaxation.hpp"

namespace hydrofrac::coupler {

class SerialExplicitScheme final : public CouplingScheme {
 public:
  // With settings.scheme = "serial-explicit-relaxed" the fluid's loads pass through a
  // LoadRelaxation (omega = settings.load_relaxation) on their way to the solid.
  SerialExplicitScheme(const CouplingSettings& settings, Participant* solid, Participant* fluid)
      : settings_(settings), solid_(solid), fluid_(fluid), watch_(settings.scheme) {
    if (settings.scheme == "serial-explicit-relaxed") relaxation_.emplace(settings.load_relaxation);
  }

  std::string_view name() const override { return relaxation_ ? "serial-explicit-relaxed" : "serial-explicit"; }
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
  protocol::InterfaceData walls_;  // latest solid output
  protocol::InterfaceData loads_;  // latest fluid output (relaxed, with relaxation_)
  std::optional<LoadRelaxation> relaxation_;
  ExplicitStabilityWatch watch_;
};

}  // namespace hydrofrac::coupler
