#pragma once
// The solid as a protocol participant (process hydrofrac-solid): builds the model from its
// scene section, and per Advance applies the fluid's wall pressures (or, with no fluid, the
// prescribed crack pressure), runs n_sc dynamic-relaxation sub-steps per fluid step with those
// loads held fixed (eq. 27) — or until converged —, inserts interface elements where facets
// reach their strength, and publishes the wall mesh of the crack connected to the notch.
#include <map>
#include <memory>
#include <optional>

#include "hydrofrac/messages/deferred_snapshot.hpp"
#include "hydrofrac/messages/solver.hpp"
#include "hydrofrac/solid/newton_solver.hpp"
#include "hydrofrac/solid/solid_fields.hpp"
#include "hydrofrac/solid/solid_scene.hpp"

namespace hydrofrac::solid {

class SolidParticipant final : public protocol::Solver {
 public:
  // The most mass [solid.relaxation] mass_scaling may add, over the solid's: meant for the
  // crack's nodes (kgd_verification at n_sc = 1: 4e-8), never the bulk's.
  static constexpr double kMaxAddedMassFraction = 1e-3;
  protocol::Role role() const override { return protocol::Role::Solid; }
  std::vector<std::string> capabilities() const override { return {"checkpoint", "until-converged", "restart"}; }

  protocol::Ack configure(const protocol::Configure& request) override;
  protocol::AdvanceResult advance(const protocol::Advance& request) override;
  void checkpoint(std::uint32_t id) override;
  void restore(std::uint32_t id) override;
  void finish() override { snapshot_.accepted(); }
  void write_restart(const std::string& path) override;
  void read_restart(const std::string& path) override;

  const SolidModel& model() const { return *built_.model; }
  // Interfaces of the crack connected to the notch (the fluid's region), in id order; kept
  // up to date whenever the topology changes.
  const std::vector<int>& connected_interfaces() const { return connected_; }

 private:
  struct Saved {
    std::vector<int> inserted;  // facets, in insertion order (after the notches)
    Eigen::VectorXd u, v;
    std::vector<std::array<CohesiveHistory, kInterfacePoints>> history;
    std::vector<double> pressure;
    std::vector<std::pair<int, int>> published;
    std::uint64_t published_version = 0;
    double dt_s = 0;
    std::uint32_t substeps = 1;
    double dr_damping_per_s = 0;
    double time_s = 0;
  };
  Saved save() const;
  void load(const Saved& s);

  void rebuild();
  void find_connected();  // recomputes connected_ after the topology changed
  void apply_pressures(const protocol::Advance& request);
  // One insertion pass: the facets at the largest ratio above strength (within
  // insertion.simultaneous of it); returns how many were inserted.
  int insert_at_strength(std::uint64_t step);
  // The walls with each node's velocity over the last window, (u - u_start) / window_s (the
  // fluid's step sees that motion; the DR's instantaneous velocity rings after an insertion).
  // Without u_start (at Configure) the velocities are the model's.
  protocol::WallMesh wall_mesh(const Eigen::VectorXd* u_start = nullptr, double window_s = 0);
  protocol::Diagnostics diagnostics(double residual, std::uint32_t substeps, int inserted, double pressure) const;
  double dr_step(double dt_s, std::uint32_t substeps) const;

  SolidScene scene_;
  std::string scene_text_;  // as configured: a restart file must come from the same section
  BuiltModel built_;
  std::unique_ptr<DynamicRelaxation> dr_;   // solid.solver = "dynamic-relaxation"
  std::unique_ptr<NewtonSolver> newton_;    // solid.solver = "newton"
  // The last window's Newton work (its iterations are the window's sub-steps): iterations on the
  // modified tangent, factorisations (LDL^T and LU), GMRES products ("krylov").
  std::uint64_t window_modified_tangents_ = 0, window_factorizations_ = 0, window_krylov_products_ = 0;
  // The equilibrium solver's model changed (insertion); DR re-checks its stable step.
  void solver_model_changed();
  // Equilibrium for this window: the DR sub-steps of the schedule, or a Newton solve.
  RelaxationResult equilibrate(const protocol::Advance& request);
  RelaxationResult equilibrate_at_volume(double target_m2, int depth);
  static constexpr int kMaxVolumeHalvings = 6;
  void make_solver(double dt_s, std::uint32_t substeps);
  // [solid.relaxation] mass_scaling: the masses that hold the DR step; an error where they
  // would add more than kMaxAddedMassFraction of the solid's mass.
  void scale_masses(double dr_step_s);
  void check_added_mass() const;
  std::vector<int> inserted_;
  std::vector<int> connected_;
  // Pre-inserted path interfaces that have joined the crack (their accepted history left the
  // penalty branch): added to the published wall mesh's topology_version, which must change
  // whenever the walls do.
  std::uint64_t activated_paths_ = 0;
  // Volume control (solid_scene.hpp): the crack volume at the start and the pressure found.
  double initial_volume_m2_ = 0, volume_start_s_ = 0, controlled_pressure_pa_ = 0;
  double crack_volume() const;
  std::vector<std::pair<int, int>> published_;  // (interface, side) of each published segment
  std::uint64_t published_version_ = 0;
  double dt_s_ = 0;
  std::uint32_t substeps_ = 1;
  std::map<std::uint32_t, Saved> checkpoints_;
  std::vector<double> facet_length_by_law_;  // interior facet length per fracture law [m]
  int crack_groups_ = 0;                     // separate cracks among the notches (1: all flaws joined)
  std::string fields_path_;
  double time_s_ = 0;  // of the current state: Configure's start, then each window's end
  std::unique_ptr<SolidFields> fields_;  // when the coupler gave a fields path
  protocol::DeferredSnapshot snapshot_{[this](double t_s) {
    if (fields_) fields_->write(t_s, *built_.model);
  }};
};

}  // namespace hydrofrac::solid
