#include "support/kgd_comparison.hpp"

#include <cmath>
#include <stdexcept>
#include <toml++/toml.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <utility>

#include "support/h5_reader.hpp"
#include "support/subprocess.hpp"

namespace hydrofrac::testing {

FractureConstants fracture_constants(const std::string& scene_text) {
  const toml::table scene = toml::parse(scene_text);
  const auto* material = scene["solid"]["material"][0].as_table();
  const auto* fracture = scene["solid"]["fracture"][0].as_table();
  const auto* notch = scene["solid"]["notch"][0].as_table();
  if (!material || !fracture || !notch) throw std::invalid_argument("the scene has no material, fracture law or notch");
  const double e = (*material)["youngs_modulus_pa"].value_or(0.0), nu = (*material)["poisson_ratio"].value_or(0.0);
  FractureConstants c;
  c.phi_j_per_m2 = (*fracture)["phi_n_j_per_m2"].value_or(0.0);
  c.sigma_pa = (*fracture)["sigma_max_pa"].value_or(0.0);
  c.e_prime_pa = e / (1 - nu * nu);  // plane strain
  c.k_ic = std::sqrt(c.e_prime_pa * c.phi_j_per_m2);
  const double from = (*notch)["from"][0].value_or(0.0), to = (*notch)["to"][0].value_or(0.0);
  c.notch_half_length_m = 0.5 * std::abs(to - from);
  return c;
}

KgdComparison compare_with_toughness_solution(const std::string& result_file, const std::string& scene_text) {
  const FractureConstants f = fracture_constants(scene_text);
  const double e_prime = f.e_prime_pa, k_ic = f.k_ic;

  KgdComparison c;
  c.process_zone_m = M_PI / 8 * e_prime * f.phi_j_per_m2 / (f.sigma_pa * f.sigma_pa);
  c.notch_half_length_m = f.notch_half_length_m;
  c.transient_end_m = c.notch_half_length_m + 2 * c.process_zone_m;
  {
    // The generated meshes' square (structured, thinned): its clamped edge (header).
    const toml::table scene = toml::parse(scene_text);
    const double width = scene["solid"]["mesh"]["width_m"].value_or(0.0), height = scene["solid"]["mesh"]["height_m"].value_or(0.0);
    if (width > 0 && height > 0) c.domain_half_width_m = 0.5 * std::min(width, height);
  }

  const H5Reader h5(result_file);
  const auto t = h5.column("history/time_s");
  const auto volume = h5.column("history/solid/crack_volume_m2");  // the header says why not the fluid's
  const auto span = h5.column("history/solid/crack_span_m");
  const auto opening = h5.column("history/solid/wellbore_opening_m");
  const auto mean_pressure = h5.column("history/fluid/mean_pressure_pa");
  const auto wellbore_pressure = h5.column("history/fluid/injection_pressure_pa");
  const auto free_span = h5.exists("history/solid/traction_free_span_m") ? h5.column("history/solid/traction_free_span_m")
                                                                          : std::vector<double>(t.size(), 0.0);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double l = std::pow(e_prime * volume[i] / (2 * std::sqrt(M_PI) * k_ic), 2.0 / 3.0);
    if (l < c.transient_end_m) continue;
    const double w = 4 * l * k_ic / (e_prime * std::sqrt(M_PI * l));
    if (c.time_s.empty()) c.first_compared_m = l;
    c.last_compared_m = l;
    c.time_s.push_back(t[i]);
    c.length_error.push_back(0.5 * span[i] / l - 1);
    c.opening_error.push_back(opening[i] / w - 1);
    c.vertex_length_m.push_back(l);
    c.half_span_m.push_back(0.5 * span[i]);
    c.traction_free_half_length_m.push_back(0.5 * free_span[i]);
    c.mean_pressure_error.push_back(mean_pressure[i] / (k_ic / std::sqrt(M_PI * l)) - 1);
    c.wellbore_over_mean.push_back(wellbore_pressure[i] / mean_pressure[i] - 1);
  }
  return c;
}

std::string KgdComparison::first_violation(double element_size_m) const {
  for (std::size_t i = 0; i < time_s.size(); ++i) {
    if (std::abs(length_error[i]) < length_tolerance(element_size_m) && std::abs(opening_error[i]) < opening_tolerance())
      continue;
    return "t = " + std::to_string(time_s[i]) + " s: half-length error " + std::to_string(length_error[i]) +
           " (tolerance " + std::to_string(length_tolerance(element_size_m)) + "), opening error " +
           std::to_string(opening_error[i]) + " (tolerance " + std::to_string(opening_tolerance()) + ")";
  }
  return "";
}

std::string KgdComparison::first_bracket_violation(double element_size_m) const {
  const double h = element_size_m;
  for (std::size_t i = 0; i < time_s.size(); ++i) {
    const double l = vertex_length_m[i];
    const std::string at = "t = " + std::to_string(time_s[i]) + " s: ";
    // The notch itself is traction-free: a zero means the result has no such column.
    if (traction_free_half_length_m[i] <= 0) return at + "no solid/traction_free_span_m in the result";
    if (mean_pressure_error[i] < mean_pressure_low() || mean_pressure_error[i] > mean_pressure_high(l))
      return at + "mean pressure error " + std::to_string(mean_pressure_error[i]) + " outside [" +
             std::to_string(mean_pressure_low()) + ", " + std::to_string(mean_pressure_high(l)) + "]";
    if (wellbore_over_mean[i] < wellbore_over_mean_low() || wellbore_over_mean[i] > wellbore_over_mean_high())
      return at + "wellbore pressure / mean pressure - 1 = " + std::to_string(wellbore_over_mean[i]) + " outside [" +
             std::to_string(wellbore_over_mean_low()) + ", " + std::to_string(wellbore_over_mean_high()) + "]";
    if (l < traction_free_half_length_m[i] - h || l > half_span_m[i] + h)
      return at + "l_K(V) = " + std::to_string(l) + " m outside [traction-free " + std::to_string(traction_free_half_length_m[i]) +
             " - h, half span " + std::to_string(half_span_m[i]) + " + h]";
    if (opening_error[i] < opening_low(l) || opening_error[i] > opening_high())
      return at + "opening error " + std::to_string(opening_error[i]) + " outside [" + std::to_string(opening_low(l)) +
             ", " + std::to_string(opening_high()) + "]";
  }
  return "";
}

ReferenceComparison compare_with_reference(const std::string& result_file) {
  const std::string csv = result_file + ".reference.csv";
  Subprocess compare({"/usr/bin/python3", std::string(HYDROFRAC_SCRIPTS_DIR) + "/compare_kgd.py", result_file, "--every", "1",
                      "--csv", csv},
                     result_file + ".reference.log");
  const auto code = compare.wait_for(600);
  if (!code || *code != 0)
    throw std::runtime_error("compare_kgd.py " + (code ? "exit status " + std::to_string(*code) : std::string("did not finish")) +
                             ":\n" + compare.output());
  std::ifstream in(csv);
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(csv + ": empty");
  std::vector<std::string> header;
  for (std::stringstream names(line); std::getline(names, line, ',');) header.push_back(line);
  const auto index = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::runtime_error(csv + ": no column " + name);
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t t = index("t_s"), l_k = index("l_k_vertex_m"), l = index("l_equivalent_error"), w = index("w0_error"),
                    p0 = index("p0_error"), pm = index("pm_error");
  ReferenceComparison c;
  for (std::string row; std::getline(in, row);) {
    std::vector<double> v;
    for (std::stringstream cells(row); std::getline(cells, line, ',');) {
      try {
        v.push_back(std::stod(line));  // "nan" too
      } catch (const std::exception&) {
        throw std::runtime_error(csv + ": '" + line + "' is not a number (row '" + row + "')");
      }
    }
    if (v.size() != header.size()) throw std::runtime_error(csv + ": a row of " + std::to_string(v.size()) + " cells");
    c.time_s.push_back(v[t]), c.vertex_length_m.push_back(v[l_k]), c.length_error.push_back(v[l]);
    c.opening_error.push_back(v[w]), c.wellbore_pressure_error.push_back(v[p0]), c.mean_pressure_error.push_back(v[pm]);
  }
  return c;
}

std::string ReferenceComparison::first_violation(double tolerance, double from_length_m) const {
  for (std::size_t i = 0; i < time_s.size(); ++i) {
    if (vertex_length_m[i] < from_length_m) continue;
    const std::pair<const char*, double> errors[] = {{"LEFM-equivalent half-length", length_error[i]},
                                                     {"wellbore opening", opening_error[i]},
                                                     {"wellbore pressure", wellbore_pressure_error[i]},
                                                     {"mean pressure", mean_pressure_error[i]}};
    for (const auto& [name, e] : errors)
      if (!(std::abs(e) <= tolerance))  // NaN fails: the length must be measured past the transient
        return "t = " + std::to_string(time_s[i]) + " s: " + name + " error " + std::to_string(e) + " outside +-" +
               std::to_string(tolerance);
  }
  return "";
}

std::string cohesive_crack_violation(const std::string& result_file) {
  const std::string log = result_file + ".cohesive.log";
  Subprocess check({"/usr/bin/python3", std::string(HYDROFRAC_SCRIPTS_DIR) + "/compare_kgd.py", result_file, "--cohesive", "--check",
                    "--snapshots-every", "1"},
                   log);
  const auto code = check.wait_for(600);
  if (code && *code == 0) return "";
  return "compare_kgd.py --cohesive " + (code ? "exit status " + std::to_string(*code) : std::string("did not finish")) +
         ":\n" + check.output();
}

std::string implicit_kgd_verification_scene(double end_time_s) {
  std::string s = replace_all(read_config("kgd_verification.toml"), "end_time_s = 1.5",
                              "end_time_s = " + std::to_string(end_time_s) + "\nfields = false");
  s = replace_all(s, "lower_left = [-2.0, -2.0]\nwidth_m = 4.0\nheight_m = 4.0", "lower_left = [-0.5, -0.5]\nwidth_m = 1.0\nheight_m = 1.0");
  s = replace_all(s, "generator = \"thinned\"", "generator = \"structured\"");
  s = replace_all(s, "substeps = 1 ", "substeps = 16 ");  // as characterised (the header)
  return replace_all(s, "scheme = \"serial-explicit-relaxed\"\nload_relaxation = 0.1",
                     "scheme = \"serial-implicit\"\nacceleration = \"iqn-ils\"\ninitial_relaxation = 0.5\nmax_iterations = 30\n"
                     "windows_reused = 2");
}

std::string run_to_result(const std::string& scene_text, const std::string& name, double timeout_s) {
  const std::string dir = scratch_dir(name);
  std::ofstream(dir + "/scene.toml") << scene_text;
  Subprocess coupler({bin("hydrofrac-coupler"), dir + "/scene.toml", "--output", dir + "/run.h5", "-q"},
                     dir + "/coupler.log");
  const auto code = coupler.wait_for(timeout_s);
  if (!code || *code != 0)
    throw std::runtime_error(name + ": the run " + (code ? "failed" : "did not finish in time") + ":\n" + coupler.output());
  return dir + "/run.h5";
}

}  // namespace hydrofrac::testing
