#pragma once
// Adaptive insertion of interface elements (paper sec. 3.1, fig. 2; PHYSICS §2): facets are
// monitored with the averaged stress of their two triangles, and a facet whose normal traction
// reaches sigma_max or whose shear reaches tau_max gets an interface element. Insertion runs
// inside an insert-relax loop so that one load step never inserts more than the stresses
// justify: converge, insert the facets at the largest ratio, re-converge, repeat.
#include <cstdint>
#include <vector>

#include "hydrofrac/solid/dynamic_relaxation.hpp"

namespace hydrofrac::solid {

struct FacetCandidate {
  int facet = -1;
  double ratio = 0;  // max(<sigma_n> / sigma_max, |tau| / tau_max); >= 1 means "insert"
  double normal_pa = 0, shear_pa = 0;
};

// How a facet's traction is estimated from the constant-strain triangles:
//   FacetAverage  the mean stress of its two triangles (the paper's);
//   NodalAverage  at each end node the area-weighted mean stress of the node's fan, the end
//                 with the larger ratio counting: it sees more of a crack tip's singular field,
//                 so insertion fires closer to K_Ic (option; measured in docs/results.md);
//   TipForce      at a crack tip, the force the tip node's wedge transmits across the facet,
//                 over half its length (tip_force_traction.hpp); elsewhere the facet average.
enum class TractionEstimate { FacetAverage, NodalAverage, TipForce };

// Interior, uncracked facets whose ratio is at least `threshold`, largest ratio first; of
// `only` where given (the facets a caller can insert: those at a crack's nodes when insertion
// is restricted to the connected crack), so that the tractions of the others are not computed —
// each candidate's traction and ratio are the same as over all facets.
std::vector<FacetCandidate> facets_at_strength(const SolidModel& model, double threshold = 1.0,
                                               TractionEstimate estimate = TractionEstimate::FacetAverage,
                                               const std::vector<int>* only = nullptr);

struct InsertionSettings {
  // Facets within this fraction of the largest ratio are inserted together in one pass, so
  // that symmetric cracks (both tips of a KGD) grow symmetrically.
  double simultaneous = 0.01;
  int max_passes = 200;                 // insert-relax passes per call
  std::uint64_t max_relax_steps = 200000;  // DR iterations per re-convergence
  TractionEstimate traction = TractionEstimate::FacetAverage;
};

struct InsertRelaxResult {
  int inserted = 0;
  int passes = 0;
  std::vector<int> facets;       // inserted, in order
  RelaxationResult relaxation;   // the last re-convergence
  bool limit_reached = false;    // max_passes used up with facets still above strength
};

// Converges the model, then inserts and re-converges until no facet is above its strength.
InsertRelaxResult insert_and_relax(SolidModel& model, DynamicRelaxation& dr, const InsertionSettings& settings = {});

}  // namespace hydrofrac::solid
