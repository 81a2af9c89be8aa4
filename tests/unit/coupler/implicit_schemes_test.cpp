// The implicit schemes and their accelerations on the reference pair (compliant slot +
// reservoir, in-process): they converge to the closed-form answer at added-compliance ratios
// r = K C / V0 of 0.5, 10 and 1000, where the serial explicit scheme is stable only at 0.5;
// and the incompressible reservoir, which no explicit scheme can couple, holds its volume.
// Counts per r and acceleration are reported in docs/coupling.md (measured here).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "fluid/reference/compressible_reservoir.hpp"
#include "fluid/reference/incompressible_reservoir.hpp"
#include "hydrofrac/coupler/convergence_monitor.hpp"
#include "hydrofrac/coupler/serial_explicit_scheme.hpp"
#include "solid/reference/compliant_slot.hpp"
#include "support/reference_problem.hpp"

namespace hydrofrac::coupler {
namespace {

// V0 = L w0 = 1e-3 m^2, C = L c_w = 5e-10 m^2/Pa: r = K C / V0 = K / 2e6.
double bulk_modulus_for(double r) { return r * 2e6; }

struct RunOutcome {
  double max_error = 0;        // largest |p - p_exact| / p_exact(T) over the windows
  double mean_iterations = 0;  // coupling iterations per window
  double last_pressure_pa = 0;
  std::uint64_t windows = 0;
};

struct Pair {
  InProcessParticipant solid{std::make_unique<reference::CompliantSlot>(), "solid"};
  std::unique_ptr<InProcessParticipant> fluid;
  protocol::InterfaceData walls, loads;
};

// The compliant slot reaches w_eq in one sub-step (relaxation 1): a quasi-static solid.
Pair make_pair(double dt, const std::string& fluid_scene, bool incompressible) {
  Pair p;
  if (incompressible)
    p.fluid = std::make_unique<InProcessParticipant>(std::make_unique<reference::IncompressibleReservoir>(), "fluid");
  else
    p.fluid = std::make_unique<InProcessParticipant>(std::make_unique<reference::CompressibleReservoir>(), "fluid");
  protocol::Configure conf{"length_m = 1.0\nopening_m = 1e-3\ncompliance_m_per_pa = 5e-10\nrelaxation = 1.0\nwall_nodes = 5\n",
                           0, dt, 1, 1, 0.1, 1};
  p.walls = p.solid.configure(conf).output;
  conf.scene = fluid_scene;
  p.loads = p.fluid->configure(conf).output;
  return p;
}

CouplingSettings implicit(const std::string& scheme, const std::string& acceleration, double tolerance = 1e-6) {
  CouplingSettings s;
  s.scheme = scheme;
  s.acceleration.kind = acceleration;
  s.acceleration.initial_relaxation = acceleration == "constant" ? 0.5 : 0.1;
  s.max_iterations = 200;
  s.walls_limit = tolerance;
  s.loads_limit = tolerance;
  s.residual_tolerance = 1.0;
  s.on_unconverged = OnUnconverged::Error;
  return s;
}

double fluid_pressure(const WindowResult& r) {
  for (const ParticipantReport& rep : r.reports)
    if (rep.participant->role() == protocol::Role::Fluid) return rep.result.diagnostics.scalars.at(0).value;
  throw std::logic_error("no fluid report");
}

RunOutcome run_reference(const CouplingSettings& settings, double r, std::uint64_t steps = 200) {
  const testing::ReferenceProblem ref{1.0, 1e-3, 5e-10, bulk_modulus_for(r), 1e-3};
  const double T = 1.0, dt = T / static_cast<double>(steps);
  Pair p = make_pair(dt, "bulk_modulus_pa = " + std::to_string(ref.bulk_modulus_pa) + "\ninjection_rate_m2_per_s = 1e-3\n",
                     false);
  auto scheme = make_coupling_scheme(settings, &p.solid, p.fluid.get());
  scheme->initialize(p.walls, p.loads);
  RunOutcome out;
  double iterations = 0;
  for (std::uint64_t step = 0; step < steps; ++step) {
    const WindowResult w = scheme->advance({step, step * dt, dt, 1});
    iterations += w.iterations;
    const double pressure = fluid_pressure(w);
    out.max_error = std::max(out.max_error, std::abs(pressure - ref.pressure_pa((step + 1) * dt)) / ref.pressure_pa(T));
    out.last_pressure_pa = pressure;
    ++out.windows;
  }
  out.mean_iterations = iterations / static_cast<double>(steps);
  return out;
}

// The implicit schemes' time error: a first-order implicit step, whose leading-order global
// error is (dt / 2) (p'(0) - p'(T)) relative to p(T) (ReferenceProblem::implicit_time_error:
// 4.6e-4, 1.9e-4, 2.5e-6 at r = 0.5, 10, 1000 for 200 steps; measured 4.2e-4, 1.8e-4,
// 2.5e-6). Tolerance: 1.5 times that, plus the coupling iteration's limit (1e-6 relative).
double time_error_bound(double r, std::uint64_t steps, double end_time_s = 1.0) {
  const testing::ReferenceProblem ref{1.0, 1e-3, 5e-10, bulk_modulus_for(r), 1e-3};
  return 1.5 * ref.implicit_time_error(end_time_s / static_cast<double>(steps), end_time_s) + 1e-6;
}

TEST(SerialExplicitScheme, MatchesTheClosedFormAtRatioHalf) {
  CouplingSettings s;
  s.residual_tolerance = 1.0;
  const RunOutcome run = run_reference(s, 0.5);
  // The explicit scheme's solid lags the pressure by a step: on average half a step of the
  // pressure rate, (dt / 2) p'(0) / p(T) = 2.75e-3 here to leading order (measured 2.76e-3);
  // the tolerance is 1.5 times that.
  const testing::ReferenceProblem ref{1.0, 1e-3, 5e-10, bulk_modulus_for(0.5), 1e-3};
  const double dt = 1.0 / 200, rate0 = ref.bulk_modulus_pa * ref.injection_rate_m2_per_s / (1e-3 + ref.bulk_modulus_pa * 5e-10);
  EXPECT_LT(run.max_error, 1.5 * 0.5 * dt * rate0 / ref.pressure_pa(1.0)) << run.max_error;
}

TEST(SerialExplicitScheme, IsStoppedAsUnstableAtRatioTenWithTheCauseNamed) {
  CouplingSettings s;
  s.residual_tolerance = 1.0;
  try {
    run_reference(s, 10);
    FAIL() << "the explicit scheme ran through at r = 10";
  } catch (const ConvergenceError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("is unstable"), std::string::npos) << msg;
    EXPECT_NE(msg.find("added-compliance"), std::string::npos) << msg;
    EXPECT_NE(msg.find("serial-implicit"), std::string::npos) << msg;
  }
}

struct Case {
  const char* scheme;
  const char* acceleration;
  double r;
};

class ImplicitOnReference : public ::testing::TestWithParam<Case> {};

TEST_P(ImplicitOnReference, ConvergesToTheClosedForm) {
  const Case c = GetParam();
  const RunOutcome run = run_reference(implicit(c.scheme, c.acceleration), c.r);
  std::printf("[measured] %s %s r = %g: %.2f iterations per window, max error %.3g\n", c.scheme, c.acceleration, c.r,
              run.mean_iterations, run.max_error);
  EXPECT_LT(run.max_error, time_error_bound(c.r, 200)) << run.max_error;
}

INSTANTIATE_TEST_SUITE_P(
    RatiosAndAccelerations, ImplicitOnReference,
    ::testing::Values(Case{"serial-implicit", "constant", 0.5}, Case{"serial-implicit", "aitken", 0.5},
                      Case{"serial-implicit", "iqn-ils", 0.5}, Case{"serial-implicit", "aitken", 10},
                      Case{"serial-implicit", "iqn-ils", 10}, Case{"serial-implicit", "aitken", 1000},
                      Case{"serial-implicit", "iqn-ils", 1000}, Case{"parallel-implicit", "constant", 0.5},
                      Case{"parallel-implicit", "iqn-ils", 0.5},
                      Case{"parallel-implicit", "iqn-ils", 10}, Case{"parallel-implicit", "iqn-ils", 1000}),
    [](const ::testing::TestParamInfo<Case>& info) {
      std::string n = std::string(info.param.scheme) + "_" + info.param.acceleration + "_r" +
                      std::to_string(static_cast<int>(info.param.r * 10));
      for (char& ch : n)
        if (ch == '-') ch = '_';
      return n;
    });

TEST(SerialImplicitScheme, ConstantRelaxationConvergesAtRatioTenWithOmegaBelowTheBound) {
  // Linearised, the iteration multiplies the error by 1 - omega (1 + r): omega < 2 / 11.
  CouplingSettings s = implicit("serial-implicit", "constant");
  s.acceleration.initial_relaxation = 0.15;
  const RunOutcome run = run_reference(s, 10);
  EXPECT_LT(run.max_error, time_error_bound(10, 200));
}

TEST(SerialImplicitScheme, IqnIlsAtRatioThousandNeedsAtMostEightIterationsAndFewerThanAitken) {
  // The goal, to a relative tolerance of 1e-6 on both measures.
  const RunOutcome iqn = run_reference(implicit("serial-implicit", "iqn-ils"), 1000);
  const RunOutcome aitken = run_reference(implicit("serial-implicit", "aitken"), 1000);
  std::printf("[measured] r = 1000: IQN-ILS %.2f, Aitken %.2f iterations per window\n", iqn.mean_iterations,
              aitken.mean_iterations);
  EXPECT_LE(iqn.mean_iterations, 8.0);
  EXPECT_LT(iqn.mean_iterations, aitken.mean_iterations);
}

TEST(SerialImplicitScheme, ConstantRelaxationAboveTheBoundIsStoppedAsDiverging) {
  // r = 1000, omega = 0.5: each iteration multiplies the residual by about 500.
  CouplingSettings s = implicit("serial-implicit", "constant");
  s.acceleration.initial_relaxation = 0.5;
  try {
    run_reference(s, 1000, 10);
    FAIL() << "a diverging iteration ran through";
  } catch (const ConvergenceError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("diverges"), std::string::npos) << msg;
    EXPECT_NE(msg.find("window at step 0"), std::string::npos) << msg;
    EXPECT_NE(msg.find("loads residual"), std::string::npos) << msg;
  }
}

TEST(SerialImplicitScheme, UnconvergedWindowFollowsOnUnconverged) {
  // omega = 0.01 at r = 10 shrinks the error by 0.89 per iteration: 3 iterations cannot reach 1e-6.
  CouplingSettings s = implicit("serial-implicit", "constant");
  s.acceleration.initial_relaxation = 0.01;
  s.max_iterations = 3;
  EXPECT_THROW(
      {
        try {
          run_reference(s, 10, 5);
        } catch (const ConvergenceError& e) {
          EXPECT_NE(std::string(e.what()).find("not converged after coupling.max_iterations = 3"), std::string::npos)
              << e.what();
          throw;
        }
      },
      ConvergenceError);
  // Under "warn" the window is accepted after 3 iterations and the history says it was not converged.
  s.on_unconverged = OnUnconverged::Warn;
  const double dt = 0.2;
  Pair p = make_pair(dt, "bulk_modulus_pa = 2e7\ninjection_rate_m2_per_s = 1e-3\n", false);
  auto scheme = make_coupling_scheme(s, &p.solid, p.fluid.get());
  scheme->initialize(p.walls, p.loads);
  const WindowResult w = scheme->advance({0, 0, dt, 1});
  EXPECT_EQ(w.iterations, 3u);
  for (const protocol::Scalar& sc : w.scalars)
    if (sc.name == "converged") EXPECT_EQ(sc.value, 0.0);
}

TEST(ParallelImplicitScheme, RefusesAitkenWhoseScalarFactorCannotConverge) {
  const double dt = 0.01;
  Pair p = make_pair(dt, "bulk_modulus_pa = 1e6\ninjection_rate_m2_per_s = 1e-3\n", false);
  EXPECT_THROW(make_coupling_scheme(implicit("parallel-implicit", "aitken"), &p.solid, p.fluid.get()), std::invalid_argument);
}

TEST(ParallelImplicitScheme, ConstantRelaxationConvergesBelowItsBound) {
  // Jacobi: the error's factor is |1 - omega + i omega sqrt(r)|, below 1 for omega < 2 / (1 + r).
  CouplingSettings s = implicit("parallel-implicit", "constant");
  s.acceleration.initial_relaxation = 0.05;
  s.max_iterations = 2000;
  const RunOutcome run = run_reference(s, 10, 50);
  std::printf("[measured] parallel-implicit constant (omega 0.05) r = 10: %.1f iterations per window\n", run.mean_iterations);
  EXPECT_LT(run.max_error, time_error_bound(10, 50));
}

TEST(SerialImplicitScheme, HistoryScalarsNameTheMeasuresOfTheAcceptedIterate) {
  const double dt = 0.01;
  Pair p = make_pair(dt, "bulk_modulus_pa = 2e7\ninjection_rate_m2_per_s = 1e-3\n", false);
  auto scheme = make_coupling_scheme(implicit("serial-implicit", "iqn-ils"), &p.solid, p.fluid.get());
  scheme->initialize(p.walls, p.loads);
  const WindowResult w = scheme->advance({0, 0, dt, 1});
  std::map<std::string, double> by_name;
  for (const protocol::Scalar& sc : w.scalars) by_name[sc.name] = sc.value;
  EXPECT_LE(by_name.at("walls_change"), 1e-6);
  EXPECT_LE(by_name.at("loads_residual"), 1e-6);
  EXPECT_EQ(by_name.at("converged"), 1.0);
  ASSERT_EQ(w.reports.size(), 2u);
  // Sub-steps are summed over the iterations: one per iteration for this solid.
  EXPECT_EQ(w.reports[0].result.diagnostics.substeps, w.iterations);
}

// --- the incompressible reservoir -------------------------------------------------------

// V(p) = V0 + C p and V = V0 + Q t give p(t) = Q t / C exactly at every window end.
RunOutcome run_incompressible(const CouplingSettings& settings, std::uint64_t steps = 50) {
  const double T = 1.0, dt = T / static_cast<double>(steps), Q = 1e-3, C = 5e-10;
  Pair p = make_pair(dt, "injection_rate_m2_per_s = 1e-3\nconstraint_modulus_pa = 2.2e9\n", true);
  auto scheme = make_coupling_scheme(settings, &p.solid, p.fluid.get());
  scheme->initialize(p.walls, p.loads);
  RunOutcome out;
  double iterations = 0;
  for (std::uint64_t step = 0; step < steps; ++step) {
    const WindowResult w = scheme->advance({step, step * dt, dt, 1});
    iterations += w.iterations;
    const double exact = Q * (step + 1) * dt / C;
    out.max_error = std::max(out.max_error, std::abs(fluid_pressure(w) - exact) / (Q * T / C));
    ++out.windows;
  }
  out.mean_iterations = iterations / static_cast<double>(steps);
  return out;
}

TEST(IncompressibleReservoir, SerialExplicitCannotCoupleIt) {
  // K_c C / V0 = 1100: the explicit loop amplifies by about -1100 per window.
  CouplingSettings s;
  s.residual_tolerance = 1.0;
  EXPECT_THROW(run_incompressible(s), ConvergenceError);
}

TEST(IncompressibleReservoir, ImplicitSchemesHoldTheVolumeAndGiveThePressureOfTheCompliance) {
  for (const char* scheme : {"serial-implicit", "parallel-implicit"})
    for (const char* acceleration : {"aitken", "iqn-ils"}) {
      if (std::string(scheme) == "parallel-implicit" && std::string(acceleration) == "aitken") continue;  // refused
      const RunOutcome run = run_incompressible(implicit(scheme, acceleration, 1e-8));
      std::printf("[measured] incompressible %s %s: %.2f iterations per window, max error %.3g\n", scheme,
                  acceleration, run.mean_iterations, run.max_error);
      // No time error: the constraint holds at each window end. An accepted window's pressure
      // y is within |y - x| <= 1e-8 |y| (the loads limit) of the fixed point p = Q t / C, so
      // within 1e-8 of p(T) (measured 6e-13 to 7e-13).
      EXPECT_LT(run.max_error, 1e-8) << scheme << " " << acceleration;
    }
}

}  // namespace
}  // namespace hydrofrac::coupler

namespace hydrofrac::coupler {
namespace {

// --- the topology rule ------------------------------------------------------------------

// The compliant slot, which "inserts" a zero-area interface element (two opposite segments
// between its last two bottom nodes, element 1000) once its opening passes a threshold —
// inside whichever iteration that happens. Like the real solid it requires the loads it is
// given to be in the layout of the walls it last published, which Restore brings back.
class InsertingSlot final : public protocol::Solver {
 public:
  explicit InsertingSlot(double threshold_m) : threshold_m_(threshold_m) {}
  protocol::Role role() const override { return protocol::Role::Solid; }
  protocol::Ack configure(const protocol::Configure& c) override {
    protocol::Ack a = slot_.configure(c);
    inserted_ = loaded_new_segments_ = false;
    insertion_step_ = 0;
    published_segments_ = a.output.wall_mesh->segments.size();
    return a;
  }
  protocol::AdvanceResult advance(const protocol::Advance& request) override {
    if (request.input.wall_loads && request.input.wall_loads->segments.size() != published_segments_)
      throw std::runtime_error("loads for " + std::to_string(request.input.wall_loads->segments.size()) +
                               " segments; published " + std::to_string(published_segments_));
    if (request.input.wall_loads && inserted_)
      for (std::size_t s = published_segments_ - 2; s < published_segments_; ++s)
        loaded_new_segments_ = loaded_new_segments_ || request.input.wall_loads->segments[s].wetted;
    protocol::Advance to_slot = request;
    if (to_slot.input.wall_loads && inserted_) to_slot.input.wall_loads->segments.resize(published_segments_ - 2);
    protocol::AdvanceResult r = slot_.advance(to_slot);
    if (slot_.opening_m() > threshold_m_ && !inserted_) inserted_ = true, insertion_step_ = request.step;
    if (inserted_) {
      protocol::WallMesh& m = *r.output.wall_mesh;
      const std::uint32_t a = 3, b = 4;  // bottom wall nodes 3 and 4 of 5
      m.segments.push_back({a, b, 1000, 0});
      m.segments.push_back({b, a, 1000, 1});
      m.topology_version = 2;
    }
    published_segments_ = r.output.wall_mesh->segments.size();
    return r;
  }
  void checkpoint(std::uint32_t id) override {
    slot_.checkpoint(id);
    saved_[id] = {inserted_, published_segments_, insertion_step_};
  }
  void restore(std::uint32_t id) override {
    slot_.restore(id);
    std::tie(inserted_, published_segments_, insertion_step_) = saved_.at(id);
  }
  bool loaded_new_segments() const { return loaded_new_segments_; }
  std::uint64_t insertion_step() const { return insertion_step_; }

 private:
  reference::CompliantSlot slot_;
  double threshold_m_;
  bool inserted_ = false, loaded_new_segments_ = false;
  std::size_t published_segments_ = 0;
  std::uint64_t insertion_step_ = 0;
  std::map<std::uint32_t, std::tuple<bool, std::size_t, std::uint64_t>> saved_;
};

TEST(SerialImplicitScheme, AnInsertionInsideAWindowKeepsTheWindowsLayoutAndLoadsTheNewSegmentsNextWindow) {
  const double dt = 0.01;
  auto solver = std::make_unique<InsertingSlot>(1.0e-3 + 5e-10 * 2e5);  // at about 0.2 MPa
  InsertingSlot* slot = solver.get();
  InProcessParticipant solid(std::move(solver), "solid");
  InProcessParticipant fluid(std::make_unique<reference::CompressibleReservoir>(), "fluid");
  protocol::Configure conf{"length_m = 1.0\nopening_m = 1e-3\ncompliance_m_per_pa = 5e-10\nrelaxation = 1.0\nwall_nodes = 5\n",
                           0, dt, 1, 1, 0.1, 1};
  const auto walls = solid.configure(conf).output;
  conf.scene = "bulk_modulus_pa = 2e9\ninjection_rate_m2_per_s = 1e-3\n";
  const auto loads = fluid.configure(conf).output;
  for (const char* scheme : {"serial-implicit", "parallel-implicit"}) {
    SCOPED_TRACE(scheme);
    auto s = make_coupling_scheme(implicit(scheme, "iqn-ils"), &solid, &fluid);
    s->initialize(walls, loads);
    const testing::ReferenceProblem ref{1.0, 1e-3, 5e-10, 2e9, 1e-3};
    double worst_error = 0;
    for (std::uint64_t step = 0; step < 30; ++step) {
      // Throws if the solid is ever given loads in another layout than it published.
      const WindowResult w = s->advance({step, step * dt, dt, 1});
      for (const protocol::Scalar& sc : w.scalars)
        if (sc.name == "converged") EXPECT_EQ(sc.value, 1.0) << "step " << step;
      // The inserted element encloses no area: the closed form still holds.
      const double e = std::abs(fluid_pressure(w) - ref.pressure_pa((step + 1) * dt)) / ref.pressure_pa(0.3);
      worst_error = std::max(worst_error, e);
      EXPECT_LT(e, time_error_bound(1000, 30, 0.3));
    }
    // Measured 5.0e-6 against the bound 1.5 x 3.3e-6 + 1e-6 (dt = 0.01 over 0.3 s).
    (void)worst_error;
    EXPECT_GT(slot->insertion_step(), 0u);
    EXPECT_LT(slot->insertion_step(), 29u);
    EXPECT_EQ(s->walls().wall_mesh->segments.size(), 2u * 5u + 2u);
    EXPECT_TRUE(slot->loaded_new_segments()) << "the new segments never carried a load";
    // Fresh participants for the next scheme.
    solid.configure(conf = {"length_m = 1.0\nopening_m = 1e-3\ncompliance_m_per_pa = 5e-10\nrelaxation = 1.0\nwall_nodes = 5\n",
                            0, dt, 1, 1, 0.1, 1});
    conf.scene = "bulk_modulus_pa = 2e9\ninjection_rate_m2_per_s = 1e-3\n";
    fluid.configure(conf);
  }
}

}  // namespace
}  // namespace hydrofrac::coupler
