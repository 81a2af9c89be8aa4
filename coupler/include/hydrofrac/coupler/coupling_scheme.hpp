#pragma once
// A coupling scheme decides, for one coupling window, in which order the participants advance,
// what each one is given, and (for implicit schemes) when to iterate. Call order:
//
//   initialize(initial data)    once, with what configure returned
//   advance(window)             once per window, in time order
//
// A new scheme is a new class behind this interface (docs/coupling.md): serial_explicit_scheme,
// parallel_explicit_scheme, serial_implicit_scheme, parallel_implicit_scheme. The implicit
// ones repeat a window with Participant::checkpoint/restore.
#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "hydrofrac/coupler/participant.hpp"
#include "hydrofrac/coupler/run_settings.hpp"
#include "hydrofrac/messages/state_file.hpp"

namespace hydrofrac::coupler {

struct Window {
  std::uint64_t first_step = 0;  // fluid step index at the window's start
  double t_start_s = 0;
  double dt_s = 0;
  std::uint32_t n_steps = 1;     // fluid steps in this window (k, fewer for the last)
  bool write_fields = false;     // participants write a field snapshot at its end
};

struct ParticipantReport {
  Participant* participant = nullptr;
  protocol::AdvanceResult result;
  double round_trip_s = 0;
};

struct WindowResult {
  // In the order the participants advanced. Reports carry diagnostics; the interface data
  // itself stays inside the scheme.
  std::vector<ParticipantReport> reports;
  std::uint32_t iterations = 1;            // implicit schemes: coupling iterations used
  // The scheme's own numbers for the history, as columns coupler/<name> (implicit schemes:
  // the convergence measures of the accepted iterate; docs/coupling.md).
  std::vector<protocol::Scalar> scalars;
};

class CouplingScheme {
 public:
  virtual ~CouplingScheme() = default;
  virtual std::string_view name() const = 0;
  virtual void initialize(const protocol::InterfaceData& solid_initial, const protocol::InterfaceData& fluid_initial) = 0;
  virtual WindowResult advance(const Window& window) = 0;
  // The latest accepted interface data of each side (for output: walls from the solid, loads
  // from the fluid); empty before the first window of a side that is absent.
  virtual const protocol::InterfaceData& walls() const = 0;
  virtual const protocol::InterfaceData& loads() const = 0;
  // Everything the scheme carries from one window to the next (the accepted interface data,
  // an acceleration's reused columns, a relaxation's or a watch's memory), for restart files:
  // save() after a window; load() after initialize(), in place of the windows before.
  virtual void save(protocol::StateWriter& w) const = 0;
  virtual void load(const protocol::StateReader& r) = 0;
};

// The Advance every scheme sends for a window, before its input (the solid's sub-step
// controls go to both sides; a fluid ignores them). `repeatable` under the implicit schemes.
protocol::Advance advance_request(const Window& window, const CouplingSettings& settings);
// An implicit scheme's checkpoint id: one is enough, each window overwrites the last.
inline constexpr std::uint32_t kWindowCheckpoint = 1;

// Restart files: what every scheme saves — its name (a file written under another scheme is
// refused) and the accepted walls and loads — and, where it has them, the walls its loads were
// computed on.
void save_accepted(protocol::StateWriter& w, std::string_view scheme, const protocol::InterfaceData& walls,
                   const protocol::InterfaceData& loads);
void load_accepted(const protocol::StateReader& r, std::string_view scheme, protocol::InterfaceData& walls,
                   protocol::InterfaceData& loads);
void save_walls(protocol::StateWriter& w, const std::string& key, const std::optional<protocol::WallMesh>& walls);
std::optional<protocol::WallMesh> load_walls(const protocol::StateReader& r, const std::string& key);

// Builds the scheme a scene names. Either participant may be null (single-solver scenes).
std::unique_ptr<CouplingScheme> make_coupling_scheme(const CouplingSettings& settings, Participant* solid,
                                                     Participant* fluid);

}  // namespace hydrofrac::coupler
