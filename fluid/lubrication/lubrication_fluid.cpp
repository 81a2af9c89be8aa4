#include "fluid/lubrication/lubrication_fluid.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>

#include "hydrofrac/messages/errors.hpp"
#include "hydrofrac/messages/scene_table.hpp"
#include "hydrofrac/messages/state_file.hpp"
#include "hydrofrac/messages/wall_geometry.hpp"

namespace hydrofrac::lubrication {

using protocol::Bounds;

protocol::Ack LubricationFluid::configure(const protocol::Configure& request) {
  const auto s = protocol::SceneTable::parse(request.scene, "the scene (section sent in Configure)", "fluid");
  fluid_ = FluidProperties{};
  fluid_.density_kg_per_m3 = s.number_or("density_kg_per_m3", fluid_.density_kg_per_m3, Bounds::positive());
  if (s.has("viscosity_pa_s") && s.has("viscosity_m2_per_s"))
    throw protocol::SceneError("scene: give either 'fluid.viscosity_pa_s' or 'fluid.viscosity_m2_per_s', not both");
  fluid_.viscosity_pa_s = s.has("viscosity_m2_per_s")
                              ? s.number("viscosity_m2_per_s", Bounds::positive()) * fluid_.density_kg_per_m3
                              : s.number_or("viscosity_pa_s", fluid_.viscosity_pa_s, Bounds::positive());
  fluid_.bulk_modulus_pa = s.number_or("bulk_modulus_pa", fluid_.bulk_modulus_pa, Bounds::positive());
  fluid_.minimum_opening_m = s.number_or("minimum_opening_m", fluid_.minimum_opening_m, Bounds::positive());
  if (s.has("cavitation_pressure_pa"))
    fluid_.cavitation_pressure_pa = s.number("cavitation_pressure_pa", Bounds::between(-1e12, 1e12));
  const std::string eos = s.string_or("equation_of_state", "exponential");
  if (eos != "exponential" && eos != "linear")
    throw protocol::SceneError("scene: key 'fluid.equation_of_state' = \"" + eos +
                               "\" must be \"exponential\" (constant bulk modulus) or \"linear\" (the LB's)");
  fluid_.equation_of_state = eos == "linear" ? EquationOfState::Linear : EquationOfState::Exponential;
  if (s.has("injection_pressure_pa"))
    throw protocol::SceneError("scene: 'fluid.injection_pressure_pa' (pressure control) is not supported by "
                               "hydrofrac-lubrication; give 'fluid.injection_rate_m2_per_s'");
  injection_rate_m2_per_s_ = s.number("injection_rate_m2_per_s", Bounds::at_least(0));
  initial_pressure_pa_ = s.number_or("initial_pressure_pa", 0.0, Bounds::at_least(0));
  steps_per_window_ = static_cast<std::uint32_t>(s.integer_or("steps_per_window", 1, Bounds::between(1, 1e6)));
  coupling_plane_modulus_pa_ = s.number_or("coupling_plane_modulus_pa", 0.0, Bounds::at_least(0));
  warned_no_loads_ = false;
  compliance_ = {};
  std::string lb_only;
  for (const std::string& k : s.keys())
    for (const char* lb : {"dx_m", "window", "collision", "trt_magic", "injection_radius_m", "max_mach", "max_wall_mach",
                           "slot"})
      if (k == lb) lb_only += (lb_only.empty() ? "" : ", ") + k;
  std::fprintf(stderr,
               "[lubrication] rho %g kg/m^3, mu %g Pa s, K_f %g Pa (%s), w_min %g m, Q0 %g m^2/s, %u step(s) per window%s%s%s%s\n",
               fluid_.density_kg_per_m3, fluid_.viscosity_pa_s, fluid_.bulk_modulus_pa, eos.c_str(), fluid_.minimum_opening_m,
               injection_rate_m2_per_s_, steps_per_window_,
               coupling_plane_modulus_pa_ > 0 ? "; anticipating a straight crack's compliance (E' given)" : "",
               std::isfinite(fluid_.cavitation_pressure_pa) ? ("; lag at " + std::to_string(fluid_.cavitation_pressure_pa) + " Pa").c_str() : "",
               lb_only.empty() ? "" : "; not used here (LB keys): ", lb_only.c_str());
  state_ = {};
  checkpoints_.clear();
  initial_fill_.clear();
  protocol::Ack ack;
  ack.diagnostics.scalars = {{"bulk_modulus_pa", fluid_.bulk_modulus_pa},
                             {"viscosity_pa_s", fluid_.viscosity_pa_s},
                             {"density_kg_per_m3", fluid_.density_kg_per_m3}};
  return ack;
}

protocol::AdvanceResult LubricationFluid::advance(const protocol::Advance& request) {
  const auto wall_clock = std::chrono::steady_clock::now();
  if (!request.input.wall_mesh)
    throw std::runtime_error("lubrication: Advance of step " + std::to_string(request.step) +
                             " carries no wall mesh; this fluid needs a solid participant");
  const protocol::WallMesh& walls = *request.input.wall_mesh;
  const double window_s = request.dt_s * request.n_steps;
  CrackNetwork net = build_crack_network(walls);
  const std::size_t n = net.cells.size();
  std::vector<double> w_end(n), w_start(n);
  for (std::size_t i = 0; i < n; ++i) {
    w_end[i] = net.cells[i].opening_m;
    w_start[i] = w_end[i] - net.cells[i].opening_rate_m_per_s * window_s;
  }

  // Old masses and pressure guesses by element id; elements the fluid has not seen start empty.
  std::vector<double> mass(n, 0.0), pressure(n, 0.0);
  double known_pressure = initial_pressure_pa_, known_sum = 0;
  std::size_t known = 0;
  for (const auto& [id, c] : state_.cells) known_sum += c.pressure_pa, ++known;
  if (known) known_pressure = known_sum / static_cast<double>(known);
  if (!state_.started && initial_fill_.empty()) {
    // The fluid in the crack at the start: the first walls this fluid is given (the solid's
    // initial state), full at the initial pressure, as the LB fills its first walls. Kept
    // outside the checkpointed state, so that every iteration of the first window starts from
    // the same fluid. Not the walls moved back along their velocities: in the first window
    // those carry the solid's own start-up (a primed notch relaxing from the undeformed mesh).
    for (std::size_t i = 0; i < n; ++i) {
      const CrackCell& c = net.cells[i];
      if (c.wetted)
        initial_fill_[c.element] = fluid_.density(initial_pressure_pa_) * std::max(w_end[i], 0.0) * c.length_m;
    }
    if (initial_fill_.empty()) initial_fill_[net.cells.front().element] = 0.0;  // remembered: nothing wetted
  }
  if (!state_.started) {
    state_.initial_mass_kg_per_m = 0;
    for (const auto& [id, m] : initial_fill_) state_.initial_mass_kg_per_m += m;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const CrackCell& c = net.cells[i];
    if (!state_.started) {
      auto it = initial_fill_.find(c.element);
      mass[i] = it == initial_fill_.end() ? 0.0 : it->second;
      pressure[i] = initial_pressure_pa_;
      continue;
    }
    auto it = state_.cells.find(c.element);
    mass[i] = it == state_.cells.end() ? 0.0 : it->second.mass_kg_per_m;
    pressure[i] = it == state_.cells.end() ? known_pressure : it->second.pressure_pa;
  }
  state_.started = true;

  // The solid's response anticipated (crack_compliance.hpp): needs the loads the solid was given
  // on these walls, which the serial-implicit scheme sends.
  std::optional<OpeningResponse> response;
  if (coupling_plane_modulus_pa_ > 0) {
    const protocol::WallLoads* loads = request.input.wall_loads ? &*request.input.wall_loads : nullptr;
    if (loads && loads->segments.size() == walls.segments.size()) {
      response.emplace(loaded_pressures(net, *loads));
    } else if (!warned_no_loads_) {
      std::fprintf(stderr,
                   "[lubrication] warning: fluid.coupling_plane_modulus_pa is set but Advance of step %llu carries %s; "
                   "the solid's response is anticipated only under coupling.scheme = \"serial-implicit\"\n",
                   static_cast<unsigned long long>(request.step),
                   loads ? "loads for another wall mesh" : "no loads the solid was given");
      warned_no_loads_ = true;
    }
  }

  FlowStepResult step;
  int newton = 0, lagging = 0;
  double reynolds = 0;
  for (std::uint32_t k = 1; k <= steps_per_window_; ++k) {
    const double f = static_cast<double>(k) / steps_per_window_;
    for (std::size_t i = 0; i < n; ++i) net.cells[i].opening_m = w_start[i] + f * (w_end[i] - w_start[i]);
    if (response) response->share = f;
    step = cubic_law_step(net, fluid_, mass, pressure, injection_rate_m2_per_s_, window_s / steps_per_window_,
                          request.step, response ? &*response : nullptr);
    mass = step.mass_kg_per_m;
    pressure = step.pressure_pa;
    newton = std::max(newton, step.iterations);
    reynolds = std::max(reynolds, step.max_reynolds);
    lagging = step.lagging_cells;
  }
  state_.injected_kg_per_m += fluid_.density_kg_per_m3 * injection_rate_m2_per_s_ * window_s;

  // Loads: each wetted cell's pressure on both faces.
  std::vector<double> seg_pressure(walls.segments.size(), 0.0);
  std::vector<char> seg_wetted(walls.segments.size(), 0);
  State next{true, state_.initial_mass_kg_per_m, state_.injected_kg_per_m, {}};
  double total_mass = 0, volume = 0, compression = 0, p_injection = 0, p_sum = 0, wetted_length = 0, front = 0;
  double min_opening = INFINITY;
  std::size_t wetted = 0;
  const protocol::Point& source = walls.injection_points.front();
  for (std::size_t i = 0; i < n; ++i) {
    const CrackCell& c = net.cells[i];
    next.cells[c.element] = {mass[i], pressure[i]};
    total_mass += mass[i];
    if (!c.wetted) continue;
    for (int side = 0; side < 2; ++side) {
      seg_pressure[static_cast<std::size_t>(c.face[side])] = pressure[i];
      seg_wetted[static_cast<std::size_t>(c.face[side])] = 1;
    }
    const double stored = std::max(c.opening_m, 0.0) * c.length_m;
    volume += stored;
    compression += (fluid_.density(pressure[i]) / fluid_.density_kg_per_m3 - 1.0) * stored;
    p_injection += c.source_share * pressure[i];
    p_sum += pressure[i] * c.length_m;
    wetted_length += c.length_m;
    front = std::max(front, std::hypot(c.x - source.x, c.y - source.y) + 0.5 * c.length_m);
    min_opening = std::min(min_opening, c.opening_m);
    ++wetted;
  }
  state_ = std::move(next);

  protocol::AdvanceResult result;
  result.t_end_s = request.t_start_s + window_s;
  result.output.wall_loads = protocol::pressure_loads(walls, seg_pressure, seg_wetted);
  result.diagnostics.substeps = steps_per_window_;
  result.diagnostics.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_clock).count();
  const double rho0 = fluid_.density_kg_per_m3;
  result.diagnostics.scalars = {
      {"injection_pressure_pa", p_injection},
      {"mean_pressure_pa", wetted_length > 0 ? p_sum / wetted_length : 0.0},
      {"fracture_volume_m2", volume},
      {"injected_m2", state_.injected_kg_per_m / rho0},
      {"stored_by_compression_m2", compression},
      // Fluid mass now minus the mass at the start and the mass injected, as volume at rho_0.
      {"mass_balance_error_m2", (total_mass - state_.initial_mass_kg_per_m - state_.injected_kg_per_m) / rho0},
      {"wetted_cells", static_cast<double>(wetted)},
      {"wetted_length_m", wetted_length},
      {"front_distance_m", front},
      {"min_opening_m", std::isfinite(min_opening) ? min_opening : 0.0},
      {"max_reynolds", reynolds},
      {"newton_iterations", static_cast<double>(newton)},
      {"lagging_cells", static_cast<double>(lagging)}};
  return result;
}

OpeningResponse LubricationFluid::loaded_pressures(const CrackNetwork& net, const protocol::WallLoads& loads) {
  std::vector<std::uint32_t> wetted;
  for (const CrackCell& c : net.cells)
    if (c.wetted) wetted.push_back(c.element);
  // The compliance of the wetted cells, kept while they stay the same (between insertions).
  if (wetted != compliance_.elements) compliance_ = straight_crack_compliance(net, coupling_plane_modulus_pa_);
  OpeningResponse r;
  r.compliance_m_per_pa = &compliance_.compliance_m_per_pa;
  r.loaded_pressure_pa.assign(net.cells.size(), 0.0);
  bool any_wetted = false;
  for (const protocol::SegmentLoad& sl : loads.segments) any_wetted = any_wetted || sl.wetted;
  for (std::size_t i = 0; i < net.cells.size(); ++i) {
    const CrackCell& c = net.cells[i];
    if (!any_wetted) {
      // No wetted load: the solid stood under its own priming pressure (solid.loading), which
      // the shipped scenes give as the fluid's initial pressure too.
      r.loaded_pressure_pa[i] = initial_pressure_pa_;
      continue;
    }
    double sum = 0;
    int count = 0;
    for (int side = 0; side < 2; ++side) {
      const protocol::SegmentLoad& sl = loads.segments[static_cast<std::size_t>(c.face[side])];
      if (sl.wetted) sum += sl.pressure_pa, ++count;
    }
    r.loaded_pressure_pa[i] = count ? sum / count : 0.0;  // a dry face: the solid got no pressure there
  }
  return r;
}

void LubricationFluid::checkpoint(std::uint32_t id) { checkpoints_[id] = state_; }

void LubricationFluid::restore(std::uint32_t id) {
  auto it = checkpoints_.find(id);
  if (it == checkpoints_.end())
    throw std::runtime_error("lubrication: no checkpoint with id " + std::to_string(id));
  state_ = it->second;
}

void LubricationFluid::write_restart(const std::string& path) {
  protocol::StateWriter w;
  std::vector<std::int64_t> ids;
  std::vector<double> mass, pressure;
  for (const auto& [id, c] : state_.cells) ids.push_back(id), mass.push_back(c.mass_kg_per_m), pressure.push_back(c.pressure_pa);
  w.put("lubrication/started", state_.started ? 1.0 : 0.0);
  w.put("lubrication/initial_mass_kg_per_m", state_.initial_mass_kg_per_m);
  w.put("lubrication/injected_kg_per_m", state_.injected_kg_per_m);
  w.put_integers("lubrication/elements", std::span<const std::int64_t>(ids));
  w.put("lubrication/mass_kg_per_m", std::span<const double>(mass));
  w.put("lubrication/pressure_pa", std::span<const double>(pressure));
  w.write(path);
}

void LubricationFluid::read_restart(const std::string& path) {
  const protocol::StateReader r(path);
  State s;
  s.started = r.scalar("lubrication/started") != 0;
  s.initial_mass_kg_per_m = r.scalar("lubrication/initial_mass_kg_per_m");
  s.injected_kg_per_m = r.scalar("lubrication/injected_kg_per_m");
  const auto ids = r.integers("lubrication/elements");
  const auto mass = r.doubles("lubrication/mass_kg_per_m");
  const auto pressure = r.doubles("lubrication/pressure_pa");
  if (mass.size() != ids.size() || pressure.size() != ids.size())
    throw std::runtime_error("lubrication: restart file " + path + " has " + std::to_string(ids.size()) +
                             " elements but " + std::to_string(mass.size()) + " masses and " +
                             std::to_string(pressure.size()) + " pressures");
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (ids[i] < 0 || ids[i] > 0xffffffffLL)
      throw std::runtime_error("lubrication: restart file " + path + " names element id " + std::to_string(ids[i]));
    s.cells[static_cast<std::uint32_t>(ids[i])] = {mass[i], pressure[i]};
  }
  state_ = std::move(s);
}

}  // namespace hydrofrac::lubrication
