#pragma once
// Constant under-relaxation in time of the fluid pressures handed to the solid: each wetted
// segment's pressure becomes p_rel <- p_rel + omega (p_fluid - p_rel), keyed by (interface
// element, side) so that it survives topology changes; a segment that is newly wetted starts
// at the fluid's value. Nodal forces are rebuilt from the relaxed pressures.
//
// Why: with a crack fed by a stiff LB fluid the serial explicit scheme is unstable when
// G = K C / V > 1 (docs/reference-problem.md), so the paper's scheme needs K < p and then the
// LB stores most of the injected volume by compression. For a quasi-static solid the relaxed
// loop's increments are multiplied by 1 - omega (1 + G) per window: stable for
// omega < 2 / (1 + G), at the price of a lag of about k dt / omega. The equilibrium the loop
// settles to is unchanged.
#include <map>
#include <utility>

#include "hydrofrac/messages/protocol.hpp"
#include "hydrofrac/messages/state_file.hpp"

namespace hydrofrac::coupler {

class LoadRelaxation {
 public:
  explicit LoadRelaxation(double omega) : omega_(omega) {}
  double omega() const { return omega_; }
  // `walls` is the wall mesh the fluid computed `loads` on.
  protocol::WallLoads apply(const protocol::WallMesh& walls, const protocol::WallLoads& loads);
  // Restart files: the relaxed pressures.
  void save(protocol::StateWriter& w, const std::string& key) const;
  void load(const protocol::StateReader& r, const std::string& key);

 private:
  double omega_;
  std::map<std::pair<std::uint32_t, std::uint8_t>, double> relaxed_pa_;
};

}  // namespace hydrofrac::coupler
