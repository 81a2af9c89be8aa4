#pragma once
// Analytic lattice flows shared by the verification tests and the error-against-run-time study
// (bench/ladder_study.cpp): each sets up a small lattice, runs it to steady state and returns
// its error against the closed form.
#include "hydrofrac/fluid/lattice.hpp"

namespace hydrofrac::fluid::testing {

// Runs until the largest x-velocity change over 1000 steps is below `tol` of the largest
// velocity; throws if that takes more than `max_steps`.
void run_to_steady(Lattice& lat, double tol = 1e-11, int max_steps = 400000);

// Plane Poiseuille between the window's bottom and top edges (half-way bounce-back at y = -1/2
// and y = ny - 1/2), periodic in x, driven by a body acceleration in diffusive scaling (the
// peak velocity is 1e-3 at every ny). Returns max |u - u_exact| / u_max.
double poiseuille_error(int ny, double tau, Collision collision = Collision::BGK, double magic = 0.25,
                        int max_steps = 400000);

// A channel of `fluid_rows` rows with one partially saturated row of solid fraction `eps` on
// each side (solid walls at the window edges beyond), driven by a body force. Returns the flow
// rate over the closed form for the effective width fluid_rows + 2 (1 - eps),
// Q = a H_eff^3 / (12 nu), minus one.
double fractional_wall_flow_error(int fluid_rows, double eps, double tau, int max_steps = 400000);

}  // namespace hydrofrac::fluid::testing
