#pragma once
// The fluid as a protocol participant (process hydrofrac-fluid): per Advance it rasterises the
// solid's wall mesh onto its window (or uses the prescribed slot of a fluid-only scene), runs k
// LB steps with injection, and returns the pressure on every wall segment with conservative
// nodal forces, and the diagnostics of DESIGN §6 with their guards.
#include <map>
#include <set>
#include <memory>
#include <optional>

#include "hydrofrac/fluid/fluid_diagnostics.hpp"
#include "hydrofrac/fluid/lattice.hpp"
#include "hydrofrac/fluid/lattice_fields.hpp"
#include "hydrofrac/fluid/lattice_units.hpp"
#include "hydrofrac/fluid/lattice_walls.hpp"
#include "hydrofrac/fluid/wall_rasterizer.hpp"
#include "hydrofrac/messages/deferred_snapshot.hpp"
#include "hydrofrac/messages/solver.hpp"

namespace hydrofrac::fluid {

// A straight slot of prescribed opening (walls moving apart at opening_rate), split into
// `elements` interface-like elements: the walls of a fluid-only scene.
struct PrescribedSlot {
  protocol::Point from{0, 0}, to{1, 0};
  double opening_m = 1e-3;
  double opening_rate_m_per_s = 0;
  int elements = 10;
  protocol::WallMesh at(double t_s) const;
};

class FluidParticipant final : public protocol::Solver {
 public:
  protocol::Role role() const override { return protocol::Role::Fluid; }

  protocol::Ack configure(const protocol::Configure& request) override;
  protocol::AdvanceResult advance(const protocol::Advance& request) override;
  void checkpoint(std::uint32_t id) override;
  void restore(std::uint32_t id) override;
  void finish() override { snapshot_.accepted(); }
  std::vector<std::string> capabilities() const override { return {"checkpoint", "restart"}; }
  void write_restart(const std::string& path) override;
  void read_restart(const std::string& path) override;

  const Lattice& lattice() const { return *lattice_; }
  const LatticeUnits& units() const { return units_; }

 private:
  struct Saved {
    Lattice::State lattice;
    std::vector<int> covered;
    double injected_m2 = 0, initial_volume_m2 = 0, initial_stored_m2 = 0;
    bool have_initial = false;
  };
  void save(Saved& into) const;  // reuses into's storage
  void load(const Saved& s);

  void apply_walls(const protocol::WallMesh& walls);
  protocol::WallLoads loads(const protocol::WallMesh& walls) const;  // from moments_: after the window's steps
  void warn_once(const std::string& warning);

  std::string scene_text_;  // as configured: a restart file must come from the same section
  LatticeUnits units_;
  Window window_;
  FluidLimits limits_;
  Collision collision_ = Collision::BGK;
  double trt_magic_ = 0.25;
  int wall_mass_radius_cells_ = 0;
  double injection_rate_m2_per_s_ = 0;
  // Pressure-controlled injection instead, when set: p(t) = initial + rate t at the injection cell.
  std::optional<double> injection_pressure_pa_;
  double injection_pressure_rate_pa_per_s_ = 0;
  std::optional<PrescribedSlot> slot_;
  std::unique_ptr<Lattice> lattice_;
  std::unique_ptr<WallRasterizer> rasterizer_;  // its geometry() is this window's walls
  std::unique_ptr<LatticeWalls> walls_;
  Lattice::Moments moments_;  // this window's, after its steps (diagnostics and loads)
  double injected_m2_ = 0, initial_volume_m2_ = 0, initial_stored_m2_ = 0;
  bool have_initial_ = false;
  double injection_radius_m_ = 0;  // rate injection spreads over the fluid cells this close
  double max_wall_mach_ = 0.1;     // imposed wall velocities are capped at this times c_s
  std::size_t capped_wall_cells_ = 0;
  std::set<std::string> warned_;            // kinds of run-time warning already printed
  std::unique_ptr<LatticeFields> fields_;  // when the coupler gave a fields path
  std::map<std::uint32_t, Saved> checkpoints_;
  protocol::DeferredSnapshot snapshot_{[this](double t_s) {
    if (fields_) fields_->write(t_s, *lattice_);
  }};
};

}  // namespace hydrofrac::fluid
