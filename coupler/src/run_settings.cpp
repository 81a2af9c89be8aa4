#include "hydrofrac/coupler/run_settings.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace hydrofrac::coupler {

using protocol::Bounds;
using protocol::SceneError;
using protocol::SceneTable;

const ParticipantSpec* RunSettings::find(protocol::Role role) const {
  for (const ParticipantSpec& p : participants)
    if (p.role == role) return &p;
  return nullptr;
}

namespace {

ParticipantSpec read_participant(const SceneTable& section, protocol::Role role) {
  ParticipantSpec spec;
  spec.role = role;
  spec.executable = section.string("executable");
  spec.section_toml = section.to_toml();
  return spec;
}

// The keys of the implicit schemes; each one is an error under an explicit scheme (it would
// silently do nothing).
void read_implicit_settings(const SceneTable& c, const std::string& source, CouplingSettings& cs) {
  static const char* keys[] = {"acceleration", "initial_relaxation", "max_iterations", "windows_reused",
                               "max_used_iterations", "filter", "filter_limit", "walls_limit", "loads_limit",
                               "divergence_factor", "trace"};
  if (!cs.implicit()) {
    for (const char* k : keys)
      if (c.has(k))
        throw SceneError("scene '" + source + "': key 'coupling." + k + "' is for the implicit schemes; coupling.scheme = \"" +
                         cs.scheme + "\" does not iterate (use \"serial-implicit\" or \"parallel-implicit\")");
    return;
  }
  AccelerationSettings& a = cs.acceleration;
  a.kind = c.string_or("acceleration", a.kind);
  if (a.kind != "constant" && a.kind != "aitken" && a.kind != "iqn-ils")
    throw SceneError("scene '" + source + "': key 'coupling.acceleration' = \"" + a.kind +
                     "\" must be \"constant\", \"aitken\" or \"iqn-ils\"");
  // Constant relaxation converges only for omega < 2 / (1 + r); above 1 it extrapolates.
  a.initial_relaxation = c.number_or("initial_relaxation", a.kind == "constant" ? 0.5 : a.initial_relaxation, {1e-9, 2.0});
  a.windows_reused = static_cast<std::uint32_t>(c.integer_or("windows_reused", a.windows_reused, {0, 1e4}));
  a.max_used_iterations = static_cast<std::uint32_t>(c.integer_or("max_used_iterations", a.max_used_iterations, {1, 1e4}));
  if (cs.scheme == "parallel-implicit" && a.kind == "aitken")
    throw SceneError("scene '" + source + "': key 'coupling.acceleration' = \"aitken\" does not converge under "
                     "coupling.scheme = \"parallel-implicit\" (the Jacobi iteration's eigenvalues are complex, "
                     "docs/coupling.md); use \"iqn-ils\" or \"constant\"");
  a.filter = c.string_or("filter", a.filter);
  if (a.filter != "qr1" && a.filter != "qr2" && a.filter != "none")
    throw SceneError("scene '" + source + "': key 'coupling.filter' = \"" + a.filter + "\" must be \"qr1\", \"qr2\" or \"none\"");
  a.filter_limit = c.number_or("filter_limit", a.filter_limit, {0.0, 1.0});
  cs.max_iterations = static_cast<std::uint32_t>(c.integer_or("max_iterations", cs.max_iterations, {1, 1e6}));
  cs.walls_limit = c.number_or("walls_limit", cs.walls_limit, Bounds::positive());
  cs.loads_limit = c.number_or("loads_limit", cs.loads_limit, Bounds::positive());
  cs.divergence_factor = c.number_or("divergence_factor", cs.divergence_factor, Bounds::at_least(1.0));
  cs.trace = c.boolean_or("trace", false);
}

}  // namespace

void set_step_count(RunSettings& s) {
  const double steps = std::round(s.schedule.end_time_s / s.schedule.dt_s);
  if (!(steps >= 1 && steps <= 1e12))
    throw SceneError("scene '" + s.scene_path + "': run.end_time_s / run.dt_s = " + std::to_string(steps) +
                     " fluid steps; must be between 1 and 1e12");
  s.schedule.n_steps = static_cast<std::uint64_t>(steps);
}

RunSettings read_run_settings(const std::string& scene_text, const std::string& source) {
  const SceneTable scene = SceneTable::parse(scene_text, source);
  RunSettings s;
  s.scene_path = source;
  s.scene_text = scene_text;

  const SceneTable run = scene.section("run");
  s.name = run.string_or("name", "run");
  s.output_path = run.string_or("output", "results/" + s.name + ".h5");
  s.schedule.end_time_s = run.number("end_time_s", Bounds::positive());
  if (run.is_string("dt_s")) {
    if (run.string("dt_s") != "auto")
      throw SceneError("scene '" + source + "': key 'run.dt_s' = \"" + run.string("dt_s") +
                       "\" must be a number of seconds or \"auto\"");
    s.schedule.dt_auto = true;
  } else {
    s.schedule.dt_s = run.number("dt_s", Bounds::positive());
  }
  s.schedule.coupling_window = static_cast<std::uint32_t>(run.integer_or("coupling_window", 1, {1, 1e6}));
  if (!s.schedule.dt_auto) set_step_count(s);
  s.progress_interval_s = run.number_or("progress_interval_s", s.progress_interval_s, Bounds::positive());
  s.output_interval_s = run.number_or("output_interval_s", s.schedule.end_time_s / 50, Bounds::positive());
  s.write_fields = run.boolean_or("fields", true);
  s.restart_interval_s = run.number_or("restart_interval_s", 0.0, Bounds::at_least(0.0));

  if (auto c = scene.optional_section("coupling")) {
    s.coupling.scheme = c->string_or("scheme", s.coupling.scheme);
    const std::string& scheme = s.coupling.scheme;
    if (scheme != "serial-explicit" && scheme != "serial-explicit-relaxed" && scheme != "parallel-explicit" &&
        !s.coupling.implicit())
      throw SceneError("scene '" + source + "': key 'coupling.scheme' = \"" + scheme +
                       "\" is not a known scheme (known: " + kKnownSchemes + ")");
    read_implicit_settings(*c, source, s.coupling);
    if (s.coupling.scheme == "serial-explicit-relaxed")
      s.coupling.load_relaxation = c->number("load_relaxation", {1e-6, 1.0});
    else if (c->has("load_relaxation"))
      throw SceneError("scene '" + source + "': key 'coupling.load_relaxation' needs coupling.scheme = "
                       "\"serial-explicit-relaxed\"");
    s.coupling.until_converged = c->boolean_or("until_converged", false);
    // "auto" (the default of an until_converged scene): the solid takes the count that puts its
    // DR step just below its stable step, and says it at Configure.
    if (c->is_string("substeps")) {
      if (c->string("substeps") != "auto")
        throw SceneError("scene '" + source + "': key 'coupling.substeps' = \"" + c->string("substeps") +
                         "\" must be a count or \"auto\"");
      s.coupling.substeps = 0;
    } else {
      s.coupling.substeps =
          static_cast<std::uint32_t>(c->integer_or("substeps", s.coupling.until_converged ? 0 : 1, {1, 1e9}));
    }
    s.coupling.residual_tolerance = c->number_or("residual_tolerance", s.coupling.residual_tolerance, Bounds::positive());
    s.coupling.max_unconverged_share =
        c->number_or("max_unconverged_share", s.coupling.max_unconverged_share, Bounds::positive());
    s.coupling.max_substeps_given = c->has("max_substeps");
    s.coupling.max_substeps = static_cast<std::uint32_t>(
        c->integer_or("max_substeps", 100 * static_cast<std::int64_t>(std::max<std::uint32_t>(s.coupling.substeps, 1)), {1, 4e9}));
    const std::string policy = c->string_or("on_unconverged", "warn");
    if (policy == "warn") s.coupling.on_unconverged = OnUnconverged::Warn;
    else if (policy == "error") s.coupling.on_unconverged = OnUnconverged::Error;
    else
      throw SceneError("scene '" + source + "': key 'coupling.on_unconverged' = \"" + policy +
                       "\" must be \"warn\" or \"error\"");
  }

  if (auto t = scene.optional_section("transport")) {
    TransportSettings& tr = s.transport;
    tr.endpoint = t->string_or("endpoint", tr.endpoint);
    if (tr.endpoint.rfind("tcp://", 0) != 0 && tr.endpoint.rfind("ipc://", 0) != 0)
      throw SceneError("scene '" + source + "': key 'transport.endpoint' = \"" + tr.endpoint +
                       "\" must start with tcp:// or ipc://");
    tr.heartbeat_interval_s = t->number_or("heartbeat_interval_s", tr.heartbeat_interval_s, {1e-3, 60});
    tr.heartbeat_timeout_s = t->number_or("heartbeat_timeout_s", 8 * tr.heartbeat_interval_s,
                                          Bounds::at_least(2 * tr.heartbeat_interval_s));
    tr.connect_timeout_s = t->number_or("connect_timeout_s", tr.connect_timeout_s, Bounds::positive());
    tr.reply_timeout_s = t->number_or("reply_timeout_s", tr.reply_timeout_s, Bounds::positive());
    tr.max_message_bytes = t->integer_or("max_message_bytes", tr.max_message_bytes, {1024, 4e12});
    tr.curve = t->boolean_or("curve", false);
    if (tr.curve) {
      tr.secret_key_file = t->string("secret_key_file");
      tr.authorized_keys_file = t->string("authorized_keys_file");
      tr.participant_key_dir = t->string_or("participant_key_dir", "");
    } else {
      for (const char* k : {"secret_key_file", "authorized_keys_file", "participant_key_dir"})
        if (t->has(k))
          throw SceneError("scene '" + source + "': key 'transport." + k + "' needs transport.curve = true");
    }
  }

  if (auto solid = scene.optional_section("solid")) s.participants.push_back(read_participant(*solid, protocol::Role::Solid));
  if (auto fluid = scene.optional_section("fluid")) s.participants.push_back(read_participant(*fluid, protocol::Role::Fluid));
  if (s.participants.empty())
    throw SceneError("scene '" + source + "' has neither a [solid] nor a [fluid] section: nothing to run");
  if (s.schedule.dt_auto && !s.find(protocol::Role::Fluid))
    throw SceneError("scene '" + source + "': run.dt_s = \"auto\" lets the fluid choose the step, but there is no [fluid]");
  return s;
}

RunSettings read_run_settings(const std::string& scene_path) {
  std::ifstream in(scene_path);
  if (!in) throw SceneError("cannot open scene file '" + scene_path + "'");
  std::stringstream text;
  text << in.rdbuf();
  return read_run_settings(text.str(), scene_path);
}

}  // namespace hydrofrac::coupler
