#pragma once
// Direct solution of the linear static problem K u = f_ext + f_fluid with Eigen's sparse
// LDL^T, over the free dofs: the independent reference for dynamic relaxation, and a fast
// start for scenes that begin from equilibrium. Valid while no cohesive element is active
// (intact mesh, or open cracks with no cohesion and no contact).
#include <Eigen/Core>

#include "hydrofrac/solid/solid_model.hpp"

namespace hydrofrac::solid {

// Returns u (fixed dofs zero). Throws std::runtime_error if the free system is singular
// (not enough supports) or an interface element carries cohesion.
Eigen::VectorXd solve_linear_static(SolidModel& model);

}  // namespace hydrofrac::solid
