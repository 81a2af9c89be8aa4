#include "hydrofrac/fluid/fluid_participant.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "hydrofrac/messages/scene_table.hpp"
#include "hydrofrac/messages/state_file.hpp"
#include "hydrofrac/messages/wall_geometry.hpp"
#include "hydrofrac/fluid/auto_time_step.hpp"
#include "hydrofrac/fluid/injection_cells.hpp"
#include "hydrofrac/fluid/wellbore_pressure.hpp"

namespace hydrofrac::fluid {

using protocol::Bounds;

protocol::WallMesh PrescribedSlot::at(double t_s) const {
  const double w = opening_m + opening_rate_m_per_s * t_s, rate = opening_rate_m_per_s;
  const double lx = to.x - from.x, ly = to.y - from.y, len = std::hypot(lx, ly);
  const double tx = lx / len, ty = ly / len, nx = ty, ny = -tx;  // n to the right of from -> to
  protocol::WallMesh m;
  m.topology_version = 1;
  const auto n = static_cast<std::uint32_t>(elements);
  for (std::uint32_t side = 0; side < 2; ++side)
    for (std::uint32_t i = 0; i <= n; ++i) {
      const double s = len * i / n, h = (side == 0 ? -0.5 : 0.5) * w, v = (side == 0 ? -0.5 : 0.5) * rate;
      m.nodes.push_back({side * (n + 1) + i, from.x + s * tx + h * nx, from.y + s * ty + h * ny, v * nx, v * ny});
    }
  // As the solid publishes them: face 0 runs b -> a, face 1 a -> b (fluid on the left).
  for (std::uint32_t i = 0; i < n; ++i) {
    m.segments.push_back({i + 1, i, i, 0});
    m.segments.push_back({n + 1 + i, n + 2 + i, i, 1});
  }
  m.injection_points.push_back({0.5 * (from.x + to.x), 0.5 * (from.y + to.y)});
  return m;
}

protocol::Ack FluidParticipant::configure(const protocol::Configure& request) {
  const auto s = protocol::SceneTable::parse(request.scene, "the scene (section sent in Configure)", "fluid");
  scene_text_ = request.scene;
  units_.dx_m = s.number("dx_m", Bounds::positive());
  units_.dt_s = request.dt_s;
  units_.density_kg_per_m3 = s.number("density_kg_per_m3", Bounds::positive());
  units_.viscosity_m2_per_s = s.number("viscosity_m2_per_s", Bounds::positive());
  const std::string collision = s.string_or("collision", "bgk");
  if (collision != "bgk" && collision != "trt")
    throw protocol::SceneError("scene: key 'fluid.collision' = \"" + collision + "\" must be \"bgk\" or \"trt\"");
  collision_ = collision == "trt" ? Collision::TRT : Collision::BGK;
  if (request.dt_s == 0) {  // run.dt_s = "auto" (docs/protocol.md, auto_time_step.hpp)
    AutoStepRequest ar;
    ar.collision_given = s.has("collision");
    ar.collision = collision_;
    ar.starting_pressure_pa = s.has("injection_pressure_pa")
                                  ? s.number("injection_pressure_pa", Bounds::at_least(0))
                                  : s.number_or("initial_pressure_pa", 0.0, Bounds::at_least(0));
    ar.injection_rate_m2_per_s = s.number_or("injection_rate_m2_per_s", 0.0, Bounds::at_least(0));
    ar.injection_radius_m = s.number_or("injection_radius_m", 0.0, Bounds::at_least(0));
    if (const auto a = s.optional_section("auto_dt")) {
      ar.expected_pressure_pa = a->number_or("expected_pressure_pa", 0.0, Bounds::positive());
      ar.target_compressibility = a->number_or("target_compressibility", ar.target_compressibility, Bounds::positive());
      ar.expected_velocity_m_per_s = a->number_or("expected_velocity_m_per_s", 0.0, Bounds::at_least(0));
      ar.max_mach = a->number_or("max_mach", ar.max_mach, Bounds::positive());
      ar.narrowest_opening_m = a->number_or("narrowest_opening_m", 0.0, Bounds::positive());
    }
    const AutoStepChoice choice = choose_time_step(units_, ar);
    units_.dt_s = choice.dt_s;
    collision_ = choice.collision;
    std::fprintf(stderr, "[fluid] %s\n", choice.reason.c_str());
  }
  check_settings(units_);
  const auto win = s.numbers("window", 4);  // x0, y0, width, height [m]
  window_.x0_m = win[0];
  window_.y0_m = win[1];
  window_.nx = static_cast<int>(std::ceil(win[2] / units_.dx_m));
  window_.ny = static_cast<int>(std::ceil(win[3] / units_.dx_m));
  if (window_.nx < 1 || window_.ny < 1 || static_cast<double>(window_.nx) * window_.ny > 5e8)
    throw protocol::SceneError("scene: key 'fluid.window' makes " + std::to_string(window_.nx) + " x " +
                               std::to_string(window_.ny) + " cells of fluid.dx_m; give a window of 1 to 5e8 cells");
  injection_rate_m2_per_s_ = s.number_or("injection_rate_m2_per_s", 0.0, Bounds::at_least(0));
  if (s.has("injection_pressure_pa")) {
    if (s.has("injection_rate_m2_per_s"))
      throw protocol::SceneError("scene: give either 'fluid.injection_rate_m2_per_s' or 'fluid.injection_pressure_pa', not both");
    injection_pressure_pa_ = s.number("injection_pressure_pa", Bounds::at_least(0));
    injection_pressure_rate_pa_per_s_ = s.number_or("injection_pressure_rate_pa_per_s", 0.0);
  }
  limits_.max_mach = s.number_or("max_mach", limits_.max_mach, Bounds::positive());
  trt_magic_ = s.number_or("trt_magic", 0.25, Bounds::positive());
  // fluid.wall_mass_radius_cells: where a moving wall's mass goes (lattice.hpp); 0 = everywhere.
  wall_mass_radius_cells_ = static_cast<int>(s.integer_or("wall_mass_radius_cells", 0, {0, 1000}));
  injection_radius_m_ = s.number_or("injection_radius_m", 0.0, Bounds::at_least(0));
  max_wall_mach_ = s.number_or("max_wall_mach", 0.1, Bounds::positive());
  if (auto slot = s.optional_section("slot")) {
    PrescribedSlot p;
    const auto a = slot->numbers("from", 2), b = slot->numbers("to", 2);
    p.from = {a[0], a[1]};
    p.to = {b[0], b[1]};
    p.opening_m = slot->number("opening_m", Bounds::positive());
    p.opening_rate_m_per_s = slot->number_or("opening_rate_m_per_s", 0.0);
    p.elements = static_cast<int>(slot->integer_or("elements", 10, {1, 1e6}));
    slot_ = p;
  }
  LatticeSettings settings{window_.nx, window_.ny, units_.tau(), false, false, collision_, trt_magic_};
  settings.wall_mass_radius_cells = wall_mass_radius_cells_;
  lattice_ = std::make_unique<Lattice>(settings);
  lattice_->solid_fraction.assign(lattice_->cells(), 1.0);
  lattice_->refresh_geometry();
  // fluid.max_wall_mach: see lattice_walls.hpp.
  walls_ = std::make_unique<LatticeWalls>(max_wall_mach_ / std::sqrt(3.0));
  rasterizer_ = std::make_unique<WallRasterizer>(window_, units_);
  // Fluid at rest at the injection pressure (pressure control) or at fluid.initial_pressure_pa
  // (rate control; e.g. the solid's priming pressure): the first walls fill with it.
  const double initial_pa = s.number_or("initial_pressure_pa", 0.0, Bounds::at_least(0));
  if (injection_pressure_pa_ && s.has("initial_pressure_pa"))
    throw protocol::SceneError("scene: 'fluid.initial_pressure_pa' is for rate control; with "
                               "'fluid.injection_pressure_pa' the fluid starts at the injection pressure");
  lattice_->initialise(units_.pressure_to_lb(injection_pressure_pa_ ? *injection_pressure_pa_ : initial_pa), 0, 0);
  injected_m2_ = 0;
  have_initial_ = false;
  std::fprintf(stderr, "[fluid] %d x %d cells of %g m, tau* = %.4f, K = %.4g Pa, c_s = %.4g m/s\n", window_.nx,
               window_.ny, units_.dx_m, units_.tau(), units_.bulk_modulus_pa(), units_.sound_speed_m_per_s());
  for (const std::string& w : check(FluidState{units_.tau()}, limits_, 0))
    std::fprintf(stderr, "[fluid] warning: %s\n", w.c_str());
  snapshot_.discard();
  fields_.reset();
  if (!request.fields_path.empty()) fields_ = std::make_unique<LatticeFields>(request.fields_path, window_, units_);
  protocol::Ack ack;
  ack.diagnostics.scalars = {{"dt_s", units_.dt_s}, {"tau", units_.tau()}, {"bulk_modulus_pa", units_.bulk_modulus_pa()}};
  return ack;
}

void FluidParticipant::apply_walls(const protocol::WallMesh& walls) {
  capped_wall_cells_ = walls_->apply((*rasterizer_)(walls), *lattice_);
}

void FluidParticipant::warn_once(const std::string& warning) {
  // A doubtful setting warns at every window it persists; the history has the numbers, so
  // each kind (the text before its first number) is printed once.
  const std::string kind = warning.substr(0, warning.find_first_of("0123456789"));
  if (!warned_.insert(kind).second) return;
  std::fprintf(stderr, "[fluid] warning: %s (printed once; the history has every window)\n", warning.c_str());
}

protocol::WallLoads FluidParticipant::loads(const protocol::WallMesh& walls) const {
  std::vector<double> pressure(walls.segments.size(), 0.0);
  std::vector<char> wetted(walls.segments.size(), 0);
  for (const ElementRegion& e : rasterizer_->geometry().elements) {
    // Fluid-fraction-weighted mean pressure of the cells inside the element (DESIGN §6).
    double sum = 0, area = 0;
    for (const CellOverlap& o : e.overlaps) {
      const int k = lattice_->slot(o.cell);
      sum += o.area_m2 * (k < 0 ? 0.0 : moments_.p[k]), area += o.area_m2;
    }
    if (area <= 0) continue;
    const double p_pa = units_.pressure_to_pa(sum / area);
    for (int side = 0; side < 2; ++side) {
      pressure[e.segment[side]] = p_pa;
      wetted[e.segment[side]] = 1;
    }
  }
  return protocol::pressure_loads(walls, pressure, wetted);
}

protocol::AdvanceResult FluidParticipant::advance(const protocol::Advance& request) {
  protocol::WallMesh walls;
  if (request.input.wall_mesh) walls = *request.input.wall_mesh;
  else if (slot_) walls = slot_->at(request.t_start_s);
  else
    throw std::runtime_error("fluid: Advance of step " + std::to_string(request.step) +
                             " carries no wall mesh and the scene gives no [fluid.slot]");
  if (request.dt_s != units_.dt_s)
    throw std::runtime_error("fluid: the coupler changed dt to " + std::to_string(request.dt_s) +
                             " s; the lattice was built for " + std::to_string(units_.dt_s) + " s");
  apply_walls(walls);
  if (!have_initial_ && !lattice_->active_cells().empty()) {
    const Rasterized& geometry = rasterizer_->geometry();
    // The balance counts changes from here: the first wetted walls' volume and what it stores
    // (a notch that starts closed holds no fluid; what first fills it was not injected).
    initial_volume_m2_ = geometry.lattice_area_m2;
    lattice_->moments(moments_);
    initial_stored_m2_ = measure(*lattice_, moments_, units_, 0.0).stored_by_compression_m2;
    have_initial_ = true;
  }
  const std::vector<int> sources =
      walls.injection_points.empty()
          ? std::vector<int>{}
          : injection_cells(lattice_->active_cells(), window_, units_.dx_m, walls.injection_points.front(),
                            injection_radius_m_);
  const int source = sources.empty() ? -1 : sources.front();
  if (injection_pressure_pa_) {
    // Pressure control: the injection cell is reset to the prescribed pressure after every
    // step; the pressure it gains is the volume injected (times K).
    lattice_->set_source({}, 0.0);
    for (std::uint32_t k = 0; k < request.n_steps; ++k) {
      lattice_->step_active();
      if (source < 0) continue;
      const double t = request.t_start_s + (k + 1) * request.dt_s;
      const double p = units_.pressure_to_lb(*injection_pressure_pa_ + injection_pressure_rate_pa_per_s_ * t);
      injected_m2_ += lattice_->impose_pressure(source, p) / d2q9::cs2 * units_.dx_m * units_.dx_m;
    }
  } else {
    if (source >= 0) lattice_->set_source(sources, units_.area_rate_to_lb(injection_rate_m2_per_s_));
    for (std::uint32_t k = 0; k < request.n_steps; ++k) lattice_->step_active();
    if (source >= 0) injected_m2_ += injection_rate_m2_per_s_ * request.dt_s * request.n_steps;
  }

  const Rasterized& geometry = rasterizer_->geometry();
  double opening = 0;
  for (const ElementRegion& e : geometry.elements)
    if (e.length_m > 0) opening = std::max(opening, e.area_m2 / e.length_m);
  lattice_->moments(moments_);
  FluidState state = measure(*lattice_, moments_, units_, opening);
  // The balance counts the volume the cells hold: where elements overlap (a junction of cracks)
  // a cell holds one cell of fluid however many elements cover it; the walls' own sum is
  // fracture_volume_m2, and the difference is reported as wall_overlap_m2.
  const double fracture = geometry.lattice_area_m2 - initial_volume_m2_;
  state.mass_balance_error_m2 = injected_m2_ - fracture - (state.stored_by_compression_m2 - initial_stored_m2_);
  state.fluid_volume_m2 = have_initial_ ? geometry.lattice_area_m2 : 0.0;
  for (const std::string& w : check(state, limits_, request.step + request.n_steps))
    warn_once(w);

  protocol::AdvanceResult r;
  r.t_end_s = request.t_start_s + request.dt_s * request.n_steps;
  r.output.wall_loads = loads(walls);
  // At the wellbore: the cells around the source, not the source cells, whose own pressure
  // carries this step's unstreamed injection and the dilatation's stress (wellbore_pressure.hpp).
  const double injection_pressure = units_.pressure_to_pa(wellbore_pressure_lb(*lattice_, sources));
  const double source_cells_pressure = units_.pressure_to_pa(source_cells_pressure_lb(*lattice_, sources));
  r.diagnostics.substeps = request.n_steps;
  double mean_lb = 0;
  for (double p : moments_.p) mean_lb += p;
  if (!moments_.p.empty()) mean_lb /= static_cast<double>(moments_.p.size());
  r.diagnostics.scalars = {{"injection_pressure_pa", injection_pressure},
                           {"source_cells_pressure_pa", source_cells_pressure},
                           {"mean_pressure_pa", units_.pressure_to_pa(mean_lb)},
                           {"max_mach", state.max_mach},
                           {"compressibility_ratio", state.compressibility_ratio},
                           {"tau", state.tau},
                           {"knudsen", state.knudsen},
                           {"cells_across", state.cells_across},
                           {"injected_m2", injected_m2_},
                           {"fracture_volume_m2", geometry.fluid_area_m2},
                           {"fracture_volume_change_m2", fracture},
                           {"lattice_volume_m2", geometry.lattice_area_m2},
                           {"wall_overlap_m2", geometry.fluid_area_m2 - geometry.lattice_area_m2},
                           {"stored_by_compression_m2", state.stored_by_compression_m2},
                           {"mass_balance_error_m2", state.mass_balance_error_m2},
                           {"wetted_cells", static_cast<double>(lattice_->active_cells().size())},
                           {"capped_wall_cells", static_cast<double>(capped_wall_cells_)}};
  if (request.write_fields) snapshot_.requested(r.t_end_s, request.repeatable);
  return r;
}

void FluidParticipant::save(Saved& s) const {
  lattice_->save(s.lattice);
  s.covered = walls_->covered();
  s.injected_m2 = injected_m2_;
  s.initial_volume_m2 = initial_volume_m2_;
  s.initial_stored_m2 = initial_stored_m2_;
  s.have_initial = have_initial_;
}

void FluidParticipant::load(const Saved& s) {
  lattice_->load(s.lattice);
  walls_->set_covered(s.covered);
  injected_m2_ = s.injected_m2;
  initial_volume_m2_ = s.initial_volume_m2;
  initial_stored_m2_ = s.initial_stored_m2;
  have_initial_ = s.have_initial;
}

void FluidParticipant::checkpoint(std::uint32_t id) {
  snapshot_.accepted();  // the coupler checkpoints an accepted state (deferred_snapshot.hpp)
  save(checkpoints_[id]);  // into the last one of this id: its storage is reused
}

void FluidParticipant::restore(std::uint32_t id) {
  auto it = checkpoints_.find(id);
  if (it == checkpoints_.end()) throw std::runtime_error("fluid: no checkpoint with id " + std::to_string(id));
  load(it->second);
}

// The restart file holds what a checkpoint holds, entry by entry (docs/reliability.md).
void FluidParticipant::write_restart(const std::string& path) {
  snapshot_.accepted();
  Saved s;
  save(s);
  protocol::StateWriter w;
  w.put_text("fluid/scene", scene_text_);
  w.put_integers("fluid/active_cells", s.lattice.active);
  w.put("fluid/populations", s.lattice.populations);
  w.put("fluid/solid_fraction", s.lattice.solid_fraction);
  w.put("fluid/wall_ux", s.lattice.wall_ux);
  w.put("fluid/wall_uy", s.lattice.wall_uy);
  w.put_integer("fluid/steps", static_cast<std::int64_t>(s.lattice.steps));
  w.put_integers("fluid/covered", s.covered);
  w.put("fluid/injected_m2", s.injected_m2);
  w.put("fluid/initial_volume_m2", s.initial_volume_m2);
  w.put("fluid/initial_stored_m2", s.initial_stored_m2);
  w.put_integer("fluid/have_initial", s.have_initial ? 1 : 0);
  w.write(path);
}

void FluidParticipant::read_restart(const std::string& path) {
  if (!lattice_) throw std::runtime_error("fluid: a restart file is read after Configure");
  const protocol::StateReader r(path);
  if (r.text("fluid/scene") != scene_text_)
    throw std::runtime_error("fluid: the restart file '" + path + "' was written with another [fluid] section than "
                             "this run's; restart with the scene the run was started with");
  Saved s;
  for (std::int64_t c : r.integers("fluid/active_cells")) s.lattice.active.push_back(static_cast<int>(c));
  s.lattice.populations = r.doubles("fluid/populations");
  s.lattice.solid_fraction = r.doubles("fluid/solid_fraction");
  s.lattice.wall_ux = r.doubles("fluid/wall_ux");
  s.lattice.wall_uy = r.doubles("fluid/wall_uy");
  s.lattice.steps = static_cast<std::uint64_t>(r.integer("fluid/steps"));
  if (s.lattice.solid_fraction.size() != static_cast<std::size_t>(lattice_->cells()))
    throw std::runtime_error("fluid: the restart file '" + path + "' holds " +
                             std::to_string(s.lattice.solid_fraction.size()) + " cells, this lattice has " +
                             std::to_string(lattice_->cells()));
  for (std::int64_t c : r.integers("fluid/covered")) s.covered.push_back(static_cast<int>(c));
  s.injected_m2 = r.scalar("fluid/injected_m2");
  s.initial_volume_m2 = r.scalar("fluid/initial_volume_m2");
  s.initial_stored_m2 = r.scalar("fluid/initial_stored_m2");
  s.have_initial = r.integer("fluid/have_initial") != 0;
  try {
    load(s);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("fluid: the restart file '" + path + "' does not hold a state of this lattice: " + e.what());
  }
}

}  // namespace hydrofrac::fluid
