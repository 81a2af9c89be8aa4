#include "hydrofrac/solid/solid_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hydrofrac::solid {

namespace {
// Below this size the bulk loop runs serially in triangle order (keeps each node's writes
// close); above it over colours on all cores (kParallelDofs: solid_model.hpp, why 5e4).
constexpr int kParallelTriangles = 50000;
}  // namespace

double Forces::relative_residual() const {
  const double scale = std::max(applied_norm, internal_norm);
  return scale > 0 ? residual.norm() / scale : 0.0;
}

SolidModel::SolidModel(Mesh mesh, std::vector<ElasticMaterial> materials, std::vector<FractureProperties> fracture,
                       std::vector<int> facet_properties, SolidSettings settings)
    : mesh_(std::move(mesh)),
      materials_(std::move(materials)),
      fracture_(std::move(fracture)),
      facet_properties_(std::move(facet_properties)),
      settings_(settings) {
  mesh_.validate();
  for (std::size_t m = 0; m < materials_.size(); ++m) {
    materials_[m].validate("material " + std::to_string(m));
    elasticity_.push_back(materials_[m].elasticity(settings_.plane));
  }
  for (int t = 0; t < mesh_.triangle_count(); ++t)
    if (mesh_.material[t] < 0 || mesh_.material[t] >= static_cast<int>(materials_.size()))
      throw std::invalid_argument("mesh triangle " + std::to_string(t) + " has material " +
                                  std::to_string(mesh_.material[t]) + ", but only " +
                                  std::to_string(materials_.size()) + " are defined");
  topology_ = std::make_unique<Topology>(mesh_);
  if (static_cast<int>(facet_properties_.size()) != topology_->facet_count())
    throw std::invalid_argument("facet property list has " + std::to_string(facet_properties_.size()) +
                                " entries for " + std::to_string(topology_->facet_count()) + " facets");
  for (int p : facet_properties_)
    if (p < 0 || p >= static_cast<int>(fracture_.size()))
      throw std::invalid_argument("facet property index " + std::to_string(p) + " is out of range");

  double h_min = INFINITY, e_max = 0;
  for (int t = 0; t < mesh_.triangle_count(); ++t) {
    elements_.push_back(T3::from_nodes(mesh_.nodes[mesh_.triangles[t][0]], mesh_.nodes[mesh_.triangles[t][1]],
                                       mesh_.nodes[mesh_.triangles[t][2]]));
    const T3& e = elements_.back();
    gradients_.push_back({e.B(0, 0), e.B(0, 2), e.B(0, 4), e.B(1, 1), e.B(1, 3), e.B(1, 5)});
    h_min = std::min(h_min, mesh_.min_altitude(t));
    e_max = std::max(e_max, material_of(t).plane_modulus_pa(settings_.plane));
  }
  contact_stiffness_ = settings_.contact_stiffness_pa_per_m > 0 ? settings_.contact_stiffness_pa_per_m : e_max / h_min;
  for (std::size_t s = 0; s < fracture_.size(); ++s) {
    fracture_[s].validate("fracture property set " + std::to_string(s));
    laws_.push_back(std::make_unique<PprLaw>(fracture_[s], contact_stiffness_));
  }
  u = v = f_ext = Eigen::VectorXd::Zero(dofs());
  fixed.assign(dofs(), 0);
  update_masses();
  update_initial_stress_forces();
  colour_triangles();
}

void SolidModel::set_initial_stress_pa(const Eigen::Vector3d& s0) {
  if (!s0.allFinite()) throw std::invalid_argument("initial stress: the components must be finite");
  settings_.initial_stress_pa = s0;
  update_initial_stress_forces();
}

void SolidModel::update_initial_stress_forces() {
  const Eigen::Vector3d& s0 = settings_.initial_stress_pa;
  if (s0.isZero(0.0)) {
    initial_stress_forces_.resize(0);
    return;
  }
  initial_stress_forces_ = Eigen::VectorXd::Zero(dofs());
  for (int t = 0; t < mesh_.triangle_count(); ++t) {
    const std::array<double, 6>& g = gradients_[t];
    const double a = elements_[t].area_m2;
    for (int n = 0; n < 3; ++n) {
      const int node = mesh_.triangles[t][n];
      initial_stress_forces_[2 * node] += a * (g[n] * s0[0] + g[3 + n] * s0[2]);
      initial_stress_forces_[2 * node + 1] += a * (g[3 + n] * s0[1] + g[n] * s0[2]);
    }
  }
}

void SolidModel::colour_triangles() {
  std::vector<std::uint64_t> used(mesh_.node_count(), 0);  // colours at each node, as bits
  std::vector<int> colour(mesh_.triangle_count());
  int colours = 0;
  for (int t = 0; t < mesh_.triangle_count(); ++t) {
    const Triangle& tri = mesh_.triangles[t];
    const std::uint64_t taken = used[tri[0]] | used[tri[1]] | used[tri[2]];
    if (~taken == 0)
      throw std::invalid_argument("mesh: more than 64 triangles meet around a node of triangle " + std::to_string(t) +
                                  "; the solid's thread colouring cannot handle such a fan");
    const int c = __builtin_ctzll(~taken);
    colour[t] = c;
    for (int k = 0; k < 3; ++k) used[tri[k]] |= std::uint64_t{1} << c;
    colours = std::max(colours, c + 1);
  }
  colour_start_.assign(colours + 1, 0);
  for (int t = 0; t < mesh_.triangle_count(); ++t) ++colour_start_[colour[t] + 1];
  for (int c = 0; c < colours; ++c) colour_start_[c + 1] += colour_start_[c];
  colour_order_.assign(mesh_.triangle_count(), 0);
  std::vector<int> next(colour_start_.begin(), colour_start_.end() - 1);
  for (int t = 0; t < mesh_.triangle_count(); ++t) colour_order_[next[colour[t]]++] = t;
}

void SolidModel::update_masses() {
  mass_ = Eigen::VectorXd::Zero(dofs());
  for (int t = 0; t < mesh_.triangle_count(); ++t) {
    const double m = material_of(t).density_kg_per_m3 * elements_[t].area_m2 / 3.0;  // lumped
    for (int n : mesh_.triangles[t]) {
      mass_[2 * n] += m;
      mass_[2 * n + 1] += m;
    }
  }
  added_mass_fraction_ = 0;
  if (mass_scaling_step_s_ <= 0) return;
  // The mass that makes node i's Gerschgorin bound give the step: 0.9 * 2 / sqrt(row / m) = dt,
  // a hair more so that the bound's rounding cannot fall below it. Both dofs of a node alike
  // (a node's inertia stays isotropic).
  const Eigen::VectorXd row = gerschgorin_rows();
  const double per_row = (1.0 + 1e-9) * std::pow(mass_scaling_step_s_ / 1.8, 2);
  double physical = 0, added = 0;
  for (int n = 0; n < mesh_.node_count(); ++n) {
    const double m = mass_[2 * n];
    physical += m;
    const double need = std::max(row[2 * n], row[2 * n + 1]) * per_row;
    if (m > 0 && need > m) {
      added += need - m;
      mass_[2 * n] = mass_[2 * n + 1] = need;
    }
  }
  added_mass_fraction_ = physical > 0 ? added / physical : 0;
}

void SolidModel::scale_masses_to_step(double dt_s) {
  if (!(dt_s >= 0) || !std::isfinite(dt_s))
    throw std::invalid_argument("mass scaling: the step must be finite and >= 0 s, got " + std::to_string(dt_s));
  mass_scaling_step_s_ = dt_s;
  update_masses();
}

namespace {
// Fluid on the walls (eq. 26, fig. 5d): the pressure pushes each face into its own triangle
// (face 0 along -n, face 1 along +n), half of p L on each node of the face; the shear drags
// both along the tangent.
Eigen::Matrix<double, 8, 1> wall_load(const InterfaceElement& ie) {
  const Vec2 push = 0.5 * ie.geometry.length_m * ie.pressure_pa * ie.geometry.normal;
  const Vec2 drag = 0.5 * ie.geometry.length_m * ie.shear_pa * ie.geometry.tangent;
  Eigen::Matrix<double, 8, 1> w;
  for (int k = 0; k < 2; ++k) w.segment<2>(2 * k) = -push + drag;
  for (int k = 2; k < 4; ++k) w.segment<2>(2 * k) = push + drag;
  return w;
}
}  // namespace

Eigen::Matrix<double, 8, 1> SolidModel::interface_load(int i, const Eigen::VectorXd& x) const {
  const InterfaceElement& ie = interfaces_[i];
  const InterfaceResult r =
      cohesive_forces(ie.geometry, interface_displacement(interface_nodes(i), x), *laws_[ie.properties], ie.history);
  return r.nodal_force + wall_load(ie);
}

Eigen::VectorXd SolidModel::unit_pressure_load(const std::vector<int>& interfaces) const {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(dofs());
  for (int i : interfaces) {
    InterfaceElement unit = interfaces_[i];
    unit.pressure_pa = 1.0;
    unit.shear_pa = 0.0;
    const Eigen::Matrix<double, 8, 1> w = wall_load(unit);
    const InterfaceNodes nodes = interface_nodes(i);
    const int ids[4] = {nodes.face0[0], nodes.face0[1], nodes.face1[0], nodes.face1[1]};
    for (int k = 0; k < 4; ++k) f.segment<2>(2 * ids[k]) += w.segment<2>(2 * k);
  }
  return f;
}

InterfaceNodes SolidModel::interface_nodes(int i) const {
  const int f = interfaces_[i].facet;
  return {topology_->face_nodes(f, 0), topology_->face_nodes(f, 1)};
}

std::array<Vec2, 4> SolidModel::interface_displacement(const InterfaceNodes& n, const Eigen::VectorXd& x) const {
  auto at = [&](int node) { return Vec2(x[2 * node], x[2 * node + 1]); };
  return {at(n.face0[0]), at(n.face0[1]), at(n.face1[0]), at(n.face1[1])};
}

void SolidModel::evaluate(const Eigen::VectorXd& x, Forces& out) {
  const int n = dofs();
  out.internal.setZero(n);
  out.residual = f_ext;
  fluid_.setZero(n);
  Eigen::VectorXd& fluid = fluid_;
  // Bulk internal forces, f = A B^T D B u, written out for the T3's sparse B: strain from the
  // six gradients, stress, then the forces on the three nodes.
  double* f = out.internal.data();
  const double* xu = x.data();
  auto triangle = [&](int t) {
    const Triangle& tri = mesh_.triangles[t];
    const std::array<double, 6>& g = gradients_[t];  // dN/dx (0..2), dN/dy (3..5)
    const Eigen::Matrix3d& D = elasticity_[mesh_.material[t]];
    double exx = 0, eyy = 0, gxy = 0;
    for (int n = 0; n < 3; ++n) {
      const double ux = xu[2 * tri[n]], uy = xu[2 * tri[n] + 1];
      exx += g[n] * ux;
      eyy += g[3 + n] * uy;
      gxy += g[3 + n] * ux + g[n] * uy;
    }
    const double a = elements_[t].area_m2;
    const double sxx = a * (D(0, 0) * exx + D(0, 1) * eyy + D(0, 2) * gxy);
    const double syy = a * (D(1, 0) * exx + D(1, 1) * eyy + D(1, 2) * gxy);
    const double sxy = a * (D(2, 0) * exx + D(2, 1) * eyy + D(2, 2) * gxy);
    for (int n = 0; n < 3; ++n) {
      f[2 * tri[n]] += g[n] * sxx + g[3 + n] * sxy;
      f[2 * tri[n] + 1] += g[3 + n] * syy + g[n] * sxy;
    }
  };
  if (mesh_.triangle_count() <= kParallelTriangles) {
    for (int t = 0; t < mesh_.triangle_count(); ++t) triangle(t);
  } else {
    // Colour by colour: no two triangles of a colour share a node, so the writes never race,
    // and each node's contributions add in colour order on any thread count.
    for (std::size_t colour = 0; colour + 1 < colour_start_.size(); ++colour) {
      const int begin = colour_start_[colour], end = colour_start_[colour + 1];
#pragma omp parallel for schedule(static)
      for (int k = begin; k < end; ++k) triangle(colour_order_[k]);
    }
  }
  out.residual -= out.internal;
  // The initial stress's share of the internal force, kept out of f_int so that f_int stays
  // K u (the DR's Rayleigh-quotient damping and the residual's scale read it).
  if (initial_stress_forces_.size() > 0) out.residual -= initial_stress_forces_;
  out.max_cohesive_stiffness = 0;
  for (int i = 0; i < static_cast<int>(interfaces_.size()); ++i) {
    InterfaceElement& ie = interfaces_[i];
    const InterfaceNodes nodes = interface_nodes(i);
    const InterfaceResult r =
        cohesive_forces(ie.geometry, interface_displacement(nodes, x), *laws_[ie.properties], ie.history);
    for (int q = 0; q < kInterfacePoints; ++q) ie.trial[q] = r.points[q].history;
    out.max_cohesive_stiffness = std::max(out.max_cohesive_stiffness, r.max_stiffness_pa_per_m);
    const int ids[4] = {nodes.face0[0], nodes.face0[1], nodes.face1[0], nodes.face1[1]};
    for (int k = 0; k < 4; ++k) out.residual.segment<2>(2 * ids[k]) += r.nodal_force.segment<2>(2 * k);
    if (ie.pressure_pa != 0 || ie.shear_pa != 0) {
      const Eigen::Matrix<double, 8, 1> w = wall_load(ie);
      for (int k = 0; k < 4; ++k) fluid.segment<2>(2 * ids[k]) += w.segment<2>(2 * k);
    }
  }
  out.residual += fluid;
  // The norms: on a large model in a fixed number of chunks summed in order (the same bits
  // on any thread count), on a small one in one pass.
  double a2 = 0, i2 = 0;
  auto range = [&](int begin, int end, double& applied, double& internal) {
    for (int d = begin; d < end; ++d) {
      if (fixed[d]) {
        out.residual[d] = 0;
        continue;
      }
      applied += (f_ext[d] + fluid[d]) * (f_ext[d] + fluid[d]);
      internal += out.internal[d] * out.internal[d];
    }
  };
  if (n <= kParallelDofs) {
    range(0, n, a2, i2);
  } else {
    constexpr int kChunks = 64;
    std::array<double, kChunks> applied2{}, internal2{};
#pragma omp parallel for schedule(static)
    for (int c = 0; c < kChunks; ++c)
      range(static_cast<int>(static_cast<long long>(n) * c / kChunks),
            static_cast<int>(static_cast<long long>(n) * (c + 1) / kChunks), applied2[c], internal2[c]);
    for (int c = 0; c < kChunks; ++c) a2 += applied2[c], i2 += internal2[c];
  }
  out.applied_norm = std::sqrt(a2);
  out.internal_norm = std::sqrt(i2);
}

Eigen::Matrix<double, 8, 8> SolidModel::interface_tangent(int i, const Eigen::VectorXd& x) const {
  const InterfaceElement& ie = interfaces_[i];
  const InterfaceNodes nodes = interface_nodes(i);
  std::array<Vec2, 4> d = interface_displacement(nodes, x);
  // The step: small against the element (small strains) and far above round-off of d.
  const double h = 1e-7 * ie.geometry.length_m;
  const std::array<CohesiveHistory, kInterfacePoints> history = loading_history(ie.geometry, d, ie.history);
  Eigen::Matrix<double, 8, 8> k;
  for (int c = 0; c < 8; ++c) {
    const double keep = d[c / 2][c % 2];
    d[c / 2][c % 2] = keep + h;
    const auto plus = cohesive_forces(ie.geometry, d, *laws_[ie.properties], history).nodal_force;
    d[c / 2][c % 2] = keep - h;
    const auto minus = cohesive_forces(ie.geometry, d, *laws_[ie.properties], history).nodal_force;
    d[c / 2][c % 2] = keep;
    k.col(c) = -(plus - minus) / (2 * h);
  }
  return k;
}

void SolidModel::commit() {
  for (InterfaceElement& ie : interfaces_) ie.history = ie.trial;
}

double SolidModel::stable_time_step() const {
  const Eigen::VectorXd row = gerschgorin_rows();
  double lambda = 0;
  for (int d = 0; d < dofs(); ++d)
    if (mass_[d] > 0) lambda = std::max(lambda, row[d] / mass_[d]);
  return 0.9 * 2.0 / std::sqrt(lambda);
}

Eigen::VectorXd SolidModel::gerschgorin_rows() const {
  // Gerschgorin on the assembled M^-1 K: lambda_max <= max_i sum_j |K_ij| / m_i, with K_ij summed
  // over the elements before the absolute value. (Summing |K_e| element by element is also a
  // bound but a loose one: the elements' couplings to a shared neighbour cancel in part. On the
  // DR test plate the step is now 0.686 of the exact 2 / omega_max, was 0.606; on
  // kgd_verification's 1 mm mesh the bulk allows 5.7e-5 s, the exact step being 7.8e-5 s:
  // docs/performance.md.) Node by node: the blocks K_ij of node i's neighbours j, gathered
  // over its triangles.
  const int nodes = mesh_.node_count(), triangles = mesh_.triangle_count();
  std::vector<int> start(nodes + 1, 0), incident(3 * static_cast<std::size_t>(triangles));
  for (const Triangle& tri : mesh_.triangles)
    for (int n : tri) ++start[n + 1];
  for (int n = 0; n < nodes; ++n) start[n + 1] += start[n];
  {
    std::vector<int> next(start.begin(), start.end() - 1);
    for (int t = 0; t < triangles; ++t)
      for (int n : mesh_.triangles[t]) incident[next[n]++] = t;
  }
  std::vector<Eigen::Matrix<double, 6, 6>> k(triangles);
  for (int t = 0; t < triangles; ++t) k[t] = elements_[t].stiffness(elasticity_[mesh_.material[t]]);
  Eigen::VectorXd row = Eigen::VectorXd::Zero(dofs());
  std::vector<int> neighbour;
  std::vector<Eigen::Matrix2d> block;
  for (int i = 0; i < nodes; ++i) {
    neighbour.clear();
    block.clear();
    for (int e = start[i]; e < start[i + 1]; ++e) {
      const int t = incident[e];
      const Triangle& tri = mesh_.triangles[t];
      const int a = tri[0] == i ? 0 : tri[1] == i ? 1 : 2;
      for (int b = 0; b < 3; ++b) {
        const auto at = std::find(neighbour.begin(), neighbour.end(), tri[b]);
        const Eigen::Matrix2d kab = k[t].block<2, 2>(2 * a, 2 * b);
        if (at == neighbour.end()) {
          neighbour.push_back(tri[b]);
          block.push_back(kab);
        } else {
          block[at - neighbour.begin()] += kab;
        }
      }
    }
    for (const Eigen::Matrix2d& kij : block) {
      row[2 * i] += kij.row(0).cwiseAbs().sum();
      row[2 * i + 1] += kij.row(1).cwiseAbs().sum();
    }
  }
  // Interface elements at their stiffest (the contact penalty): each node couples to the node
  // across, k_p L / 2 per component on the diagonal and as much off it.
  for (int i = 0; i < static_cast<int>(interfaces_.size()); ++i) {
    const InterfaceNodes nodes_i = interface_nodes(i);
    const double kp = contact_stiffness_ * 0.5 * interfaces_[i].geometry.length_m;
    for (int node : {nodes_i.face0[0], nodes_i.face0[1], nodes_i.face1[0], nodes_i.face1[1]}) {
      row[2 * node] += 2 * kp;
      row[2 * node + 1] += 2 * kp;
    }
  }
  return row;
}

Eigen::SparseMatrix<double> SolidModel::stiffness_matrix() const {
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(36 * elements_.size());
  for (int t = 0; t < mesh_.triangle_count(); ++t) {
    const Eigen::Matrix<double, 6, 6> k = elements_[t].stiffness(elasticity_[mesh_.material[t]]);
    const Triangle& tri = mesh_.triangles[t];
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) entries.emplace_back(2 * tri[a / 2] + a % 2, 2 * tri[b / 2] + b % 2, k(a, b));
  }
  Eigen::SparseMatrix<double> K(dofs(), dofs());
  K.setFromTriplets(entries.begin(), entries.end());
  return K;
}

Eigen::Vector3d SolidModel::stress(int t) const {
  const Triangle& tri = mesh_.triangles[t];
  Vector6 ue;
  for (int k = 0; k < 3; ++k) ue.segment<2>(2 * k) = u.segment<2>(2 * tri[k]);
  return elements_[t].stress(elasticity_[mesh_.material[t]], ue) + settings_.initial_stress_pa;
}

Eigen::Vector2d SolidModel::facet_traction(int facet) const {
  const Facet& f = topology_->facets()[facet];
  Eigen::Vector3d s = stress(f.triangle[0]);
  if (!f.boundary()) s = 0.5 * (s + stress(f.triangle[1]));
  const InterfaceGeometry g =
      InterfaceGeometry::from_nodes(mesh_.nodes[f.origin_nodes[0]], mesh_.nodes[f.origin_nodes[1]]);
  Eigen::Matrix2d sigma;
  sigma << s[0], s[2], s[2], s[1];
  const Vec2 t = sigma * g.normal;
  return {g.normal.dot(t), g.tangent.dot(t)};
}

int SolidModel::insert_interface(int facet) {
  const Insertion ins = topology_->insert(facet);
  const int old = u.size();
  const int grown = dofs();
  u.conservativeResize(grown);
  v.conservativeResize(grown);
  f_ext.conservativeResize(grown);
  fixed.resize(grown, 0);
  for (int d = old; d < grown; ++d) f_ext[d] = 0;
  for (auto [copy, source] : ins.new_nodes) {
    for (int c = 0; c < 2; ++c) {
      u[2 * copy + c] = u[2 * source + c];
      v[2 * copy + c] = v[2 * source + c];
      fixed[2 * copy + c] = fixed[2 * source + c];
    }
  }
  InterfaceElement ie;
  ie.facet = facet;
  const auto [a, b] = topology_->face_nodes(facet, 0);
  ie.geometry = InterfaceGeometry::from_nodes(mesh_.nodes[a], mesh_.nodes[b]);
  ie.properties = facet_properties_[facet];
  interfaces_.push_back(ie);
  update_masses();
  update_initial_stress_forces();
  return ins.interface;
}

int SolidModel::insert_open_crack(int facet) {
  const int i = insert_interface(facet);
  for (auto& h : interfaces_[i].history) h.failed = true;
  interfaces_[i].trial = interfaces_[i].history;
  return i;
}

}  // namespace hydrofrac::solid
