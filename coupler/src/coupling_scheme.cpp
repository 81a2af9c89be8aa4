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

}  // namespace hydrofrac::coupler
