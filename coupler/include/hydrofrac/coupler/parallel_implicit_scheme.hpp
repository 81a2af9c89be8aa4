#pragma once
// Parallel (Jacobi) implicit coupling (Mehl et al., Comput. Math. Appl. 2016; DESIGN §11).
// Per window: checkpoint both, then iterate with both participants advancing at the same
// time from the last iterate,
//
//   solid.advance(loads_k) -> walls',  fluid.advance(walls_k) -> loads'   (concurrently)
//   [walls_{k+1}, loads_{k+1}] = acceleration([walls_k, loads_k], [walls', loads'])
//
// so that on separate cores or machines the two solvers compute at once. The accelerated
// vector is the wall nodes' positions and velocities and the segment loads; each block is
// weighted by the inverse norm of its first residual in the window, so that metres and
// pascals count alike in the least-squares problem.
//
// Topology: the loads block keeps the layout of the window's first walls (as in the serial
// scheme). When the solid's walls change layout inside a window (an insertion), the walls
// block takes the new layout (nodes matched by id, new nodes from the solid), and the
// quasi-Newton columns, which no longer match, are dropped: the window goes on with
// coupling.initial_relaxation.
#include <memory>
#include <optional>

#include "hydrofrac/coupler/acceleration.hpp"
#include "hydrofrac/coupler/coupling_iteration.hpp"
#include "hydrofrac/coupler/coupling_scheme.hpp"
#include "hydrofrac/coupler/interface_vector.hpp"

namespace hydrofrac::coupler {

class ParallelImplicitScheme final : public CouplingScheme {
 public:
  ParallelImplicitScheme(const CouplingSettings& settings, Participant* solid, Participant* fluid);

  std::string_view name() const override { return "parallel-implicit"; }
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
  protocol::InterfaceData walls_, loads_;  // accepted outputs
  std::optional<protocol::WallMesh> fluid_walls_;  // the walls loads_ was computed on
  InterfaceLayout nodes_, segments_;       // layouts of the last window's vector
  WallChange wall_change_;
  std::uint64_t unconverged_windows_ = 0;
};

}  // namespace hydrofrac::coupler
