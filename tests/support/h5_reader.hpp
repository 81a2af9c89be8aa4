#pragma once
// Test support: reads a result file back with the HDF5 C library (independently of RunFile).
#include <string>
#include <vector>

namespace hydrofrac::testing {

class H5Reader {
 public:
  explicit H5Reader(const std::string& path);  // throws if the file does not open
  ~H5Reader();
  H5Reader(const H5Reader&) = delete;
  H5Reader& operator=(const H5Reader&) = delete;

  std::vector<double> column(const std::string& dataset) const;   // e.g. "history/time_s"; any rank, flat
  std::string string_dataset(const std::string& dataset) const;  // e.g. "scene"
  std::string string_attribute(const std::string& name) const;   // on the root group
  double number_attribute(const std::string& name) const;
  bool exists(const std::string& path) const;
  // Paths of every dataset under `group`, relative to it, sorted (e.g. "solid/residual").
  std::vector<std::string> datasets(const std::string& group) const;

 private:
  long long file_;
};

// Where the crack of a coupled run's last crack snapshot (/fields/walls/<n>/xy) lies.
struct CrackExtent {
  double x_min = 0, x_max = 0, y_abs = 0;  // m; y_abs: the largest |y| of a wall node
};
CrackExtent last_crack_extent(const H5Reader& h5);

}  // namespace hydrofrac::testing
