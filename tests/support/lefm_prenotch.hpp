#pragma once
// The volume-controlled pre-notch (configs/lefm_prenotch.toml) against LEFM (PHYSICS §4),
// read from a run's result file: before breakdown p = E' V / (2 pi a0^2); after it the crack
// grows at K = p sqrt(pi a) = K_Ic (p = (2 E' G_c^2 / (pi V))^(1/3), a = (E' V^2 / (4 pi G_c))^(1/3)).
// The apparent toughness of the cohesive crack on this mesh is K_app = p sqrt(pi a) over the
// growth windows, with a the half span of the inserted crack (process zone included), and
// K_V = p sqrt(pi a_V) with the LEFM crack of the same volume and pressure, a_V =
// sqrt(E' V / (2 pi p)) (no span needed). A coupled run's pressure and volume are the
// fluid's; a solid-only run (volume control in the solid) has them in history/solid.
#include <string>
#include <vector>

namespace hydrofrac::testing {

struct LefmComparison {
  double e_prime_pa = 0, k_ic = 0, notch_half_length_m = 0, breakdown_volume_m2 = 0;
  std::size_t windows = 0, growth_windows = 0;
  // Before breakdown: the notch is linear elastic, so p / V is the mesh's own compliance's
  // inverse; its drift over the windows measures the coupling, not the mesh.
  double compliance_drift = 0;           // max |(p/V) / (p0/V0) - 1| before growth
  double pre_breakdown_error = 0;        // max |p / (E' V / (2 pi a0^2)) - 1| before growth
  double growth_volume_ratio = 0;        // V at the first growth window / Vc
  double k_app_mean = 0, k_app_spread = 0;  // mean of p sqrt(pi a) / K_Ic over the growth windows, max deviation from it
  double k_volume_mean = 0;                 // the same for K_V / K_Ic
  // Per growth window (all of them, transient included): crack half-length (half span),
  // K_app / K_Ic and K_V / K_Ic; the traction-free half-length (half the span of the elements
  // failed at every Gauss point: the process zone's inner end) and a_V, where the run has it.
  std::vector<double> growth_half_length_m, growth_k_app, growth_k_volume;
  std::vector<double> growth_traction_free_half_length_m, growth_volume_half_length_m;
  double max_volume_error = 0;           // the fluid's |V - V_target| / V_target
  double mean_iterations = 0;
};

LefmComparison compare_with_lefm(const std::string& result_file, const std::string& scene_text);

}  // namespace hydrofrac::testing
