#include "support/lefm_prenotch.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "support/h5_reader.hpp"
#include "support/kgd_comparison.hpp"

namespace hydrofrac::testing {

LefmComparison compare_with_lefm(const std::string& result_file, const std::string& scene_text) {
  const FractureConstants f = fracture_constants(scene_text);
  LefmComparison c;
  c.e_prime_pa = f.e_prime_pa;
  c.k_ic = f.k_ic;
  c.notch_half_length_m = f.notch_half_length_m;
  const double a0 = c.notch_half_length_m;
  c.breakdown_volume_m2 = 2 * std::sqrt(M_PI) * c.k_ic * std::pow(a0, 1.5) / c.e_prime_pa;

  const H5Reader h5(result_file);
  const bool coupled = h5.exists("history/fluid/volume_m2");
  const auto volume = h5.column(coupled ? "history/fluid/volume_m2" : "history/solid/crack_volume_m2");
  const auto pressure = h5.column(coupled ? "history/fluid/pressure_pa" : "history/solid/crack_pressure_pa");
  const auto volume_error = coupled ? h5.column("history/fluid/volume_error") : std::vector<double>(volume.size(), 0.0);
  const auto span = h5.column("history/solid/crack_span_m");
  const auto free_span = h5.exists("history/solid/traction_free_span_m") ? h5.column("history/solid/traction_free_span_m")
                                                                          : std::vector<double>{};
  const auto iterations = h5.column(coupled ? "history/coupler/iterations" : "history/solid/substeps");
  c.windows = volume.size();
  if (c.windows == 0) throw std::runtime_error(result_file + ": no windows");
  std::vector<double>& k_app = c.growth_k_app;
  double iteration_sum = 0;
  for (std::size_t i = 0; i < c.windows; ++i) {
    const double a = 0.5 * span[i];
    c.max_volume_error = std::max(c.max_volume_error, std::abs(volume_error[i]));
    iteration_sum += iterations[i];
    if (a <= a0 * (1 + 1e-9)) {
      if (!k_app.empty()) continue;  // growth has started: a pause is not "before breakdown"
      c.compliance_drift = std::max(c.compliance_drift, std::abs((pressure[i] / volume[i]) / (pressure[0] / volume[0]) - 1));
      c.pre_breakdown_error =
          std::max(c.pre_breakdown_error, std::abs(pressure[i] / (c.e_prime_pa * volume[i] / (2 * M_PI * a0 * a0)) - 1));
      continue;
    }
    if (k_app.empty()) c.growth_volume_ratio = volume[i] / c.breakdown_volume_m2;
    k_app.push_back(pressure[i] * std::sqrt(M_PI * a) / c.k_ic);
    const double a_volume = std::sqrt(c.e_prime_pa * volume[i] / (2 * M_PI * pressure[i]));
    c.growth_k_volume.push_back(pressure[i] * std::sqrt(M_PI * a_volume) / c.k_ic);
    c.growth_half_length_m.push_back(a);
    c.growth_volume_half_length_m.push_back(a_volume);
    if (!free_span.empty()) c.growth_traction_free_half_length_m.push_back(0.5 * free_span[i]);
  }
  c.mean_iterations = iteration_sum / static_cast<double>(c.windows);
  c.growth_windows = k_app.size();
  if (!k_app.empty()) {
    // The first growth windows are the cohesive crack's transition from the notch: the mean
    // is taken over the second half of the growth.
    const std::size_t from_window = k_app.size() / 2;
    double sum = 0, sum_volume = 0;
    for (std::size_t i = from_window; i < k_app.size(); ++i) sum += k_app[i], sum_volume += c.growth_k_volume[i];
    c.k_app_mean = sum / static_cast<double>(k_app.size() - from_window);
    c.k_volume_mean = sum_volume / static_cast<double>(k_app.size() - from_window);
    for (std::size_t i = from_window; i < k_app.size(); ++i)
      c.k_app_spread = std::max(c.k_app_spread, std::abs(k_app[i] / c.k_app_mean - 1));
  }
  return c;
}

}  // namespace hydrofrac::testing
