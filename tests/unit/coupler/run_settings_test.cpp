// Scene files as the coupler reads them: defaults, the participants a scene needs, and errors
// that name the key.
#include "hydrofrac/coupler/run_settings.hpp"

#include <gtest/gtest.h>

namespace hydrofrac::coupler {
namespace {

using protocol::SceneError;

const std::string kBase = "[run]\nend_time_s = 1.0\ndt_s = 0.01\n";

std::string error_of(const std::string& text) {
  try {
    read_run_settings(text, "scene.toml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(RunSettings, ReadsTheScheduleAndOnlyTheParticipantsPresent) {
  const auto s = read_run_settings(kBase + "[solid]\nexecutable = \"s\"\nlength_m = 2.0\n", "scene.toml");
  EXPECT_EQ(s.schedule.n_steps, 100u);
  EXPECT_EQ(s.schedule.coupling_window, 1u);
  ASSERT_EQ(s.participants.size(), 1u);
  EXPECT_EQ(s.participants[0].role, protocol::Role::Solid);
  EXPECT_EQ(s.find(protocol::Role::Fluid), nullptr);
  EXPECT_NE(s.participants[0].section_toml.find("length_m"), std::string::npos);
}

// coupling.substeps: a count, "auto" (0: the solid picks it), or absent — 1, or "auto" in an
// until_converged scene (a static solve needs no fixed count; the solid takes its stable step).
TEST(RunSettings, SubstepsAreACountOrAutoAndAutoByDefaultWhenRelaxedUntilConverged) {
  const std::string solid = "[solid]\nexecutable = \"s\"\n";
  EXPECT_EQ(read_run_settings(kBase + "[coupling]\nsubsteps = 7\n" + solid, "s.toml").coupling.substeps, 7u);
  EXPECT_EQ(read_run_settings(kBase + "[coupling]\nsubsteps = \"auto\"\n" + solid, "s.toml").coupling.substeps, 0u);
  EXPECT_EQ(read_run_settings(kBase + solid, "s.toml").coupling.substeps, 1u);
  const auto relaxed = read_run_settings(kBase + "[coupling]\nuntil_converged = true\n" + solid, "s.toml");
  EXPECT_EQ(relaxed.coupling.substeps, 0u);
  EXPECT_FALSE(relaxed.coupling.max_substeps_given);
  EXPECT_NE(error_of(kBase + "[coupling]\nsubsteps = \"many\"\n" + solid).find("'coupling.substeps' = \"many\""),
            std::string::npos);
}

TEST(RunSettings, MissingKey) {
  const std::string msg = error_of("[run]\nend_time_s = 1.0\n[solid]\nexecutable = \"s\"\n");
  EXPECT_NE(msg.find("'run.dt_s' is missing"), std::string::npos) << msg;
}

TEST(RunSettings, WrongType) {
  const std::string msg = error_of(kBase + "[coupling]\nmax_substeps = \"many\"\n[solid]\nexecutable = \"s\"\n");
  EXPECT_NE(msg.find("'coupling.max_substeps' must be an integer, got a string (\"many\")"), std::string::npos) << msg;
}

TEST(RunSettings, OutOfRange) {
  const std::string msg = error_of(kBase + "[coupling]\nsubsteps = 0\n[solid]\nexecutable = \"s\"\n");
  EXPECT_NE(msg.find("'coupling.substeps' = 0 is out of range"), std::string::npos) << msg;
}

TEST(RunSettings, UnknownSchemeIsNamed) {
  const std::string msg = error_of(kBase + "[coupling]\nscheme = \"aitken\"\n[solid]\nexecutable = \"s\"\n");
  EXPECT_NE(msg.find("'coupling.scheme' = \"aitken\""), std::string::npos) << msg;
}

TEST(RunSettings, ReadsTheImplicitSchemesKeys) {
  const auto s = read_run_settings(kBase + "[coupling]\nscheme = \"serial-implicit\"\nacceleration = \"aitken\"\n"
                                           "initial_relaxation = 0.3\nmax_iterations = 12\nwalls_limit = 1e-5\n"
                                           "loads_limit = 2e-5\nwindows_reused = 3\nmax_used_iterations = 40\n"
                                           "filter = \"qr1\"\nfilter_limit = 1e-3\ndivergence_factor = 50\n"
                                           "[solid]\nexecutable = \"s\"\n[fluid]\nexecutable = \"f\"\n",
                                   "scene.toml");
  EXPECT_TRUE(s.coupling.implicit());
  EXPECT_EQ(s.coupling.acceleration.kind, "aitken");
  EXPECT_EQ(s.coupling.acceleration.initial_relaxation, 0.3);
  EXPECT_EQ(s.coupling.max_iterations, 12u);
  EXPECT_EQ(s.coupling.walls_limit, 1e-5);
  EXPECT_EQ(s.coupling.loads_limit, 2e-5);
  EXPECT_EQ(s.coupling.acceleration.windows_reused, 3u);
  EXPECT_EQ(s.coupling.acceleration.max_used_iterations, 40u);
  EXPECT_EQ(s.coupling.acceleration.filter, "qr1");
  EXPECT_EQ(s.coupling.acceleration.filter_limit, 1e-3);
  EXPECT_EQ(s.coupling.divergence_factor, 50.0);
  // Defaults: IQN-ILS with preCICE's starting values.
  const auto d = read_run_settings(kBase + "[coupling]\nscheme = \"parallel-implicit\"\n[solid]\nexecutable = \"s\"\n", "x");
  EXPECT_EQ(d.coupling.acceleration.kind, "iqn-ils");
  EXPECT_EQ(d.coupling.acceleration.initial_relaxation, 0.1);
  EXPECT_EQ(d.coupling.acceleration.filter, "qr2");
}

TEST(RunSettings, ImplicitKeysUnderAnExplicitSchemeAndBadValuesAreNamed) {
  const std::string tail = "[solid]\nexecutable = \"s\"\n";
  EXPECT_NE(error_of(kBase + "[coupling]\nacceleration = \"iqn-ils\"\n" + tail).find("'coupling.acceleration' is for the implicit schemes"),
            std::string::npos);
  EXPECT_NE(error_of(kBase + "[coupling]\nscheme = \"serial-implicit\"\nacceleration = \"broyden\"\n" + tail)
                .find("'coupling.acceleration' = \"broyden\""),
            std::string::npos);
  EXPECT_NE(error_of(kBase + "[coupling]\nscheme = \"serial-implicit\"\nfilter = \"qr3\"\n" + tail).find("'coupling.filter' = \"qr3\""),
            std::string::npos);
  EXPECT_NE(error_of(kBase + "[coupling]\nscheme = \"parallel-implicit\"\nacceleration = \"aitken\"\n" + tail)
                .find("does not converge under coupling.scheme = \"parallel-implicit\""),
            std::string::npos);
  EXPECT_NE(error_of(kBase + "[coupling]\nscheme = \"serial-implicit\"\nmax_iterations = 0\n" + tail).find("'coupling.max_iterations' = 0"),
            std::string::npos);
}

TEST(RunSettings, AutoTimeStepNeedsAFluidAndOnlyTheWordAuto) {
  const std::string base = "[run]\nend_time_s = 1.0\n";
  const auto s = read_run_settings(base + "dt_s = \"auto\"\n[fluid]\nexecutable = \"f\"\n", "scene.toml");
  EXPECT_TRUE(s.schedule.dt_auto);
  EXPECT_EQ(s.schedule.dt_s, 0.0);
  EXPECT_NE(error_of(base + "dt_s = \"auto\"\n[solid]\nexecutable = \"s\"\n").find("there is no [fluid]"), std::string::npos);
  EXPECT_NE(error_of(base + "dt_s = \"fast\"\n[fluid]\nexecutable = \"f\"\n").find("'run.dt_s' = \"fast\""), std::string::npos);
}

TEST(RunSettings, SceneWithoutSolversIsAnError) {
  EXPECT_NE(error_of(kBase).find("neither a [solid] nor a [fluid]"), std::string::npos);
}

TEST(RunSettings, HeartbeatTimeoutMustSpanSeveralIntervals) {
  const std::string msg = error_of(kBase + "[transport]\nheartbeat_interval_s = 0.5\nheartbeat_timeout_s = 0.6\n"
                                   "[solid]\nexecutable = \"s\"\n");
  EXPECT_NE(msg.find("'transport.heartbeat_timeout_s' = 0.6 is out of range"), std::string::npos) << msg;
}

TEST(RunSettings, EndpointMustBeTcpOrIpc) {
  EXPECT_NE(error_of(kBase + "[transport]\nendpoint = \"udp://x\"\n[solid]\nexecutable = \"s\"\n")
                .find("'transport.endpoint'"),
            std::string::npos);
}

}  // namespace
}  // namespace hydrofrac::coupler
