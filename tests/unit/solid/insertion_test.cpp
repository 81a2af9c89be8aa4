// Insertion: a bar in tension cracks when the facet stress reaches sigma_max, and on the
// weakened facets when some are weaker; a block in shear cracks on tau_max; the inserted
// cracks then open and soften.
#include "hydrofrac/solid/insertion.hpp"
#include "hydrofrac/solid/tip_force_traction.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <utility>

#include "support/solid_fixtures.hpp"

namespace hydrofrac::solid {
namespace {

constexpr double kL = 0.4, kH = 0.1;  // bar, m
constexpr int kNx = 16, kNy = 4;

// Bar clamped in x on the left (and in y at one node), stretched on the right by `strain`.
// Facet set 0 = rock, 1 = weakened (vertical facets at x = L/2 when `weak_line`).
std::unique_ptr<SolidModel> bar(double sigma_weak_fraction, bool weak_line, double phi_weak = 20) {
  Mesh mesh = structured_rectangle(0, 0, kL, kH, kNx, kNy);
  Topology probe(mesh);
  std::vector<int> sets(probe.facet_count(), 0);
  if (weak_line)
    for (int f = 0; f < probe.facet_count(); ++f) {
      const auto o = probe.facets()[f].origin_nodes;
      if (std::abs(mesh.nodes[o[0]].x() - kL / 2) < 1e-12 && std::abs(mesh.nodes[o[1]].x() - kL / 2) < 1e-12) sets[f] = 1;
    }
  FractureProperties weak = testing::strong();
  weak.sigma_max_pa *= sigma_weak_fraction;
  weak.tau_max_pa *= sigma_weak_fraction;
  weak.phi_n_j_per_m2 = weak.phi_t_j_per_m2 = phi_weak;
  auto model = std::make_unique<SolidModel>(std::move(mesh), std::vector<ElasticMaterial>{testing::rock()},
                                            std::vector<FractureProperties>{testing::strong(), weak}, sets,
                                            SolidSettings{PlaneModel::Stress, 0});
  for (int n = 0; n < model->mesh().node_count(); ++n) {
    const Vec2& p = model->mesh().nodes[n];
    if (p.x() < 1e-12) model->fix(n, 0);
    if (p.x() > kL - 1e-12) model->fix(n, 0);
    if (p.x() < 1e-12 && p.y() < 1e-12) model->fix(n, 1);
  }
  return model;
}

void stretch(SolidModel& m, double strain) {
  for (int n = 0; n < m.mesh().node_count(); ++n)
    if (m.mesh().nodes[n].x() > kL - 1e-12) m.u[2 * n] = strain * kL;
}

// Uniaxial stress in a plane-stress bar: sigma_xx = E strain.
double strain_for(double stress_pa) { return stress_pa / testing::rock().youngs_modulus_pa; }

TEST(Insertion, NodalAndFacetTractionsAgreeInAUniformField) {
  // A linear displacement field (u_x = e x, u_y = 0) gives the same stress in every triangle,
  // so both estimates give every interior facet the same traction; the largest is sigma_xx =
  // E e / (1 - nu^2) (plane stress, no lateral contraction) on the vertical facets.
  auto model = bar(1.0, false);
  const double strain = strain_for(0.5 * testing::strong().sigma_max_pa);
  for (int n = 0; n < model->mesh().node_count(); ++n) model->u[2 * n] = strain * model->mesh().nodes[n].x();
  const auto facet = facets_at_strength(*model, 0.0, TractionEstimate::FacetAverage);
  const auto nodal = facets_at_strength(*model, 0.0, TractionEstimate::NodalAverage);
  ASSERT_EQ(facet.size(), nodal.size());
  std::map<int, double> by_facet;
  for (const FacetCandidate& c : facet) by_facet[c.facet] = c.normal_pa;
  for (const FacetCandidate& c : nodal) EXPECT_NEAR(c.normal_pa, by_facet.at(c.facet), 1e-6 * testing::strong().sigma_max_pa);
  const double nu = testing::rock().poisson_ratio;
  EXPECT_NEAR(facet.front().ratio, 0.5 / (1 - nu * nu), 1e-9);
}

// A crack on y = H/2 up to x = L/2 in a perturbed mesh under a uniform strain (exx, eyy):
// the model, the crack's interfaces and the facet ahead of its tip with its length, and the
// length of the crack facet behind the tip.
struct CrackInUniformField {
  std::unique_ptr<SolidModel> model;
  std::vector<int> crack;
  int ahead = -1;
  double ahead_length = 0, behind_length = 0;
};

CrackInUniformField crack_in_uniform_field() {
  Mesh mesh = structured_rectangle(0, 0, kL, kH, kNx, kNy);
  testing::perturb_interior(mesh, 0, 0, kL, kH, kH / kNy, 0.2);
  for (Vec2& p : mesh.nodes)
    if (std::abs(p.y() - kH / 2) < 0.3 * kH / kNy) p.y() = kH / 2;  // the crack line stays straight
  CrackInUniformField c;
  c.model = testing::make_model(std::move(mesh), SolidSettings{PlaneModel::Strain, 0});
  SolidModel& model = *c.model;
  const double x_tip = kL / 2;
  double tip_x = 0;  // the crack's end nearest x_tip from below (nodes move in x too)
  auto on_line = [&](int f, Vec2& p, Vec2& q) {
    const auto o = model.topology().facets()[f].origin_nodes;
    p = model.mesh().nodes[o[0]], q = model.mesh().nodes[o[1]];
    return std::abs(p.y() - kH / 2) < 1e-12 && std::abs(q.y() - kH / 2) < 1e-12;
  };
  Vec2 p, q;
  for (int f = 0; f < model.topology().facet_count(); ++f)
    if (on_line(f, p, q) && std::max(p.x(), q.x()) <= x_tip + 1e-9) {
      c.crack.push_back(model.insert_open_crack(f));
      tip_x = std::max({tip_x, p.x(), q.x()});
    }
  for (int f = 0; f < model.topology().facet_count(); ++f)
    if (on_line(f, p, q) && std::abs(std::min(p.x(), q.x()) - tip_x) < 1e-12 && !model.topology().facets()[f].cracked())
      c.ahead = f, c.ahead_length = (p - q).norm();
  for (int i : c.crack)
    if (on_line(model.interfaces()[i].facet, p, q) && std::abs(std::max(p.x(), q.x()) - tip_x) < 1e-12)
      c.behind_length = (p - q).norm();
  const double exx = 2e-4, eyy = 3e-4;
  for (int n = 0; n < model.mesh().node_count(); ++n) {
    model.u[2 * n] = exx * model.mesh().nodes[n].x();
    model.u[2 * n + 1] = eyy * model.mesh().nodes[n].y();
  }
  return c;
}

TEST(Insertion, TipForceTractionIsExactInAUniformFieldAroundALoadedCrack) {
  // A uniform stress (sigma_xx, sigma_yy) from a linear displacement field is exact around a
  // crack on y = H/2 whose faces carry the matching traction: a wall load of
  // pressure_pa = -sigma_yy (a negative pressure pulls the faces). The tip-force estimate on the
  // facet ahead of the tip must then return sigma_yy and no shear, to round-off — the wedge's
  // internal forces at the tip node are the consistent shares of sigma n on its two cut edges.
  // The mesh is perturbed off the crack line so that no regularity helps.
  CrackInUniformField c = crack_in_uniform_field();
  SolidModel& model = *c.model;
  ASSERT_GE(c.crack.size(), 4u);
  ASSERT_GE(c.ahead, 0) << "no facet ahead of the tip";
  ASSERT_GT(c.behind_length, 0);
  const Eigen::Vector3d sigma = model.stress(0);
  auto ahead = [&](const std::vector<FacetCandidate>& all) {
    for (const FacetCandidate& x : all)
      if (x.facet == c.ahead) return x;
    ADD_FAILURE() << "the facet ahead of the tip is not a candidate";
    return FacetCandidate{};
  };
  for (int i : c.crack) model.interfaces()[i].pressure_pa = -sigma[1];
  const FacetCandidate loaded = ahead(facets_at_strength(model, 0.0, TractionEstimate::TipForce));
  EXPECT_NEAR(loaded.normal_pa, sigma[1], 1e-9 * sigma[1]);
  EXPECT_NEAR(loaded.shear_pa, 0.0, 1e-9 * sigma[1]);
  // Unloaded faces (S out of balance, the tip node not: the fan's forces still cancel in a
  // uniform field): the wedge's force at the tip is then the shares of both cut edges,
  // sigma_yy (|f| + |f_behind|) / 2, all read as traction across f — which shows the estimate
  // is the tip's (the facet average would still say sigma_yy).
  for (int i : c.crack) model.interfaces()[i].pressure_pa = 0;
  const FacetCandidate unloaded = ahead(facets_at_strength(model, 0.0, TractionEstimate::TipForce));
  EXPECT_NEAR(unloaded.normal_pa, sigma[1] * (c.ahead_length + c.behind_length) / c.ahead_length, 1e-9 * sigma[1]);
}

TEST(Insertion, CandidatesRestrictedToSomeFacetsHaveTheTractionsOfTheWholeCheck) {
  // The participant checks only the facets at the crack's nodes (connected insertion): each of
  // them must get the traction and ratio the check over all facets gives it, with every
  // estimate, and in the same order (ties by facet index).
  CrackInUniformField c = crack_in_uniform_field();
  SolidModel& model = *c.model;
  const Eigen::Vector3d sigma = model.stress(0);
  for (int i : c.crack) model.interfaces()[i].pressure_pa = -0.5 * sigma[1];
  std::vector<int> some;
  for (int f = 0; f < model.topology().facet_count(); f += 3) some.push_back(f);
  for (TractionEstimate e : {TractionEstimate::FacetAverage, TractionEstimate::NodalAverage, TractionEstimate::TipForce}) {
    const std::vector<FacetCandidate> all = facets_at_strength(model, 0.0, e), part = facets_at_strength(model, 0.0, e, &some);
    std::vector<FacetCandidate> expected;
    for (const FacetCandidate& x : all)
      if (x.facet % 3 == 0) expected.push_back(x);
    ASSERT_EQ(part.size(), expected.size());
    ASSERT_GT(part.size(), 10u);
    for (std::size_t k = 0; k < part.size(); ++k) {
      EXPECT_EQ(part[k].facet, expected[k].facet) << k;
      EXPECT_EQ(part[k].ratio, expected[k].ratio) << k;
      EXPECT_EQ(part[k].normal_pa, expected[k].normal_pa) << k;
      EXPECT_EQ(part[k].shear_pa, expected[k].shear_pa) << k;
    }
  }
}

TEST(Insertion, TipForceOnBothWedgesIsEqualAndOppositeOutOfEquilibrium) {
  // The tip node pulled off its equilibrium (as between a few DR sub-steps): its out-of-balance
  // force r_n is then a sizeable fraction of the force across the facet ahead. Each wedge's
  // free body alone would be off by r_n between the two sides; with each wedge's mass share of
  // r_n (the node moves as one point) the two forces across the facet are equal and opposite.
  CrackInUniformField c = crack_in_uniform_field();
  SolidModel& model = *c.model;
  ASSERT_GE(c.ahead, 0);
  const Eigen::Vector3d sigma = model.stress(0);
  for (int i : c.crack) model.interfaces()[i].pressure_pa = -sigma[1];
  const auto o = model.topology().facets()[c.ahead].origin_nodes;
  const int tip = model.mesh().nodes[o[0]].x() < model.mesh().nodes[o[1]].x() ? o[0] : o[1];
  model.u[2 * tip + 1] += 0.2 * 3e-4 * kH;  // a fifth of the field's opening over H, at one node
  Forces forces;
  model.evaluate(model.u, forces);
  const Vec2 r_tip(forces.residual[2 * tip], forces.residual[2 * tip + 1]);
  const auto s0 = tip_force_on_wedge(model, c.ahead, 0), s1 = tip_force_on_wedge(model, c.ahead, 1);
  ASSERT_TRUE(s0 && s1) << "the facet ahead is a tip facet from both sides";
  EXPECT_GT(r_tip.norm(), 0.1 * s0->norm()) << "the tip node is visibly out of balance";
  EXPECT_LT((*s0 + *s1).norm(), 1e-9 * s0->norm());
}

TEST(Insertion, TipForceIsTheSameWhenTheNodesMassesAreScaled) {
  // Mass scaling (SolidModel::scale_masses_to_step) raises the tip node's mass, and all of its
  // wedges' shares with it: the force across the facet is the physical one either way.
  CrackInUniformField c = crack_in_uniform_field();
  SolidModel& model = *c.model;
  const Eigen::Vector3d sigma = model.stress(0);
  for (int i : c.crack) model.interfaces()[i].pressure_pa = -sigma[1];
  const auto o = model.topology().facets()[c.ahead].origin_nodes;
  const int tip = model.mesh().nodes[o[0]].x() < model.mesh().nodes[o[1]].x() ? o[0] : o[1];
  model.u[2 * tip + 1] += 0.2 * 3e-4 * kH;  // out of balance, as above
  const auto before = tip_force_on_wedge(model, c.ahead, 0);
  const double mass_before = model.mass()[2 * tip];
  model.scale_masses_to_step(4.0 * model.stable_time_step());  // the tip node too, not only the stiffest
  ASSERT_GT(model.mass()[2 * tip], 1.5 * mass_before) << "the scaling reached the tip node";
  const auto after = tip_force_on_wedge(model, c.ahead, 0), other = tip_force_on_wedge(model, c.ahead, 1);
  ASSERT_TRUE(before && after && other);
  EXPECT_LT((*after - *before).norm(), 1e-12 * before->norm());
  EXPECT_LT((*after + *other).norm(), 1e-9 * after->norm());
}

TEST(Insertion, NodalTractionSeesMoreOfAStressConcentration) {
  // One end of the bar stretched only at a single node: the stress peaks there. The nodal
  // estimate, evaluated at the facets' ends, gives the most-loaded facet a higher ratio than the
  // mean of its two triangles.
  auto model = bar(1.0, false);
  for (int n = 0; n < model->mesh().node_count(); ++n) {
    const Vec2& x = model->mesh().nodes[n];
    if (x.x() > kL - 1e-12 && std::abs(x.y() - kH / 2) < 1e-12) model->u[2 * n] = 1e-5;
  }
  const double facet = facets_at_strength(*model, 0.0, TractionEstimate::FacetAverage).front().ratio;
  const double nodal = facets_at_strength(*model, 0.0, TractionEstimate::NodalAverage).front().ratio;
  EXPECT_GT(facet, 0.0);
  EXPECT_GT(nodal, facet);
}

TEST(Insertion, BarCracksWhenTheFacetStressReachesTheStrength) {
  auto model = bar(1.0, false);
  RelaxationSettings s;
  s.tolerance = 1e-8;
  DynamicRelaxation dr(*model, s);
  stretch(*model, strain_for(0.99 * testing::strong().sigma_max_pa));
  EXPECT_EQ(insert_and_relax(*model, dr).inserted, 0) << "inserted below the strength";
  stretch(*model, strain_for(1.01 * testing::strong().sigma_max_pa));
  const InsertRelaxResult r = insert_and_relax(*model, dr);
  ASSERT_GT(r.inserted, 0);
  // Every inserted facet is vertical (normal along the load), and it was inserted at the first
  // load step above sigma_max.
  for (int f : r.facets) {
    const auto o = model->topology().facets()[f].origin_nodes;
    EXPECT_NEAR(model->mesh().nodes[o[0]].x(), model->mesh().nodes[o[1]].x(), 1e-12) << "facet " << f;
  }
}

TEST(Insertion, WeakenedFacetsCrackFirstAndOnlyThey) {
  // A ductile weak line (phi 200 N/m, final width 0.5 mm) so that the cut bar softens stably:
  // with phi 20 the final width (0.05 mm) is below the bar's elastic stretch at the strength
  // (0.064 mm) and the response snaps back, which no displacement control can follow.
  auto model = bar(0.8, true, 200);
  RelaxationSettings s;
  s.tolerance = 1e-8;
  DynamicRelaxation dr(*model, s);
  stretch(*model, strain_for(0.79 * testing::strong().sigma_max_pa));
  EXPECT_EQ(insert_and_relax(*model, dr).inserted, 0);
  stretch(*model, strain_for(0.82 * testing::strong().sigma_max_pa));
  const InsertRelaxResult r = insert_and_relax(*model, dr);
  EXPECT_EQ(r.inserted, kNy) << "the whole weak line, nothing else";
  for (int f : r.facets) EXPECT_EQ(model->facet_properties(f), 1);
  // Once the line is cracked from edge to edge the bar is cut: its nodes were duplicated and
  // the cohesive elements carry the load, softening as the bar is stretched further.
  EXPECT_EQ(model->mesh().node_count(), (kNx + 1) * (kNy + 1) + (kNy + 1));

  // Pull the right end further: the bulk unloads and the cut opens by about the extra
  // displacement. Linear softening (alpha = 2): at half the final width the cohesive traction,
  // hence the mean stress carried by the bar, is half the weak strength; past the final width
  // the bar carries nothing.
  const double sigma_weak = 0.8 * testing::strong().sigma_max_pa;
  const double dn = 2 * 200.0 / sigma_weak;
  auto carried_stress = [&](double opening, DynamicRelaxation& relax) {
    // Total right-end displacement = elastic stretch at the carried stress + opening; iterate
    // the split once with the elastic part at the expected stress.
    for (int n = 0; n < model->mesh().node_count(); ++n)
      if (model->mesh().nodes[n].x() > kL - 1e-12) model->u[2 * n] = opening + strain_for(sigma_weak * (1 - opening / dn)) * kL;
    relax.run_until_converged(400000);
    Forces f;
    model->evaluate(model->u, f);
    double reaction = 0;
    for (int n = 0; n < model->mesh().node_count(); ++n)
      if (model->mesh().nodes[n].x() > kL - 1e-12) reaction += f.internal[2 * n];
    return reaction / kH;
  };
  EXPECT_NEAR(carried_stress(0.5 * dn, dr), 0.5 * sigma_weak, 0.02 * sigma_weak);
  // Cut through, the right part only translates: the adaptive damping's Rayleigh quotient
  // u.f_int / u.M u goes to zero with the stress and the residual's scale with it (0 / 0), so
  // the adaptive DR neither damps nor stops — it ran its 400 000 steps, the state a free
  // oscillation whose sampled stress depends on the step. Relaxed with the damping the
  // connected bar needed, fixed, it comes to rest.
  RelaxationSettings cut = s;
  cut.damping = Damping::Fixed;
  cut.damping_per_s = dr.damping_per_s();
  DynamicRelaxation cut_dr(*model, cut);
  // Measured 7e-9 Pa (at rest); the bound leaves room for round-off in other builds.
  EXPECT_NEAR(carried_stress(1.2 * dn, cut_dr), 0.0, 1e-6 * sigma_weak);
}

TEST(Insertion, BlockInShearCracksOnTauMax) {
  Mesh mesh = structured_rectangle(0, 0, 0.1, 0.1, 6, 6);
  Topology probe(mesh);
  FractureProperties p = testing::strong();
  p.tau_max_pa = 0.4 * p.sigma_max_pa;  // shear-weak: tau_max is reached first
  auto model = std::make_unique<SolidModel>(std::move(mesh), std::vector<ElasticMaterial>{testing::rock()},
                                            std::vector<FractureProperties>{p}, std::vector<int>(probe.facet_count(), 0));
  // Simple shear u_x = gamma y on every boundary node, so the field is uniform: tau_xy = G gamma.
  const double G = testing::rock().youngs_modulus_pa / (2 * (1 + testing::rock().poisson_ratio));
  auto load = [&](double tau) {
    for (int n = 0; n < model->mesh().node_count(); ++n) {
      const Vec2& x = model->mesh().nodes[n];
      if (x.x() < 1e-12 || x.x() > 0.1 - 1e-12 || x.y() < 1e-12 || x.y() > 0.1 - 1e-12) {
        model->fix(n, 0);
        model->fix(n, 1);
        model->u[2 * n] = tau / G * x.y();
        model->u[2 * n + 1] = 0;
      }
    }
  };
  RelaxationSettings s;
  s.tolerance = 1e-8;
  DynamicRelaxation dr(*model, s);
  load(0.98 * p.tau_max_pa);
  EXPECT_EQ(insert_and_relax(*model, dr).inserted, 0);
  load(1.01 * p.tau_max_pa);
  const auto candidates = facets_at_strength(*model);
  ASSERT_FALSE(candidates.empty());
  for (const FacetCandidate& c : candidates) {
    EXPECT_GE(std::abs(c.shear_pa), p.tau_max_pa) << "facet " << c.facet;
    EXPECT_LT(c.normal_pa, p.sigma_max_pa) << "facet " << c.facet;
  }
  EXPECT_GT(insert_and_relax(*model, dr).inserted, 0);
}

}  // namespace
}  // namespace hydrofrac::solid
