#pragma once
// A KGD run against the toughness-regime solution at the crack's own volume (PHYSICS §4):
// l = (E' V / (2 sqrt(pi) K_Ic))^(2/3), w0 = 4 l K_Ic / (E' sqrt(pi l)); shared by the reduced
// test in the default suite and the full verification study. The tolerances are computed from
// the scene's own lengths, as the test files argue.
//
// V is the solid's small-strain crack volume (solid/crack_volume_m2: the opening integrated
// over the crack), the volume of the linear theory the references solve. The fluid's
// (fluid/fracture_volume_m2, the area its deformed walls enclose) is smaller by the faces'
// stretch, O(p / E'): 1.5-1.7 % in kgd_verification's gel (measured 2026-12-22, docs/solid.md),
// which, compared at the fluid's volume, read as a crack 1.0-1.1 % too long, an opening 0.5 %
// too wide and a pressure 0.5 % too low.
#include <cmath>
#include <string>
#include <vector>

namespace hydrofrac::testing {

struct KgdComparison {
  double process_zone_m = 0;        // l_cz = (pi / 8) E' phi / sigma^2 (Rice)
  double notch_half_length_m = 0;   // a0
  double transient_end_m = 0;       // compared once l_K(V) >= a0 + 2 l_cz
  double first_compared_m = 0;      // the smallest l_K(V) compared
  double last_compared_m = 0;       // the largest
  std::vector<double> time_s, length_error, opening_error;  // l / l_K - 1, w0 / w0_K - 1
  // Per compared window: the toughness solution's half-length l_K(V), the traction-free
  // half-length (the process zone's inner end; 0 where the run has no such column) and the
  // fluid's mean pressure against K_Ic / sqrt(pi l_K) (- 1).
  std::vector<double> vertex_length_m, traction_free_half_length_m, half_span_m, mean_pressure_error;
  // The fluid's wellbore pressure (fluid/injection_pressure_pa) over its mean pressure (- 1).
  std::vector<double> wellbore_over_mean;

  // The tolerances argued in tests/integration/kgd_verification_test.cpp, at the smallest crack
  // compared: half-length (l_cz + h) / l; opening l_cz / l + the T3 opening error next to a
  // crack tip (2.4 %: the Sneddon rung at 20 elements per half-length, docs/error-vs-runtime.md).
  static constexpr double kT3OpeningError = 0.024;
  double length_tolerance(double element_size_m) const { return (process_zone_m + element_size_m) / first_compared_m; }
  double opening_tolerance() const { return process_zone_m / first_compared_m + kT3OpeningError; }

  // "" when every compared window is within both tolerances; else the first one that is not.
  std::string first_violation(double element_size_m) const;

  // The bounds of configs/kgd_verification.toml as it ships (tip-force insertion, the real
  // density, a 4 m square), per compared window:
  // * mean fluid pressure against the vertex p_K = K_Ic / sqrt(pi l_K(V)): expected
  //   kViscousMeanPressure (+ up to kCellWeighting, below) above it — the reference at the scene's K = 4.12
  //   (scripts/kgd_reference.py, an independent collocation solution, docs/kgd-reference.md);
  //   allowed about it, the tip-force criterion's apparent toughness at 1 mm (K_V within 1.3 %
  //   of K_Ic in the solid alone: LefmPrenotch, docs/solid.md), which at a fixed volume moves p
  //   by 4/3 of that either way (p ~ K^(4/3) V^(-1/3)), and the T3 mesh's stiffness (its notch
  //   opens 1.36 % less than Sneddon's crack on the thinned mesh the scene ships on, 1.29 % on
  //   the structured grid before it; docs/solid.md), which raises p at a fixed volume by 1/3 of it;
  // * length: the LEFM crack of the same volume, l_K(V), ends inside the process zone —
  //   between the traction-free half-length and the half span, each known to one element;
  // * wellbore opening against the vertex w0_K: expected kViscousOpening above it; allowed
  //   about it, the mesh's stiffness (1.36 %) and the criterion's K error, which at a fixed
  //   volume moves w0 ~ p l ~ K^(2/3) by 2/3 of it. (The scene's earlier bound, l_cz / l + 2.4 %
  //   ~ 9 %, argued a volume shift towards the mouth by the cohesive tractions that the
  //   measurement does not show: +0.0..+0.4 % at 1 mm, +0.6 % at 0.5 mm.)
  // The reference's shares over the vertex at K = 4.12 and any volume (scripts/compare_kgd.py's
  // reference_at_volume against l_K, w0_K, p_K): mean pressure over the length +1.59 %,
  // wellbore opening +1.33 %. The LB averages its cells, which weights the pressure by the
  // opening: the reference's volume-weighted mean (pi_mean_volume) is 0.38 % above its length
  // mean, and a cell average lies between the two (kCellWeighting, upwards only).
  // * wellbore pressure over the fluid's own mean pressure: between 1 (the flow runs from the
  //   wellbore outwards) and the reference's ratio at K = 4.12, 1.0164 (p0 over the length
  //   mean; 1.0126 over the volume mean), plus the cell weighting. The LB's ratio is half the
  //   reference's (+0.3..+1.0 %): its default hand-over of a moving wall's mass, spread over
  //   every fluid cell, lets part of the flow arrive without viscous loss (docs/results.md).
  //   A reading in the source cells, whose own pressure is 0.59 P_S high
  //   (fluid/wellbore_pressure.hpp; +4.4..+6.2 % here), fails it.
  static constexpr double kViscousMeanPressure = 0.0159, kViscousOpening = 0.0133, kCellWeighting = 0.0038;
  static constexpr double kViscousWellboreOverMean = 0.0164;
  static constexpr double kCriterionK = 0.013, kMeshStiffness = 0.0136;
  double mean_pressure_low() const { return kViscousMeanPressure - 4.0 / 3.0 * kCriterionK; }
  // * the domain: an edge clamped at W (half the square's width) stiffens a crack of half-length
  //   l by about (l / W)^2 (docs/solid.md), which at a fixed volume raises p by 1/3 of it and
  //   lowers w0 by 2/3, as the mesh's stiffness does: at l = 0.1 m 0.08 % and 0.17 % in the
  //   shipped 4 m square; in the implicit variant's 1 m square (implicit_kgd_verification_scene)
  //   0.75 % and 1.5 % at l = 0.075 m, where it was left out until 2026-12-22 (its mean pressure
  //   then exceeded the bound by 0.001 point at the solid's volume).
  double domain_half_width_m = INFINITY;
  double domain_share(double l) const { return std::isfinite(domain_half_width_m) ? std::pow(l / domain_half_width_m, 2) : 0.0; }
  double mean_pressure_high(double l) const {
    return kViscousMeanPressure + kCellWeighting + 4.0 / 3.0 * kCriterionK + kMeshStiffness / 3.0 + domain_share(l) / 3.0;
  }
  static constexpr double wellbore_over_mean_low() { return 0.0; }
  static constexpr double wellbore_over_mean_high() { return kViscousWellboreOverMean + kCellWeighting; }
  double opening_low(double l) const {
    return kViscousOpening - kMeshStiffness - 2.0 / 3.0 * kCriterionK - 2.0 / 3.0 * domain_share(l);
  }
  double opening_high() const { return kViscousOpening + kMeshStiffness + 2.0 / 3.0 * kCriterionK; }
  std::string first_bracket_violation(double element_size_m) const;
};

// The solid of a finished KGD run (`result_file`, with wall snapshots and
// solid/traction_free_span_m) against the exact cohesive crack under the run's own measured
// wall pressure at its volume: `scripts/compare_kgd.py --cohesive --check` (its bounds and their
// basis are there: the mesh's stiffness, the criterion's K error, a facet's Gauss points, the
// LB's cell weighting). "" when every snapshot after the first failure past the notch is within
// them; else the script's table and verdict.
std::string cohesive_crack_violation(const std::string& result_file);

// The plane-strain fracture constants of a scene's first material, fracture law and notch:
// E' = E / (1 - nu^2), K_Ic = sqrt(E' phi), sigma_max and the notch half-length a0. Throws if
// the scene has none of them.
struct FractureConstants {
  double e_prime_pa = 0, k_ic = 0, phi_j_per_m2 = 0, sigma_pa = 0, notch_half_length_m = 0;
};
FractureConstants fracture_constants(const std::string& scene_text);

// Reads `result_file` (history: time, solid/crack_volume_m2, solid/crack_span_m,
// solid/wellbore_opening_m, fluid/mean_pressure_pa, fluid/injection_pressure_pa) and takes E',
// phi, sigma and a0 from `scene_text` (first material, fracture law and notch).
KgdComparison compare_with_toughness_solution(const std::string& result_file, const std::string& scene_text);

// A KGD run against the reference at its own toughness K (scripts/kgd_reference.py, an
// independent collocation solution) at the solid's volume, every window, through
// `scripts/compare_kgd.py --every 1 --csv`: the LEFM-equivalent half-length (the traction-free
// half-length read where the opening crosses delta_n, over the exact cohesive crack's ratio to
// the LEFM crack of the same volume), the wellbore opening, the wellbore pressure and the mean
// pressure over the length, each as run / reference - 1 (NaN for the length before the crack
// has failed past the notch).
struct ReferenceComparison {
  std::vector<double> time_s, vertex_length_m;  // l_K(V): where a window stands in the growth
  std::vector<double> length_error, opening_error, wellbore_pressure_error, mean_pressure_error;
  // "" when every window with l_K(V) >= from_length_m has all four within +-tolerance; else
  // the first that does not.
  std::string first_violation(double tolerance, double from_length_m) const;
};
ReferenceComparison compare_with_reference(const std::string& result_file);

// configs/kgd_verification.toml (1 mm elements, the gel's real density, n_sc = 16 as before
// 2026-12-22, where the shipped scene now has 1 with mass scaling) under
// serial-implicit IQN-ILS coupling and no load relaxation, where the shipped scene relaxes its
// explicit coupling (omega = 0.1), and in the 1 m square: in the shipped 4 m square 1-2 of the
// first 63 windows stalled at 30 iterations (tip-force or nodal insertion alike; measured
// 2026-12-18, the cause not traced — the larger square's slower elastic modes under the real
// density are the suspect), in the 1 m square none (3.95 per window). Columns of the last 2 windows reused: with 10 a quasi-Newton step diverged at t = 0.38 s
// (docs/coupling.md, "With the real solvers and the LB"). On the structured grid the variant
// was characterised on: the shipped scene's thinned grid (since 2026-12-22) in the 1 m square
// stalled window 11 at 30 iterations (measured; the other windows of the first 0.01 s took
// 3-8), not traced.
std::string implicit_kgd_verification_scene(double end_time_s);

// Runs `scene_text` through hydrofrac-coupler in scratch_dir(name) and returns the result
// file; throws with the coupler's output if the run does not finish with status 0.
std::string run_to_result(const std::string& scene_text, const std::string& name, double timeout_s);

}  // namespace hydrofrac::testing
