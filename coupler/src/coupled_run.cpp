#include "hydrofrac/coupler/coupled_run.hpp"

#include <algorithm>
#include <filesystem>
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <limits>

#include "hydrofrac/coupler/convergence_monitor.hpp"
#include "hydrofrac/coupler/coupling_scheme.hpp"
#include "hydrofrac/coupler/participant.hpp"
#include "hydrofrac/coupler/process_launcher.hpp"
#include "hydrofrac/coupler/progress_meter.hpp"
#include "hydrofrac/coupler/restart_points.hpp"
#include "hydrofrac/coupler/run_file.hpp"
#include "hydrofrac/coupler/session.hpp"
#include "hydrofrac/coupler/wall_snapshots.hpp"
#include "hydrofrac/messages/curve_keys.hpp"
#include "hydrofrac/messages/errors.hpp"

namespace hydrofrac::coupler {

namespace {

// Six significant digits: std::to_string's fixed six decimals print a 5.8e-8 s step as 0.000000.
std::string significant(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  for (std::size_t at = 0, end; (end = text.find('\n', at)) != std::string::npos; at = end + 1)
    lines.push_back(text.substr(at, end - at));
  return lines;
}

void note(std::FILE* log, const std::string& text) {
  if (log) {
    std::fprintf(log, "[coupler] %s\n", text.c_str());
    std::fflush(log);
  }
}

// The history columns, fixed by the first window: coupler timings, then per participant its
// residual, sub-steps, timings and interface scalars.
class HistoryRow {
 public:
  std::vector<std::string> define(const WindowResult& first) {
    names_ = {"time_s", "step", "coupler/wall_s", "coupler/window_s", "coupler/comm_s", "coupler/iterations"};
    for (const protocol::Scalar& s : first.scalars) names_.push_back("coupler/" + s.name);
    for (const ParticipantReport& r : first.reports) {
      const std::string p = r.participant->name() + "/";
      for (const char* n : {"residual", "substeps", "compute_s", "comm_wait_s"}) names_.push_back(p + n);
      for (const protocol::Scalar& s : r.result.diagnostics.scalars) names_.push_back(p + s.name);
    }
    index();
    return names_;
  }
  // The columns of a run continued from a restart point.
  void resume(std::vector<std::string> names) {
    names_ = std::move(names);
    index();
  }

  // Fills the row; a scalar a participant stops sending is recorded as NaN (and said once).
  const std::vector<double>& fill(const WindowResult& w, double time_s, double step, double wall_s,
                                  double window_s, double* comm_total, std::FILE* log) {
    row_.assign(names_.size(), std::numeric_limits<double>::quiet_NaN());
    double comm = 0;
    set("time_s", time_s);
    set("step", step);
    set("coupler/wall_s", wall_s);
    set("coupler/window_s", window_s);
    set("coupler/iterations", w.iterations);
    for (const protocol::Scalar& s : w.scalars) set("coupler/" + s.name, s.value);
    for (const ParticipantReport& r : w.reports) {
      const std::string p = r.participant->name() + "/";
      const protocol::Diagnostics& d = r.result.diagnostics;
      const double wait = std::max(0.0, r.round_trip_s - d.wall_seconds);
      comm += wait;
      set(p + "residual", d.residual);
      set(p + "substeps", d.substeps);
      set(p + "compute_s", d.wall_seconds);
      set(p + "comm_wait_s", wait);
      for (const protocol::Scalar& s : d.scalars)
        if (!set(p + s.name, s.value) && warned_.insert(p + s.name).second)
          note(log, "warning: '" + p + s.name + "' was not reported in the first window; it is not recorded");
    }
    set("coupler/comm_s", comm);
    *comm_total += comm;
    return row_;
  }

 private:
  bool set(const std::string& name, double v) {
    auto it = index_.find(name);
    if (it == index_.end()) return false;
    row_[it->second] = v;
    return true;
  }
  void index() {
    index_.clear();
    for (std::size_t i = 0; i < names_.size(); ++i) index_[names_[i]] = i;
  }
  std::vector<std::string> names_;
  std::map<std::string, std::size_t> index_;
  std::vector<double> row_;
  std::set<std::string> warned_;
};

}  // namespace

bool is_loopback_endpoint(const std::string& endpoint) {
  if (endpoint.rfind("ipc://", 0) == 0 || endpoint.rfind("inproc://", 0) == 0) return true;
  if (endpoint.rfind("tcp://", 0) != 0) return false;
  std::string host = endpoint.substr(6);
  host = host.substr(host.find(';') == std::string::npos ? 0 : host.find(';') + 1);  // source;destination
  if (!host.empty() && host[0] == '[') host = host.substr(1, host.find(']') - 1);      // [::1]:port
  else host = host.substr(0, host.rfind(':'));
  return host.rfind("127.", 0) == 0 || host == "localhost" || host == "::1";
}

RunSummary run_coupled(RunSettings settings, const RunOptions& options) {
  using Clock = std::chrono::steady_clock;
  if (!options.endpoint_override.empty()) settings.transport.endpoint = options.endpoint_override;
  if (!settings.transport.curve && !options.insecure && !is_loopback_endpoint(settings.transport.endpoint))
    throw protocol::SceneError(
        "the coupler would listen on " + settings.transport.endpoint +
        ", which other machines can reach, without authentication: anyone there could join the run. Set "
        "[transport] curve = true with keys from hydrofrac-keygen (README, \"Running the solvers on other machines\"), "
        "or pass --insecure to accept any peer");
  if (settings.transport.curve && !options.external && settings.transport.participant_key_dir.empty())
    throw protocol::SceneError("transport.curve = true: the coupler starts the participants itself, so it needs "
                               "transport.participant_key_dir (the folder with their <role>.key files), or run with "
                               "--external and start them with --curve-key and --coupler-key");
  if (!options.output_override.empty()) settings.output_path = options.output_override;

  // Continuing a stopped run: its last complete restart point, checked against this scene.
  const bool resuming = !options.restart_from.empty();
  if (resuming) settings.output_path = options.restart_from;
  RestartPoints restarts(settings.output_path);
  std::optional<protocol::StateReader> point;
  if (resuming) {
    point.emplace(restarts.last());
    if (point->text("run/scene") != settings.scene_text)
      throw protocol::SceneError("the scene '" + settings.scene_path + "' differs from the one the run in '" +
                                 settings.output_path + "' was started with (its /scene): a restart continues the same run");
  }
  std::unique_ptr<RunFile> file_owner =
      resuming ? std::make_unique<RunFile>(settings.output_path,
                                           RunFile::Resume{split_lines(point->text("run/columns")),
                                                           static_cast<hsize_t>(point->integer("run/rows"))})
               : std::make_unique<RunFile>(settings.output_path, settings.scene_text);
  RunFile& file = *file_owner;
  file.set_attribute("scene_path", settings.scene_path);
  file.set_attribute("scheme", settings.coupling.scheme);
  RunSummary summary;
  summary.output_path = settings.output_path;
  std::uint64_t step = resuming ? static_cast<std::uint64_t>(point->integer("run/step")) : 0;

  // Declared before the session so that children are stopped after the session is gone.
  ProcessLauncher launcher;
  std::unique_ptr<Session> session;
  try {
    session = std::make_unique<Session>(settings.transport);
    note(options.log, "scene '" + settings.scene_path + "': " +
                          (settings.schedule.dt_auto ? std::string("dt chosen by the fluid")
                                                     : std::to_string(settings.schedule.n_steps) + " fluid steps of " +
                                                           significant(settings.schedule.dt_s) + " s") +
                          ", window k = " +
                          std::to_string(settings.schedule.coupling_window) + ", n_sc = " +
                          (settings.coupling.substeps ? std::to_string(settings.coupling.substeps)
                                                      : std::string("chosen by the solid")) +
                          ", endpoint " + session->endpoint());

    // CURVE: the participants get the coupler's public key on their command line.
    const std::string coupler_public_key =
        settings.transport.curve ? protocol::read_curve_key_file(settings.transport.secret_key_file).public_z85 : "";
    std::vector<protocol::Role> roles;
    for (const ParticipantSpec& p : settings.participants) {
      roles.push_back(p.role);
      const std::string role(protocol::to_string(p.role));
      std::vector<std::string> args{"--connect", session->endpoint(), "--name", role, "--timeout",
                                    std::to_string(settings.transport.heartbeat_timeout_s)};
      if (settings.transport.curve && !settings.transport.participant_key_dir.empty())
        args.insert(args.end(), {"--curve-key", settings.transport.participant_key_dir + "/" + role + ".key",
                                 "--coupler-key", coupler_public_key});
      args.insert(args.end(), p.extra_args.begin(), p.extra_args.end());
      if (options.external) {
        note(options.log, "waiting for the " + role + " participant: start  " + p.executable + " --connect " +
                              session->endpoint() + " --name " + role +
                              (settings.transport.curve
                                   ? " --curve-key " + role + ".key --coupler-key " + coupler_public_key
                                   : std::string()));
      } else {
        launcher.start(role, p.executable, args);
      }
    }
    session->set_probe([&launcher](const std::string& context) { launcher.check(context); });
    session->await_participants(roles);
    if (settings.restart_interval_s > 0 || resuming)
      for (protocol::Role role : roles) {
        const auto& caps = session->peer(role).capabilities;
        if (std::find(caps.begin(), caps.end(), "restart") == caps.end())
          throw protocol::SceneError("the " + std::string(protocol::to_string(role)) + " participant ('" +
                                     settings.find(role)->executable +
                                     "') cannot write restart files: remove run.restart_interval_s, or use a solver "
                                     "that can (docs/reliability.md, \"Restart\")");
      }

    std::map<protocol::Role, std::unique_ptr<Participant>> participants;
    protocol::InterfaceData initial[2];
    // With run.dt_s = "auto" the fluid is configured first, with dt 0, and answers with the
    // step it chose (scalar "dt_s" of its Ack); everyone else gets that step.
    std::vector<const ParticipantSpec*> order;
    for (const ParticipantSpec& p : settings.participants) order.push_back(&p);
    if (settings.schedule.dt_auto)
      std::stable_partition(order.begin(), order.end(), [](const ParticipantSpec* p) { return p->role == protocol::Role::Fluid; });
    for (const ParticipantSpec* p : order) {
      auto remote = std::make_unique<RemoteParticipant>(*session, p->role);
      protocol::Configure configure{p->section_toml,
                                    0.0,
                                    settings.schedule.dt_s,
                                    settings.coupling.substeps,
                                    settings.schedule.coupling_window,
                                    settings.transport.heartbeat_interval_s,
                                    settings.transport.heartbeat_timeout_s};
      if (settings.write_fields) {
        // Beside the result file: <stem>.<role>.h5 (on the participant's machine when it runs
        // elsewhere), with its own XDMF.
        const std::filesystem::path out(file.path());
        // A continued run writes its fields to new files (<stem>.<role>.from-<step>.h5): the
        // stopped run's stay as they were.
        const std::string from = resuming ? ".from-" + std::to_string(step) : "";
        configure.fields_path =
            (out.parent_path() / (out.stem().string() + "." + std::string(protocol::to_string(p->role)) + from + ".h5"))
                .string();
        file.set_attribute(std::string(protocol::to_string(p->role)) + "_fields", configure.fields_path);
      }
      const protocol::Ack ack = remote->configure(configure);
      initial[static_cast<int>(p->role)] = ack.output;
      if (settings.schedule.dt_auto && settings.schedule.dt_s == 0) {
        for (const protocol::Scalar& s : ack.diagnostics.scalars)
          if (s.name == "dt_s") settings.schedule.dt_s = s.value;
        if (!(settings.schedule.dt_s > 0))
          throw protocol::PeerError("participant '" + remote->name() +
                                    "' was asked to choose the time step (run.dt_s = \"auto\") but answered none");
        set_step_count(settings);
        note(options.log, "time step chosen by " + remote->name() + ": dt = " + significant(settings.schedule.dt_s) +
                              " s, " + std::to_string(settings.schedule.n_steps) + " steps");
      }
      if (p->role == protocol::Role::Solid && settings.coupling.substeps == 0) {
        // coupling.substeps = "auto": the solid answers the count it took (scalar "substeps").
        for (const protocol::Scalar& s : ack.diagnostics.scalars)
          if (s.name == "substeps") settings.coupling.substeps = static_cast<std::uint32_t>(s.value);
        if (settings.coupling.substeps == 0)
          throw protocol::PeerError("participant '" + remote->name() +
                                    "' was asked to choose the sub-step count (coupling.substeps = \"auto\") but answered none");
        if (!settings.coupling.max_substeps_given) settings.coupling.max_substeps = 100 * settings.coupling.substeps;
        note(options.log, "sub-steps chosen by " + remote->name() + ": n_sc = " + std::to_string(settings.coupling.substeps) +
                              " (DR step " + significant(settings.schedule.dt_s / settings.coupling.substeps) + " s)");
      }
      note(options.log, "configured " + remote->name() + " (pid " + std::to_string(session->peer(p->role).pid) +
                            " on " + session->peer(p->role).host +
                            (session->peer(p->role).address.empty() ? "" : ", from " + session->peer(p->role).address) +
                            ")");
      participants[p->role] = std::move(remote);
    }
    if (resuming) {
      if (settings.schedule.dt_s != point->scalar("run/dt_s"))
        throw protocol::SceneError("the time step " + significant(settings.schedule.dt_s) + " s differs from the " +
                                   significant(point->scalar("run/dt_s")) + " s of the run being continued");
      const auto files = restarts.participant_files(*point);
      for (auto& [role, p] : participants) {
        auto it = files.find(role);
        if (it == files.end())
          throw std::runtime_error("the restart point " + restarts.coupler_path() + " has no file for the " +
                                   p->name() + " participant");
        p->read_restart(it->second);
      }
      restarts.continue_after(*point);
      file.set_attribute("restarted_at_step", static_cast<double>(step));
      note(options.log, "continuing from the restart point at step " + std::to_string(step) + " (t = " +
                            significant(static_cast<double>(step) * settings.schedule.dt_s) + " s)");
    }
    file.set_attribute("dt_s", settings.schedule.dt_s);
    file.set_attribute("substeps", static_cast<double>(settings.coupling.substeps));
    file.set_attribute("coupling_window", static_cast<double>(settings.schedule.coupling_window));
    auto get = [&](protocol::Role r) { return participants.count(r) ? participants[r].get() : nullptr; };
    auto scheme = make_coupling_scheme(settings.coupling, get(protocol::Role::Solid), get(protocol::Role::Fluid));
    scheme->initialize(initial[0], initial[1]);
    if (resuming) scheme->load(*point);

    // Crack snapshots at output intervals, the first from the initial walls.
    std::optional<WallSnapshots> snapshots;
    double next_snapshot_s = 0;
    auto snapshot = [&](double t) {
      next_snapshot_s = t + settings.output_interval_s;
      const auto& walls = scheme->walls().wall_mesh;
      if (!walls) return;  // no solid in this scene
      if (!snapshots) snapshots.emplace(file.handle(), file.path());
      const auto& loads = scheme->loads().wall_loads;
      snapshots->write(t, step, *walls, loads ? &*loads : nullptr);
    };
    ConvergenceMonitor monitor(settings.coupling);
    ProgressMeter progress(settings.schedule.n_steps, settings.progress_interval_s, options.log);
    HistoryRow history;
    const double dt = settings.schedule.dt_s;
    double next_restart_s = settings.restart_interval_s;
    if (resuming) {
      if (point->has("snapshots/time_s")) snapshots.emplace(file.handle(), file.path(), *point);
      next_snapshot_s = point->scalar("run/next_snapshot_s");
      next_restart_s = point->scalar("run/next_restart_s");
      monitor.load(*point);
      history.resume(file.columns());
      summary.windows = static_cast<std::uint64_t>(point->integer("run/windows"));
      summary.comm_s = point->scalar("run/comm_s");
      point.reset();
    } else {
      snapshot(0.0);
    }

    // A restart point after this window: every participant's state, then the coupler's.
    auto write_restart_point = [&] {
      std::map<protocol::Role, std::string> files;
      for (auto& [role, p] : participants) {
        files[role] = restarts.participant_path(role, step);
        p->write_restart(files[role]);
      }
      file.flush();
      protocol::StateWriter w;
      w.put_text("run/scene", settings.scene_text);
      w.put_integer("run/step", static_cast<std::int64_t>(step));
      w.put_integer("run/windows", static_cast<std::int64_t>(summary.windows));
      w.put_integer("run/rows", static_cast<std::int64_t>(file.rows()));
      w.put("run/dt_s", dt);
      w.put("run/next_snapshot_s", next_snapshot_s);
      w.put("run/next_restart_s", next_restart_s);
      w.put("run/comm_s", summary.comm_s);
      std::string columns;
      for (const std::string& c : file.columns()) columns += c + "\n";
      w.put_text("run/columns", columns);
      scheme->save(w);
      monitor.save(w);
      if (snapshots) snapshots->save(w);
      restarts.commit(w, files);
    };

    const auto loop_start = Clock::now();
    while (step < settings.schedule.n_steps) {
      const auto n = static_cast<std::uint32_t>(
          std::min<std::uint64_t>(settings.schedule.coupling_window, settings.schedule.n_steps - step));
      Window window{step, static_cast<double>(step) * dt, dt, n};
      // Output at the window that reaches the next output time (and at the last one): the
      // crack snapshot here, the participants' fields on their side.
      const bool output_due =
          static_cast<double>(step + n) * dt >= next_snapshot_s - 0.5 * dt || step + n == settings.schedule.n_steps;
      window.write_fields = settings.write_fields && output_due;
      const auto window_start = Clock::now();
      WindowResult result = scheme->advance(window);
      for (const ParticipantReport& r : result.reports) monitor.check(r, window);
      for (const protocol::Scalar& sc : result.scalars)
        if (sc.name == "converged" && sc.value == 0) ++summary.unconverged_coupling;
      step += n;
      ++summary.windows;
      if (file.columns().empty()) file.define_columns(history.define(result));
      const auto now = Clock::now();
      file.append_row(history.fill(result, static_cast<double>(step) * dt, static_cast<double>(step),
                                   std::chrono::duration<double>(now - loop_start).count(),
                                   std::chrono::duration<double>(now - window_start).count(), &summary.comm_s,
                                   options.log));
      progress.update(step, static_cast<double>(step) * dt);
      if (output_due) snapshot(static_cast<double>(step) * dt);
      if (settings.restart_interval_s > 0 && step < settings.schedule.n_steps &&
          static_cast<double>(step) * dt >= next_restart_s - 0.5 * dt) {
        next_restart_s = static_cast<double>(step) * dt + settings.restart_interval_s;
        write_restart_point();
      }
    }
    summary.steps = step;
    summary.unconverged = monitor.unconverged();
    summary.wall_s = progress.elapsed_s();

    for (auto& [role, p] : participants) {
      p->finalize("run completed");
      session->forget(role);
      launcher.release(std::string(protocol::to_string(role)));
    }
    launcher.stop_all(5.0);
    file.set_attribute("status", "completed");
    file.set_attribute("message", "");
    file.set_attribute("unconverged_windows", static_cast<double>(summary.unconverged));
    file.set_attribute("unconverged_coupling_windows", static_cast<double>(summary.unconverged_coupling));
    file.set_attribute("max_residual", monitor.max_residual());
    file.set_attribute("wall_s", summary.wall_s);
    file.set_attribute("comm_s", summary.comm_s);
    file.flush();
    return summary;
  } catch (const std::exception& e) {
    // Keep what was written, say why it stopped, and let the peers go.
    try {
      file.set_attribute("status", "failed");
      file.set_attribute("message", e.what());
      file.set_attribute("failed_at_step", static_cast<double>(step));
      file.flush();
    } catch (...) {
    }
    if (session) session->broadcast_error(e.what(), step);
    launcher.stop_all(2.0);
    throw;
  }
}

}  // namespace hydrofrac::coupler
