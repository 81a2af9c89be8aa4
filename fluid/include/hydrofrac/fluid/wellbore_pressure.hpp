#pragma once
// The pressure at the injection point, read where the lattice carries the flow's pressure.
//
// A source cell's own pressure does not: measured on a channel fed by a disc of source cells
// (tests/verification/fluid/wellbore_pressure_test.cpp), its p = sum of populations lies
// 0.59 P_S above the smooth field continued to the centre at tau* = 0.5375, with
// P_S = c_s^2 dV the pressure one step's injection gives a source cell: half of it because the
// populations hold this step's injected mass, which has not streamed yet (the time-centred
// value is the mean of the sums before and after the source, p - P_S / 2), the rest growing as
// 1.8 (tau* - 1/2) P_S — the viscous normal stress of the dilatation div u a distributed volume
// source imposes (the LB's normal stress 2 rho nu du/dx; a point well in a slot has none). Both
// are first order in dx at a fixed source radius, K_lb and Mach (P_S ~ rho Q dx^2 / (r^2 dt),
// dt ~ dx). The fully fluid cells around the source carry neither: no source term, no
// imposed dilatation, and they join the smooth field (the wall pressures of a coupled KGD show
// the offset only in the columns that hold source cells).
#include <vector>

#include "hydrofrac/fluid/lattice.hpp"

namespace hydrofrac::fluid {

// The fully fluid (solid fraction 0) cells that neighbour a source cell (8 directions) and are
// not sources themselves, ascending.
std::vector<int> cells_around_sources(const Lattice& lattice, const std::vector<int>& sources);

// The wellbore pressure in lattice units: the mean over cells_around_sources, or over the
// sources themselves where no fully fluid cell surrounds them (a source filling a narrow
// opening); 0 without sources.
double wellbore_pressure_lb(const Lattice& lattice, const std::vector<int>& sources);

// The mean pressure of the source cells themselves (a diagnostic: the offset above).
double source_cells_pressure_lb(const Lattice& lattice, const std::vector<int>& sources);

}  // namespace hydrofrac::fluid
