#pragma once
// The discrete solid: T3 bulk elements, interface elements on cracked facets, lumped masses,
// boundary conditions and loads, and the state (u, v). It evaluates the resultant nodal force
//
//     r = f_ext + f_coh + f_fluid - f_int        (eqs. 2, 9, 26)
//
// that dynamic relaxation drives to zero, and inserts interface elements (with node
// duplication through Topology), carrying the state over to node copies.
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cstdint>
#include <memory>
#include <vector>

#include "hydrofrac/solid/elastic_material.hpp"
#include "hydrofrac/solid/fracture_properties.hpp"
#include "hydrofrac/solid/interface_element.hpp"
#include "hydrofrac/solid/mesh.hpp"
#include "hydrofrac/solid/ppr_law.hpp"
#include "hydrofrac/solid/t3_element.hpp"
#include "hydrofrac/solid/topology.hpp"

namespace hydrofrac::solid {

// Models with more dofs than this run their per-dof loops (DR update, norms, Rayleigh
// quotient) on all cores, in fixed chunks; smaller ones serially in their natural order. The
// choice depends on the model's size, never on the thread count. A parallel region costs
// microseconds on one thread and ~20 us where the threads sleep between regions: in a coupled
// run the solid idles while the fluid steps, and with both processes on this machine's two
// cores OpenMP's workers block rather than spin. Measured in the coupled kgd_verification
// (2026-12-22, 4.4e4 triangles, 64 DR sub-steps a window): the threaded paths 1.42x slower
// than serial (32.6 s against 22.9 s for 0.1 s), so the threshold (2e4 until then) sits above
// it; the static bench at 1e5 triangles, threads kept busy, gains 1.82x on two threads.
inline constexpr int kParallelDofs = 50000;

struct SolidSettings {
  PlaneModel plane = PlaneModel::Strain;
  // Contact penalty of the cohesive law; <= 0 picks E'_max / h_min (the stiffness of one
  // element layer), which keeps the explicit step of the same order as the bulk's.
  double contact_stiffness_pa_per_m = 0;
  // A uniform initial (in-situ) stress (sxx, syy, sxy; tension positive, so a confining stress
  // is negative) carried by the body before any displacement: the total stress is D eps + s0.
  // Uniform, it is self-equilibrated in the intact body; on a crack's faces it acts as the
  // traction s0 n (a confining stress closes the crack with its normal component), on clamped
  // edges as a reaction. The crack then opens under the net pressure p + s0_nn.
  Eigen::Vector3d initial_stress_pa = Eigen::Vector3d::Zero();
};

struct InterfaceElement {
  int facet = -1;
  InterfaceGeometry geometry;
  int properties = 0;  // index of the fracture property set
  std::array<CohesiveHistory, kInterfacePoints> history{};  // accepted
  std::array<CohesiveHistory, kInterfacePoints> trial{};    // from the last force evaluation
  double pressure_pa = 0;  // fluid (or prescribed) pressure on both faces
  double shear_pa = 0;     // fluid shear on both faces, along the tangent
};

struct Forces {
  Eigen::VectorXd internal;   // f_int (bulk)
  Eigen::VectorXd residual;   // r, zero on fixed dofs
  double applied_norm = 0;    // ||f_ext + f_fluid|| over free dofs
  double internal_norm = 0;   // ||f_int|| over free dofs
  double max_cohesive_stiffness = 0;
  double relative_residual() const;  // ||r|| / max(applied, internal)
};

class SolidModel {
 public:
  // `facet_properties[f]` indexes `fracture` for every facet of the input mesh.
  SolidModel(Mesh mesh, std::vector<ElasticMaterial> materials, std::vector<FractureProperties> fracture,
             std::vector<int> facet_properties, SolidSettings settings = {});
  // The topology refers to the mesh inside: a model stays where it was built.
  SolidModel(const SolidModel&) = delete;
  SolidModel& operator=(const SolidModel&) = delete;

  const Mesh& mesh() const { return mesh_; }
  const Topology& topology() const { return *topology_; }
  const std::vector<InterfaceElement>& interfaces() const { return interfaces_; }
  std::vector<InterfaceElement>& interfaces() { return interfaces_; }
  const ElasticMaterial& material_of(int triangle) const { return materials_[mesh_.material[triangle]]; }
  const FractureProperties& fracture_properties(int set) const { return fracture_[set]; }
  int facet_properties(int facet) const { return facet_properties_[facet]; }
  PlaneModel plane() const { return settings_.plane; }
  int dofs() const { return 2 * mesh_.node_count(); }

  // State and loads (2 per node: x, y).
  Eigen::VectorXd u, v, f_ext;
  std::vector<char> fixed;
  const Eigen::VectorXd& mass() const { return mass_; }  // lumped, per dof

  void fix(int node, int direction) { fixed[2 * node + direction] = 1; }

  // Evaluates all forces at displacement `x`; cohesive trial histories are stored.
  void evaluate(const Eigen::VectorXd& x, Forces& out);
  // Accepts the trial cohesive histories of the last evaluate() (an accepted state).
  void commit();

  // Largest stable explicit step (Gerschgorin bound on M^-1 K with the cohesive penalty,
  // times 0.9): dt = 0.9 * 2 / sqrt(max_i sum_j |K_ij| / m_i), with the masses as they are
  // (scaled, where scale_masses_to_step is on).
  double stable_time_step() const;

  // Selective mass scaling (the explicit codes' "mass added to hold the time step": LS-DYNA's
  // DT2MS, Abaqus/Explicit's fixed mass scaling; Olovsson, Simonsson & Unosson 2005): each node
  // whose Gerschgorin row would make the step below `dt_s` gets the least mass that lets it
  // hold, m_i = max(m_i, sum_j |K_ij| (dt / 1.8)^2) — in practice the nodes of the interface
  // elements, whose penalty rows make them the stiffest, at half a node's mass once split. The
  // masses stay a function of the topology (recomputed at each insertion, so a replayed state
  // has them again); the equilibrium does not depend on them. dt_s = 0 turns it off.
  void scale_masses_to_step(double dt_s);
  double mass_scaling_step_s() const { return mass_scaling_step_s_; }
  // The mass the scaling added, over the physical mass (0 when off).
  double added_mass_fraction() const { return added_mass_fraction_; }

  // The initial stress (SolidSettings::initial_stress_pa), replaced.
  void set_initial_stress_pa(const Eigen::Vector3d& s0);
  const Eigen::Vector3d& initial_stress_pa() const { return settings_.initial_stress_pa; }

  // Bulk stiffness matrix (free and fixed dofs; fixed ones are the caller's business).
  Eigen::SparseMatrix<double> stiffness_matrix() const;

  // Averaged stress of the facet's two triangles applied to its normal (PHYSICS §2):
  // (sigma_n, tau) in Pa at displacement u.
  Eigen::Vector2d facet_traction(int facet) const;
  Eigen::Vector3d stress(int triangle) const;  // total: D eps + the initial stress

  // Inserts an interface element on `facet`, duplicating nodes as needed. The new nodes get
  // the state of the node they were split from. Returns the interface element id.
  int insert_interface(int facet);
  // An interface element with no cohesion (a pre-existing open crack, e.g. Sneddon's).
  int insert_open_crack(int facet);

  // The forces interface `i` applies on its nodes (face 0 a, b, face 1 a, b; x and y each) at
  // displacement `x` with its accepted history: cohesive (eq. 8) plus the fluid's pressure and
  // shear on its faces (eq. 26) — what evaluate() adds to the residual for it.
  Eigen::Matrix<double, 8, 1> interface_load(int i, const Eigen::VectorXd& x) const;
  // The nodal forces of a unit pressure on both faces of `interfaces` (global dofs): the
  // pressure's load vector f_p, and, being work-conjugate, the crack volume is f_p . u (the
  // opening integrated along them, small strains).
  Eigen::VectorXd unit_pressure_load(const std::vector<int>& interfaces) const;

  // Tangent -d f_coh / d x of interface `i` at displacement `x` (8 x 8 over face 0 (a, b),
  // face 1 (a, b), x and y each), by central differences of the cohesive forces with the
  // accepted history — the history evaluate() uses — except that a Gauss point on its
  // loading surface is differentiated along the softening branch (loading_history). For the
  // Newton solver.
  Eigen::Matrix<double, 8, 8> interface_tangent(int i, const Eigen::VectorXd& x) const;

  std::uint64_t topology_version() const { return topology_->version(); }
  double contact_stiffness() const { return contact_stiffness_; }
  // Nodes of interface `i`: face 0 (a, b), face 1 (a, b).
  InterfaceNodes interface_nodes(int i) const;

 private:
  void update_masses();
  // The nodal forces of the initial stress, sum_t A B^T s0 (zero without one); at each
  // topology change, since a split node takes its triangles' shares.
  void update_initial_stress_forces();
  // Gerschgorin's row sums sum_j |K_ij| of the bulk (assembled node by node) and the interface
  // elements at their stiffest, per dof.
  Eigen::VectorXd gerschgorin_rows() const;
  std::array<Vec2, 4> interface_displacement(const InterfaceNodes& n, const Eigen::VectorXd& x) const;

  Mesh mesh_;
  std::unique_ptr<Topology> topology_;
  std::vector<ElasticMaterial> materials_;
  std::vector<Eigen::Matrix3d> elasticity_;  // per material
  std::vector<FractureProperties> fracture_;
  std::vector<int> facet_properties_;
  std::vector<std::unique_ptr<PprLaw>> laws_;  // per fracture property set
  std::vector<T3> elements_;
  // The bulk kernel's data, per triangle: shape-function gradients (dN/dx x3, dN/dy x3) times
  // the area, 6 doubles. B is mostly zeros; the kernel uses only these (see evaluate()).
  std::vector<std::array<double, 6>> gradients_;
  // Triangles grouped by colour, no two of one colour sharing a node (greedy, in triangle
  // order), so that the bulk loop runs on all cores without write conflicts and adds each
  // node's contributions in colour order whatever the thread count: the forces are the same
  // bit for bit on 1 or n threads. Node duplication only removes sharing: the colouring stays
  // valid through insertions.
  std::vector<int> colour_order_;   // triangle ids, colour by colour
  std::vector<int> colour_start_;   // colour c is colour_order_[colour_start_[c] .. colour_start_[c + 1])
  void colour_triangles();
  Eigen::VectorXd fluid_;  // scratch: fluid nodal forces of the last evaluate()
  std::vector<InterfaceElement> interfaces_;
  SolidSettings settings_;
  double contact_stiffness_ = 0;
  Eigen::VectorXd mass_;
  Eigen::VectorXd initial_stress_forces_;  // empty without an initial stress
  double mass_scaling_step_s_ = 0;
  double added_mass_fraction_ = 0;
};

}  // namespace hydrofrac::solid
