#pragma once
// Serial (Gauss-Seidel) implicit coupling (DESIGN §11, docs/coupling.md). Per window:
// checkpoint both participants, then iterate
//
//   solid.advance(x_k) -> walls_k,   fluid.advance(walls_k) -> y_k = H(x_k),
//   x_{k+1} = acceleration(x_k, y_k)                      (Restore before each repeat)
//
// on the vector x of wall loads (pressure and shear per segment), until both convergence
// measures hold (coupling_iteration.hpp) or coupling.max_iterations.
//
// Topology: the vector lives in the layout of the walls the solid started the window with
// (the ones its checkpoint published). An insertion inside an iteration adds segments the
// fluid loads; those loads are dropped from y_k (the new segments carry no load until the next
// window, as under the explicit schemes), so the iteration keeps one layout and its quasi-
// Newton columns stay valid. When a window starts in a new layout, the columns of earlier
// windows are dropped and the first iteration relaxes with coupling.initial_relaxation.
#include <memory>

#include "hydrofrac/coupler/acceleration.hpp"
#include "hydrofrac/coupler/coupling_iteration.hpp"
#include "hydrofrac/coupler/coupling_scheme.hpp"
#include "hydrofrac/coupler/interface_vector.hpp"

namespace hydrofrac::coupler {

class SerialImplicitScheme final : public CouplingScheme {
 public:
  SerialImplicitScheme(const CouplingSettings& settings, Participant* solid, Participant* fluid);

  std::string_view name() const override { return "serial-implicit"; }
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
  std::unique_ptr<Acceleration> acceleration_;
  protocol::InterfaceData walls_;  // accepted solid output
  protocol::InterfaceData loads_;  // accepted fluid output (on walls_)
  InterfaceLayout layout_;         // of the last window's vector
  WallChange wall_change_;
  std::uint64_t unconverged_windows_ = 0;
};

}  // namespace hydrofrac::coupler
