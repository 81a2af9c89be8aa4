#pragma once
// The [solid] section of a scene, read and checked into everything needed to build the model:
// mesh (structured, Gmsh-generated or from a file), materials (optionally from an image),
// fracture property sets and which facets get them, notches (pre-inserted open cracks),
// supports, relaxation and insertion controls, and the prescribed crack pressure used when
// no fluid participant runs. Every error names the key (protocol::SceneError).
#include <memory>
#include <string>
#include <vector>

#include "hydrofrac/messages/scene_table.hpp"
#include "hydrofrac/solid/dynamic_relaxation.hpp"
#include "hydrofrac/solid/newton_solver.hpp"
#include "hydrofrac/solid/facet_properties.hpp"
#include "hydrofrac/solid/gmsh_mesh.hpp"
#include "hydrofrac/solid/insertion.hpp"
#include "hydrofrac/solid/solid_model.hpp"

namespace hydrofrac::solid {

struct Support {
  enum class Edge { Left, Right, Bottom, Top, Outer } edge = Edge::Outer;
  bool x = true, y = true;
};

struct SolidScene {
  Mesh mesh;
  std::vector<ElasticMaterial> materials;
  std::vector<std::string> material_names;
  std::vector<FractureProperties> fracture;
  std::vector<std::string> fracture_names;
  FacetPropertyRules facet_rules;
  SolidSettings settings;
  std::vector<Segment> notches;
  // [[solid.cohesive_path]]: facets on these lines carry an interface element from the start
  // (the intrinsic limit of the extrinsic law: its penalty branch, then softening), so a crack
  // runs along them with no insertion criterion — for measuring what the criterion costs
  // (docs/solid.md, "Apparent toughness"). They join the crack once their traction has reached
  // the strength.
  std::vector<Segment> cohesive_paths;
  Vec2 injection_point{0, 0};
  std::vector<Support> supports;
  RelaxationSettings relaxation;
  // [solid.relaxation] mass_scaling: the nodes whose Gerschgorin row would put the stable step
  // below the DR sub-step get the mass that holds it (SolidModel::scale_masses_to_step) instead
  // of the run stopping with "raise coupling.substeps". For the real-density scenes, where the
  // interface elements' penalty, not the bulk, sets the step (docs/solid.md).
  bool mass_scaling = false;
  // solid.solver: dynamic relaxation (the paper's, pseudo-dynamic sub-steps) or a quasi-static
  // Newton solve per window ([solid.newton]: max_iterations, tolerance).
  bool newton = false;
  NewtonSettings newton_settings;
  double newton_tolerance = 1e-8;  // relative residual
  bool insertion_enabled = true;
  InsertionSettings insertion;
  double initial_pressure_pa = 0;     // crack pressure while no fluid wets the walls ...
  double pressure_rate_pa_per_s = 0;  // ... rising at this rate
  // Volume control with no fluid process ([solid.loading] volume_rate_m2_per_s): the crack's
  // volume f_p . u is V0 + Q t, V0 that of the start state, and the uniform crack pressure is
  // the unknown of a bordered Newton solve (newton_solver.hpp). Needs solid.solver = "newton".
  double volume_rate_m2_per_s = 0;
  // Start from the static equilibrium under initial_pressure_pa (a direct solve) instead of
  // from rest: a pre-pressurised notch that the fluid fills at that pressure.
  bool start_in_equilibrium = false;
  // Insert only facets that touch the fluid-connected crack (a node of one of its interface
  // elements): one hydraulic fracture growing from its tips and branches. Off, facets anywhere
  // may break (granite: cracks start at several flaws). On a structured T3 mesh the averaged
  // facet traction next to a fresh tip is highest on the facets one row above and below it,
  // which then break apart from the crack.
  bool connected_insertion_only = false;
  // solid.insertion.front_only: of those, only the facets at the crack's tips, kinks and
  // junctions (crack_front.hpp). Needs connected_only.
  bool front_insertion_only = false;
  double max_tip_kink_deg = 180.0;  // solid.insertion.max_tip_kink_deg (crack_front.hpp)
};

SolidScene read_solid_scene(const protocol::SceneTable& section);

// Builds the model: facet properties, notches inserted as open cracks, supports.
struct BuiltModel {
  std::unique_ptr<SolidModel> model;
  std::vector<int> notch_interfaces;
  std::vector<int> path_interfaces;  // pre-inserted along the cohesive paths
};
BuiltModel build_model(const SolidScene& scene);

}  // namespace hydrofrac::solid
