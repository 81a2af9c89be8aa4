#include "hydrofrac/solid/solid_participant.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>

#include "hydrofrac/messages/state_file.hpp"
#include "hydrofrac/messages/wall_geometry.hpp"
#include "hydrofrac/solid/crack_front.hpp"
#include "hydrofrac/solid/crack_measures.hpp"
#include "hydrofrac/solid/linear_static_solve.hpp"

namespace hydrofrac::solid {

namespace {
constexpr double kHugeResidual = 1e300;
}

void SolidParticipant::rebuild() {
  built_ = build_model(scene_);
  inserted_.clear();
  published_.clear();
  find_connected();
  // Length of the interior facets of each fracture law: the share a crack path is compared with.
  const SolidModel& m = *built_.model;
  facet_length_by_law_.assign(scene_.fracture_names.size(), 0.0);
  for (int f = 0; f < static_cast<int>(m.topology().facets().size()); ++f) {
    const auto& facet = m.topology().facets()[f];
    if (facet.boundary()) continue;
    facet_length_by_law_[m.facet_properties(f)] +=
        (m.mesh().nodes[facet.origin_nodes[1]] - m.mesh().nodes[facet.origin_nodes[0]]).norm();
  }
}

double SolidParticipant::dr_step(double dt_s, std::uint32_t substeps) const {
  // eq. 27: n_sc = dt / dt_dr, so the DR step is the fluid step over the sub-step count.
  return dt_s / std::max<std::uint32_t>(substeps, 1);
}

protocol::Ack SolidParticipant::configure(const protocol::Configure& request) {
  const auto section = protocol::SceneTable::parse(request.scene, "the scene (section sent in Configure)", "solid");
  scene_ = read_solid_scene(section);
  scene_text_ = request.scene;
  rebuild();
  dt_s_ = request.dt_s;
  const double stable = scene_.newton ? INFINITY : built_.model->stable_time_step();
  // substeps 0 ("auto"): the least count whose DR step is at most 0.9 of the stable step (the
  // margin for the cohesive elements' stiffness that insertion adds, which lowers it).
  substeps_ = request.substeps ? request.substeps
                               : static_cast<std::uint32_t>(std::max(1.0, std::ceil(dt_s_ / (0.9 * stable))));
  RelaxationSettings rs = scene_.relaxation;
  rs.dt_s = dr_step(dt_s_, substeps_);
  // With mass scaling make_solver (below) scales the masses to hold the step, or stops past the cap.
  if (rs.dt_s > stable && !scene_.mass_scaling) {
    std::ostringstream os;
    os << "the DR step dt / n_sc = " << dt_s_ << " s / " << substeps_ << " = " << rs.dt_s
       << " s is above the stable step " << stable << " s of this mesh; raise coupling.substeps to at least "
       << static_cast<long long>(std::ceil(dt_s_ / stable)) << " or lower run.dt_s";
    if (scene_.settings.contact_stiffness_pa_per_m > 0)
      os << " (the contact penalty solid.contact_stiffness_pa_per_m = " << scene_.settings.contact_stiffness_pa_per_m
         << " Pa/m enters the stable step: a smaller one allows a larger step)";
    throw std::invalid_argument(os.str());
  }
  if (scene_.start_in_equilibrium) {
    // The notch at rest under the priming pressure: the fluid then fills it at that pressure
    // (fluid.initial_pressure_pa) instead of chasing a crack that is still opening.
    SolidModel& m = *built_.model;
    for (int i : connected_interfaces()) m.interfaces()[i].pressure_pa = scene_.initial_pressure_pa;
    if (built_.path_interfaces.empty()) {
      m.u = solve_linear_static(m);
    } else {
      // Cohesive paths carry load through their penalty branch: not a linear solve, a Newton
      // solve (below the strength the paths are linear springs, so it converges), whichever
      // solver the windows use.
      NewtonSolver initial(m, scene_.newton_settings);
      const RelaxationResult r = initial.solve(scene_.newton_tolerance);
      if (!r.converged)
        throw std::runtime_error("solid: the initial equilibrium with the cohesive paths did not converge (residual " +
                                 std::to_string(r.residual) + ")");
      m.commit();
    }
    m.v.setZero();
  }
  initial_volume_m2_ = crack_volume();
  volume_start_s_ = request.start_time_s;
  controlled_pressure_pa_ = scene_.initial_pressure_pa;
  make_solver(dt_s_, substeps_);
  snapshot_.discard();
  fields_.reset();
  fields_path_ = request.fields_path;
  time_s_ = request.start_time_s;
  if (!request.fields_path.empty()) {
    fields_ = std::make_unique<SolidFields>(request.fields_path);
    fields_->write(request.start_time_s, *built_.model);
  }
  protocol::Ack ack;
  ack.output.wall_mesh = wall_mesh();
  ack.diagnostics = diagnostics(0.0, 0, 0, 0.0);
  ack.diagnostics.scalars.push_back({"substeps", static_cast<double>(substeps_)});
  return ack;
}

void SolidParticipant::find_connected() {
  const SolidModel& m = *built_.model;
  const auto& topo = m.topology();
  // Breadth-first over interface elements sharing an end node (input numbering).
  std::map<int, std::vector<int>> by_node;
  for (int i = 0; i < static_cast<int>(m.interfaces().size()); ++i)
    for (int n : topo.facets()[m.interfaces()[i].facet].origin_nodes) by_node[n].push_back(i);
  // One breadth-first pass from each notch not yet reached: their union is the connected crack,
  // their count the number of separate cracks (1 once cracks from all flaws have met).
  // A pre-inserted path interface is part of the crack once its accepted traction has reached
  // the strength at a point (the law's history starts there: ppr_law.cpp); until then the
  // breadth-first pass goes around it.
  std::set<int> dormant;
  for (int i : built_.path_interfaces) {
    bool active = false;
    for (const CohesiveHistory& h : m.interfaces()[i].history)
      active = active || h.failed || h.max_normal_m > 0 || h.max_tangential_m > 0;
    if (!active) dormant.insert(i);
  }
  activated_paths_ = built_.path_interfaces.size() - dormant.size();
  crack_groups_ = 0;
  std::set<int> reached(dormant);
  for (int start : built_.notch_interfaces) {
    if (!reached.insert(start).second) continue;
    ++crack_groups_;
    std::vector<int> todo{start};
    while (!todo.empty()) {
      const int i = todo.back();
      todo.pop_back();
      for (int n : topo.facets()[m.interfaces()[i].facet].origin_nodes)
        for (int j : by_node[n])
          if (reached.insert(j).second) todo.push_back(j);
    }
  }
  for (int i : dormant) reached.erase(i);
  connected_.assign(reached.begin(), reached.end());
}

void SolidParticipant::apply_pressures(const protocol::Advance& request) {
  SolidModel& m = *built_.model;
  for (InterfaceElement& ie : m.interfaces()) ie.pressure_pa = ie.shear_pa = 0;
  // Until the fluid wets some wall (a notch that starts closed holds no lattice cell), the
  // prescribed priming pressure acts: it opens the notch so that the fluid can enter.
  bool wetted = false;
  if (request.input.wall_loads)
    for (const auto& seg : request.input.wall_loads->segments) wetted = wetted || seg.wetted;
  if (scene_.volume_rate_m2_per_s > 0 && wetted)
    throw std::runtime_error("solid: solid.loading.volume_rate_m2_per_s controls the crack's volume, but a fluid sends "
                             "wetted wall loads: drop the key, or the [fluid] section");
  if (wetted) {
    const protocol::WallLoads& loads = *request.input.wall_loads;
    if (loads.topology_version != published_version_ && loads.segments.size() != published_.size())
      throw std::runtime_error("solid: wall loads for topology version " + std::to_string(loads.topology_version) +
                               " do not match the last published wall mesh (version " +
                               std::to_string(published_version_) + ", " + std::to_string(published_.size()) +
                               " segments)");
    // The loads follow the segment order of the wall mesh the fluid saw; interface ids are
    // stable, so new interfaces simply carry no pressure until the fluid has seen them.
    std::vector<double> sum(m.interfaces().size(), 0.0), shear(m.interfaces().size(), 0.0);
    std::vector<int> count(m.interfaces().size(), 0);
    for (std::size_t s = 0; s < loads.segments.size() && s < published_.size(); ++s) {
      if (!loads.segments[s].wetted) continue;
      const auto [interface, side] = published_[s];
      sum[interface] += loads.segments[s].pressure_pa;
      // Segment shear acts along n1 -> n2: face 0 was published b -> a (against the
      // interface tangent), face 1 a -> b (along it).
      shear[interface] += side == 0 ? -loads.segments[s].shear_pa : loads.segments[s].shear_pa;
      ++count[interface];
    }
    for (std::size_t i = 0; i < sum.size(); ++i)
      if (count[i]) {
        m.interfaces()[i].pressure_pa = sum[i] / count[i];
        m.interfaces()[i].shear_pa = shear[i] / count[i];
      }
    return;
  }
  const double p = scene_.volume_rate_m2_per_s > 0
                       ? controlled_pressure_pa_
                       : scene_.initial_pressure_pa + scene_.pressure_rate_pa_per_s * request.t_start_s;
  for (int i : connected_interfaces()) m.interfaces()[i].pressure_pa = p;
}

double SolidParticipant::crack_volume() const {
  const SolidModel& m = *built_.model;
  return m.unit_pressure_load(connected_).dot(m.u);
}

int SolidParticipant::insert_at_strength(std::uint64_t step) {
  SolidModel& m = *built_.model;
  int inserted = 0;
  if (!built_.path_interfaces.empty()) find_connected();  // path interfaces that reached strength
  if (!scene_.insertion_enabled) return 0;
  // One insertion pass per window: the facets at the largest ratio above strength; the next
  // window's sub-steps relax them (the schedule's form of the insert-relax loop).
  // Restricted to the connected crack, only the facets at its nodes can break: their tractions
  // alone are computed (over all 3e4 facets of kgd_verification the check took a quarter of
  // the solid's time once the DR ran at its stable step; docs/performance.md).
  std::vector<int> at_crack;
  if (scene_.connected_insertion_only)
    at_crack = crack_candidate_facets(m, connected_interfaces(),
                                      scene_.front_insertion_only ? CrackFacets::Front : CrackFacets::Connected,
                                      scene_.max_tip_kink_deg);
  std::vector<FacetCandidate> over =
      facets_at_strength(m, 1.0, scene_.insertion.traction, scene_.connected_insertion_only ? &at_crack : nullptr);
  if (!over.empty()) {
    const double cut = over.front().ratio * (1.0 - scene_.insertion.simultaneous);
    for (const FacetCandidate& c : over) {
      if (c.ratio < cut) break;
      m.insert_interface(c.facet);
      inserted_.push_back(c.facet);
      ++inserted;
    }
    try {
      if (scene_.mass_scaling && dr_) check_added_mass();
      solver_model_changed();
    } catch (const std::invalid_argument&) {
      // The new cohesive elements' penalty stiffness lowers the stable step (the stability
      // matrix's stiff inclusions met it): the user needs the sub-step count, not the step.
      const double stable = m.stable_time_step();
      std::ostringstream os;
      os << "after inserting " << inserted << " interface elements at step " << step
         << " the stable DR step of the mesh fell to " << stable << " s, below dt / n_sc = " << dt_s_ << " s / "
         << substeps_ << " = " << dr_step(dt_s_, substeps_) << " s (the cohesive elements' initial stiffness enters"
         << " it); raise coupling.substeps to at least " << static_cast<long long>(std::ceil(dt_s_ / stable))
         << " or lower run.dt_s";
      throw std::runtime_error(os.str());
    }
    find_connected();
  }
  return inserted;
}

protocol::AdvanceResult SolidParticipant::advance(const protocol::Advance& request) {
  SolidModel& m = *built_.model;
  if (request.dt_s != dt_s_ || request.substeps != substeps_) {
    // A scheme may change the window; the DR step must stay stable.
    dt_s_ = request.dt_s;
    substeps_ = request.substeps;
    make_solver(dt_s_, substeps_);
  }
  apply_pressures(request);
  // A window the coupler may repeat must answer the same after a Restore (docs/protocol.md):
  // the Newton solver's kept factorisation would carry the earlier iterations into it.
  if (newton_ && request.repeatable) newton_->forget_kept_factorization();
  const NewtonStatistics newton_before = newton_ ? newton_->statistics() : NewtonStatistics{};
  int inserted = request.repeatable ? insert_at_strength(request.step) : 0;
  const Eigen::VectorXd u_start = m.u;
  RelaxationResult r = equilibrate(request);
  m.commit();
  // Under the explicit schemes the insertion pass follows the window's relaxation; a window an
  // implicit scheme may repeat takes it from the window's start state instead (before the
  // relaxation), so that every iteration of the window inserts the same facets and the answer
  // stays a continuous function of the loads (docs/coupling.md, "topology").
  if (!request.repeatable) {
    inserted = insert_at_strength(request.step);
    // The quasi-static solver runs the insert-relax loop inside the window (PHYSICS §2):
    // re-equilibrate after each pass, until a pass inserts nothing or the pass limit; the
    // window always ends in equilibrium.
    for (int pass = 1, more = inserted; newton_ && more > 0; ++pass) {
      const RelaxationResult again = equilibrate(request);
      r.iterations += again.iterations;
      r.residual = again.residual;
      m.commit();
      if (pass >= scene_.insertion.max_passes) break;
      more = insert_at_strength(request.step);
      inserted += more;
      if (scene_.newton_settings.trace && more > 0)
        std::fprintf(stderr, "[solid] window %llu: insertion pass %d inserted %d\n",
                     static_cast<unsigned long long>(request.step), pass + 1, more);
    }
  }
  if (newton_) {
    const NewtonStatistics& now = newton_->statistics();
    window_modified_tangents_ = now.modified_tangents - newton_before.modified_tangents;
    window_factorizations_ = now.factorizations + now.pivoted_factorizations - newton_before.factorizations -
                             newton_before.pivoted_factorizations;
    window_krylov_products_ = now.krylov_iterations - newton_before.krylov_iterations;
  }
  double pressure = 0;
  int loaded = 0;
  for (const InterfaceElement& ie : m.interfaces())
    if (ie.pressure_pa > 0) pressure += ie.pressure_pa, ++loaded;
  protocol::AdvanceResult result;
  result.t_end_s = request.t_start_s + request.dt_s * request.n_steps;
  result.output.wall_mesh = wall_mesh(&u_start, request.dt_s * request.n_steps);
  result.diagnostics = diagnostics(r.residual, static_cast<std::uint32_t>(r.iterations), inserted,
                                   loaded ? pressure / loaded : 0.0);
  result.diagnostics.converged = r.residual <= request.tolerance;
  time_s_ = result.t_end_s;
  if (request.write_fields) snapshot_.requested(result.t_end_s, request.repeatable);
  return result;
}

protocol::WallMesh SolidParticipant::wall_mesh(const Eigen::VectorXd* u_start, double window_s) {
  const SolidModel& m = *built_.model;
  protocol::WallMesh mesh;
  mesh.topology_version = m.topology_version() + activated_paths_;
  published_.clear();
  std::vector<char> listed(m.mesh().node_count(), 0);  // nodes in the order the segments meet them
  auto node = [&](int n) {
    if (!listed[n]) {
      listed[n] = 1;
      const Vec2 x = m.mesh().nodes[n] + Vec2(m.u[2 * n], m.u[2 * n + 1]);
      // A node duplicated in this window has no start position: it keeps the model's velocity.
      const bool averaged = u_start && window_s > 0 && 2 * n + 1 < u_start->size();
      const double vx = averaged ? (m.u[2 * n] - (*u_start)[2 * n]) / window_s : m.v[2 * n];
      const double vy = averaged ? (m.u[2 * n + 1] - (*u_start)[2 * n + 1]) / window_s : m.v[2 * n + 1];
      mesh.nodes.push_back({static_cast<std::uint32_t>(n), x.x(), x.y(), vx, vy});
    }
    return static_cast<std::uint32_t>(n);
  };
  for (int i : connected_interfaces()) {
    const InterfaceNodes n = m.interface_nodes(i);
    // Fluid on the left of n1 -> n2: face 0's triangle lies left of a -> b, so face 0 runs
    // b -> a; face 1's triangle lies right of a -> b, so face 1 runs a -> b.
    mesh.segments.push_back({node(n.face0[1]), node(n.face0[0]), static_cast<std::uint32_t>(i), 0});
    published_.emplace_back(i, 0);
    mesh.segments.push_back({node(n.face1[0]), node(n.face1[1]), static_cast<std::uint32_t>(i), 1});
    published_.emplace_back(i, 1);
  }
  mesh.injection_points.push_back({scene_.injection_point.x(), scene_.injection_point.y()});
  published_version_ = mesh.topology_version;
  return mesh;
}

protocol::Diagnostics SolidParticipant::diagnostics(double residual, std::uint32_t substeps, int inserted,
                                                    double pressure) const {
  const SolidModel& m = *built_.model;
  double length = 0, max_opening = 0, wellbore = 0, nearest = INFINITY;
  std::vector<double> length_by_law(scene_.fracture_names.size(), 0.0);
  // Tip-to-tip span along the first notch: the crack's length for a KGD (crack_length_m sums
  // every inserted element, branches and closed ones too). The traction-free span counts only
  // the elements failed at every Gauss point: the two bracket the cohesive zone, inside which
  // an LEFM crack of the same compliance has its tip (docs/solid.md).
  const Vec2 axis = scene_.notches.empty() ? Vec2(1, 0) : (scene_.notches[0].b - scene_.notches[0].a).normalized();
  double lo = INFINITY, hi = -INFINITY, free_lo = INFINITY, free_hi = -INFINITY;
  for (int i : connected_interfaces()) {
    const InterfaceElement& ie = m.interfaces()[i];
    length_by_law[m.facet_properties(ie.facet)] += ie.geometry.length_m;
    const bool traction_free = std::all_of(ie.history.begin(), ie.history.end(), [](const CohesiveHistory& h) { return h.failed; });
    for (int end : m.topology().facets()[ie.facet].origin_nodes) {
      const double s = m.mesh().nodes[end].dot(axis);
      lo = std::min(lo, s), hi = std::max(hi, s);
      if (traction_free) free_lo = std::min(free_lo, s), free_hi = std::max(free_hi, s);
    }
    const InterfaceNodes n = m.interface_nodes(i);
    std::array<Vec2, 4> d;
    const int ids[4] = {n.face0[0], n.face0[1], n.face1[0], n.face1[1]};
    for (int k = 0; k < 4; ++k) d[k] = Vec2(m.u[2 * ids[k]], m.u[2 * ids[k] + 1]);
    const double opening = mid_separation(ie.geometry, d)[0];
    length += ie.geometry.length_m;
    max_opening = std::max(max_opening, opening);
    const Vec2 mid = 0.5 * (m.mesh().nodes[n.face0[0]] + m.mesh().nodes[n.face0[1]]);
    const double dist = (mid - scene_.injection_point).norm();
    if (dist < nearest) nearest = dist, wellbore = opening;
  }
  // The traction-free span without the facet's step: where the opening falls through the law's
  // final opening delta_n, interpolated between facet ends (crack_measures.hpp); the law of the
  // crack's first element (a KGD's crack has one).
  const std::vector<int>& crack = connected_interfaces();
  const double delta_n =
      crack.empty() ? 0.0 : m.fracture_properties(m.facet_properties(m.interfaces()[crack.front()].facet)).normal_final_width_m();
  const double critical_span = crack.empty() ? 0.0 : opening_level_span(m, crack, scene_.injection_point, axis, delta_n);
  // Kinetic energy of the DR pseudo-dynamics (per unit thickness): the stability matrix checks
  // it stays bounded (docs/stability.md).
  const double kinetic_j = 0.5 * m.v.dot(m.mass().cwiseProduct(m.v));
  protocol::Diagnostics d;
  d.residual = std::isfinite(residual) ? residual : kHugeResidual;
  d.substeps = substeps;
  d.scalars = {{"crack_length_m", length},
               {"crack_span_m", hi > lo ? hi - lo : 0.0},
               {"traction_free_span_m", free_hi > free_lo ? free_hi - free_lo : 0.0},
               {"critical_opening_span_m", critical_span},
               {"max_opening_m", max_opening},
               {"wellbore_opening_m", wellbore},
               {"crack_pressure_pa", pressure},
               {"interfaces", static_cast<double>(m.interfaces().size())},
               {"crack_groups", static_cast<double>(crack_groups_)},
               {"inserted", static_cast<double>(inserted)},
               {"dr_step_s", dr_ ? dr_->time_step() : 0.0},
               {"newton_modified_tangents", static_cast<double>(window_modified_tangents_)},
               {"newton_factorizations", static_cast<double>(window_factorizations_)},
               {"newton_krylov_products", static_cast<double>(window_krylov_products_)},
               {"kinetic_energy_j_per_m", kinetic_j}};
  if (m.mass_scaling_step_s() > 0) d.scalars.push_back({"added_mass_fraction", m.added_mass_fraction()});
  // The crack's volume in the solid's own (small-strain) kinematics, the integral of the
  // opening over the connected crack; a fluid that fills the deformed faces measures their
  // enclosed area instead, which differs by the faces' stretch — 1.5 % in the soft gel of
  // kgd_verification (p / E' ~ 2 %), where the linear reference's volume is this one.
  d.scalars.push_back({"crack_volume_m2", connected_.empty() ? 0.0 : crack_volume()});
  // Where the crack runs: its length on each fracture law (matrix, contacts, discontinuities,
  // minerals) next to that law's share of all interior facets.
  for (std::size_t k = 0; k < length_by_law.size(); ++k) {
    d.scalars.push_back({"crack_by_law_m/" + scene_.fracture_names[k], length_by_law[k]});
    d.scalars.push_back({"facets_by_law_m/" + scene_.fracture_names[k], facet_length_by_law_[k]});
  }
  return d;
}

SolidParticipant::Saved SolidParticipant::save() const {
  const SolidModel& m = *built_.model;
  Saved s{inserted_, m.u, m.v, {}, {}, published_, published_version_, dt_s_, substeps_, dr_ ? dr_->damping_per_s() : 0.0, time_s_};
  for (const InterfaceElement& ie : m.interfaces()) {
    s.history.push_back(ie.history);
    s.pressure.push_back(ie.pressure_pa);
  }
  return s;
}

void SolidParticipant::load(const Saved& s) {
  // Topology changes are replayed: rebuild from the scene and insert the same facets in order,
  // which gives the same node and interface numbering.
  rebuild();
  SolidModel& m = *built_.model;
  for (int f : s.inserted) m.insert_interface(f);
  inserted_ = s.inserted;
  find_connected();
  if (s.u.size() != m.u.size() || s.v.size() != m.v.size() || s.history.size() != m.interfaces().size() ||
      s.pressure.size() != m.interfaces().size())
    throw std::runtime_error("solid: the saved state (" + std::to_string(s.u.size() / 2) + " nodes, " +
                             std::to_string(s.history.size()) + " interface elements) does not fit the scene's mesh "
                             "after replaying its insertions (" + std::to_string(m.u.size() / 2) + " nodes, " +
                             std::to_string(m.interfaces().size()) + "): was it written with another scene?");
  m.u = s.u;
  m.v = s.v;
  for (std::size_t i = 0; i < m.interfaces().size(); ++i) {
    m.interfaces()[i].history = m.interfaces()[i].trial = s.history[i];
    m.interfaces()[i].pressure_pa = s.pressure[i];
  }
  if (!built_.path_interfaces.empty()) find_connected();  // which path interfaces had joined
  if (scene_.volume_rate_m2_per_s > 0 && !connected_.empty())
    controlled_pressure_pa_ = m.interfaces()[connected_.front()].pressure_pa;  // the found pressure, carried
  published_ = s.published;
  published_version_ = s.published_version;
  dt_s_ = s.dt_s;
  substeps_ = s.substeps;
  make_solver(dt_s_, substeps_);
  if (dr_) dr_->set_damping_per_s(s.dr_damping_per_s);
  time_s_ = s.time_s;
}

void SolidParticipant::checkpoint(std::uint32_t id) {
  snapshot_.accepted();  // the coupler checkpoints an accepted state (deferred_snapshot.hpp)
  checkpoints_[id] = save();
}

void SolidParticipant::restore(std::uint32_t id) {
  auto it = checkpoints_.find(id);
  if (it == checkpoints_.end()) throw std::runtime_error("solid: no checkpoint with id " + std::to_string(id));
  load(it->second);
}

// The restart file holds what a checkpoint holds, entry by entry (docs/reliability.md).
void SolidParticipant::write_restart(const std::string& path) {
  snapshot_.accepted();
  // The file does not hold the Newton solver's kept factorisation ("krylov"): dropped here too,
  // so that this run and one restarted from the file continue alike, bit for bit.
  if (newton_) newton_->forget_kept_factorization();
  const Saved s = save();
  protocol::StateWriter w;
  w.put_text("solid/scene", scene_text_);
  w.put_integers("solid/inserted", s.inserted);
  w.put("solid/u", s.u);
  w.put("solid/v", s.v);
  std::vector<double> history;
  for (const auto& points : s.history)
    for (const CohesiveHistory& h : points) history.insert(history.end(), {h.max_normal_m, h.max_tangential_m, h.failed ? 1.0 : 0.0});
  w.put("solid/cohesive_history", history);
  w.put("solid/pressure_pa", s.pressure);
  std::vector<std::int64_t> published;
  for (const auto& [interface, side] : s.published) published.insert(published.end(), {interface, side});
  w.put_integers("solid/published", published);
  w.put_integer("solid/published_version", static_cast<std::int64_t>(s.published_version));
  w.put("solid/dt_s", s.dt_s);
  w.put_integer("solid/substeps", s.substeps);
  w.put("solid/dr_damping_per_s", s.dr_damping_per_s);
  w.put("solid/time_s", s.time_s);
  // Volume control's reference (the start state's volume and time), so that V(t) continues.
  w.put("solid/volume_control", std::vector<double>{initial_volume_m2_, volume_start_s_});
  w.write(path);
}

void SolidParticipant::read_restart(const std::string& path) {
  if (!built_.model) throw std::runtime_error("solid: a restart file is read after Configure");
  const protocol::StateReader r(path);
  if (r.text("solid/scene") != scene_text_)
    throw std::runtime_error("solid: the restart file '" + path + "' was written with another [solid] section than "
                             "this run's; restart with the scene the run was started with");
  Saved s;
  for (std::int64_t f : r.integers("solid/inserted")) s.inserted.push_back(static_cast<int>(f));
  s.u = r.vector("solid/u");
  s.v = r.vector("solid/v");
  const std::vector<double> history = r.doubles("solid/cohesive_history");
  constexpr std::size_t kPer = 3 * kInterfacePoints;
  if (history.size() % kPer != 0)
    throw std::runtime_error("solid: the restart file '" + path + "' has a cohesive history of " +
                             std::to_string(history.size()) + " numbers, not a multiple of " + std::to_string(kPer));
  for (std::size_t i = 0; i < history.size(); i += kPer) {
    std::array<CohesiveHistory, kInterfacePoints> points;
    for (int k = 0; k < kInterfacePoints; ++k)
      points[k] = {history[i + 3 * k], history[i + 3 * k + 1], history[i + 3 * k + 2] != 0};
    s.history.push_back(points);
  }
  s.pressure = r.doubles("solid/pressure_pa");
  const std::vector<std::int64_t> published = r.integers("solid/published");
  for (std::size_t i = 0; i + 1 < published.size(); i += 2)
    s.published.emplace_back(static_cast<int>(published[i]), static_cast<int>(published[i + 1]));
  s.published_version = static_cast<std::uint64_t>(r.integer("solid/published_version"));
  s.dt_s = r.scalar("solid/dt_s");
  s.substeps = static_cast<std::uint32_t>(r.integer("solid/substeps"));
  s.dr_damping_per_s = r.scalar("solid/dr_damping_per_s");
  s.time_s = r.scalar("solid/time_s");
  // Files from before volume control have no entry; a run under volume control needs it.
  const std::vector<double> volume_control =
      r.has("solid/volume_control") ? r.doubles("solid/volume_control") : std::vector<double>{};
  if (scene_.volume_rate_m2_per_s > 0 && volume_control.size() != 2)
    throw std::runtime_error("solid: the restart file '" + path + "' has " + std::to_string(volume_control.size()) +
                             " numbers under solid/volume_control, not the 2 a volume-controlled run needs");
  load(s);
  if (volume_control.size() == 2) initial_volume_m2_ = volume_control[0], volume_start_s_ = volume_control[1];
  // The field file Configure opened starts with the restored state, not the scene's initial one.
  if (fields_) {
    fields_.reset();
    fields_ = std::make_unique<SolidFields>(fields_path_);
    fields_->write(time_s_, *built_.model);
  }
}

void SolidParticipant::make_solver(double dt_s, std::uint32_t substeps) {
  SolidModel& m = *built_.model;
  if (scene_.newton) {
    newton_ = std::make_unique<NewtonSolver>(m, scene_.newton_settings);
    return;
  }
  RelaxationSettings rs = scene_.relaxation;
  rs.dt_s = dr_step(dt_s, substeps);
  if (scene_.mass_scaling) scale_masses(rs.dt_s);
  dr_ = std::make_unique<DynamicRelaxation>(m, rs);
}

void SolidParticipant::scale_masses(double dr_step_s) {
  SolidModel& m = *built_.model;
  m.scale_masses_to_step(dr_step_s);
  check_added_mass();
}

void SolidParticipant::check_added_mass() const {
  // Mass scaling is for the few stiff nodes of the crack; a step the bulk cannot hold would
  // scale the bulk too, and the dynamics with it. (kgd_verification at n_sc = 1: 4e-8.)
  const double added = built_.model->added_mass_fraction();
  if (added > kMaxAddedMassFraction) {
    std::ostringstream os;
    os << "solid: mass scaling to hold the DR step " << built_.model->mass_scaling_step_s() << " s adds " << added
       << " of the solid's mass, more than " << kMaxAddedMassFraction
       << " (it is meant for the crack's nodes, not the bulk): raise coupling.substeps or lower run.dt_s";
    throw std::runtime_error(os.str());
  }
}

void SolidParticipant::solver_model_changed() {
  if (newton_) newton_->model_changed();
  else dr_->model_changed();
}

// Volume-controlled equilibrium at `target`: where the Newton solve does not converge (a
// softening step with no equilibrium near the last one), the state is restored and the volume
// increment halved, each half accepted (history committed) before the next, up to 6 levels
// (1/64 of the window's increment).
RelaxationResult SolidParticipant::equilibrate_at_volume(double target, int depth) {
  SolidModel& m = *built_.model;
  const Eigen::VectorXd u0 = m.u;
  const double p0 = controlled_pressure_pa_, v0 = crack_volume();
  RelaxationResult r = newton_->solve_at_volume(scene_.newton_tolerance, connected_, target, controlled_pressure_pa_);
  if (r.converged || depth >= kMaxVolumeHalvings) return r;
  if (scene_.newton_settings.trace)
    std::fprintf(stderr, "[solid] volume step not converged (residual %.3e): halved, depth %d\n", r.residual,
                 depth + 1);
  m.u = u0;
  controlled_pressure_pa_ = p0;
  for (int i : connected_) m.interfaces()[i].pressure_pa = p0;
  RelaxationResult first = equilibrate_at_volume(0.5 * (v0 + target), depth + 1);
  m.commit();
  RelaxationResult second = equilibrate_at_volume(target, depth + 1);
  second.iterations += first.iterations + r.iterations;
  return second;
}

RelaxationResult SolidParticipant::equilibrate(const protocol::Advance& request) {
  if (newton_ && scene_.volume_rate_m2_per_s > 0) {
    const double t_end = request.t_start_s + request.dt_s * request.n_steps;
    const double target = initial_volume_m2_ + scene_.volume_rate_m2_per_s * (t_end - volume_start_s_);
    return equilibrate_at_volume(target, 0);
  }
  if (newton_) return newton_->solve(scene_.newton_tolerance);
  const std::uint64_t fixed_steps = static_cast<std::uint64_t>(request.n_steps) * request.substeps;
  RelaxationResult r = dr_->run(fixed_steps);
  if (request.until_converged && r.residual > request.tolerance && request.max_substeps > fixed_steps) {
    const RelaxationResult more = dr_->run_until_converged(request.max_substeps - fixed_steps, request.tolerance);
    r.iterations += more.iterations;
    r.residual = more.residual;
  }
  return r;
}

}  // namespace hydrofrac::solid
