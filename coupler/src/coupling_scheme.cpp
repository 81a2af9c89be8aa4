#include "hydrofrac/coupler/coupling_scheme.hpp"

#include <stdexcept>

#include "hydrofrac/coupler/parallel_explicit_scheme.hpp"
#include "hydrofrac/coupler/parallel_implicit_scheme.hpp"
#include "hydrofrac/coupler/serial_explicit_scheme.hpp"
#include "hydrofrac/coupler/serial_implicit_scheme.hpp"

namespace hydrofrac::coupler {

protocol::Advance advance_request(const Window& window, const CouplingSettings& settings) {
  protocol::Advance request;
  request.step = window.first_step;
  request.t_start_s = window.t_start_s;
  request.dt_s = window.dt_s;
  request.n_steps = window.n_steps;
  request.tolerance = settings.residual_tolerance;
  request.write_fields = window.write_fields;
  request.substeps = settings.substeps;
  request.until_converged = settings.until_converged;
  request.max_substeps = settings.max_substeps;
  request.repeatable = settings.implicit();
  return request;
}

std::unique_ptr<CouplingScheme> make_coupling_scheme(const CouplingSettings& settings, Participant* solid,
                                                     Participant* fluid) {
  const std::string& s = settings.scheme;
  if (s == "serial-explicit" || s == "serial-explicit-relaxed")
    return std::make_unique<SerialExplicitScheme>(settings, solid, fluid);
  if (s == "parallel-explicit") return std::make_unique<ParallelExplicitScheme>(settings, solid, fluid);
  if (s == "serial-implicit") return std::make_unique<SerialImplicitScheme>(settings, solid, fluid);
  if (s == "parallel-implicit") return std::make_unique<ParallelImplicitScheme>(settings, solid, fluid);
  throw std::invalid_argument("unknown coupling scheme '" + s + "' (known: " + kKnownSchemes + ")");
}


void save_accepted(protocol::StateWriter& w, std::string_view scheme, const protocol::InterfaceData& walls,
                   const protocol::InterfaceData& loads) {
  w.put_text("scheme/name", std::string(scheme));
  w.put_interface("scheme/walls", walls);
  w.put_interface("scheme/loads", loads);
}

void load_accepted(const protocol::StateReader& r, std::string_view scheme, protocol::InterfaceData& walls,
                   protocol::InterfaceData& loads) {
  const std::string saved = r.text("scheme/name");
  if (saved != scheme)
    throw std::runtime_error("the restart file '" + r.path() + "' was written under coupling.scheme = \"" + saved +
                             "\", this run uses \"" + std::string(scheme) + "\"");
  walls = r.interface_data("scheme/walls");
  loads = r.interface_data("scheme/loads");
}

void save_walls(protocol::StateWriter& w, const std::string& key, const std::optional<protocol::WallMesh>& walls) {
  protocol::InterfaceData d;
  d.wall_mesh = walls;
  w.put_interface(key, d);
}

std::optional<protocol::WallMesh> load_walls(const protocol::StateReader& r, const std::string& key) {
  return r.interface_data(key).wall_mesh;
}

}  // namespace hydrofrac::coupler
