#include "support/h5_reader.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hydrofrac::testing {

H5Reader::H5Reader(const std::string& path) {
  file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_ < 0) throw std::runtime_error("cannot open HDF5 file " + path);
}

H5Reader::~H5Reader() { H5Fclose(file_); }

bool H5Reader::exists(const std::string& path) const {
  // H5Lexists fails (and prints HDF5's error stack) when an intermediate group is missing:
  // test each prefix in turn.
  for (std::size_t slash = path.find('/', 1); slash != std::string::npos; slash = path.find('/', slash + 1))
    if (H5Lexists(file_, path.substr(0, slash).c_str(), H5P_DEFAULT) <= 0) return false;
  return H5Lexists(file_, path.c_str(), H5P_DEFAULT) > 0;
}

std::vector<std::string> H5Reader::datasets(const std::string& group) const {
  hid_t g = H5Gopen2(file_, group.c_str(), H5P_DEFAULT);
  if (g < 0) throw std::runtime_error("no group " + group);
  std::vector<std::string> out;
  auto visit = [](hid_t, const char* name, const H5O_info_t* info, void* data) -> herr_t {
    if (info->type == H5O_TYPE_DATASET) static_cast<std::vector<std::string>*>(data)->push_back(name);
    return 0;
  };
  H5Ovisit(g, H5_INDEX_NAME, H5_ITER_INC, visit, &out);
  H5Gclose(g);
  std::sort(out.begin(), out.end());
  return out;
}

CrackExtent last_crack_extent(const H5Reader& h5) {
  std::string last;
  for (const std::string& d : h5.datasets("fields/walls"))
    if (d.size() > 3 && d.compare(d.size() - 3, 3, "/xy") == 0) last = std::max(last, d);
  if (last.empty()) throw std::runtime_error("the result file has no crack snapshot (/fields/walls/<n>/xy)");
  const std::vector<double> xy = h5.column("fields/walls/" + last);
  CrackExtent e;
  for (std::size_t i = 0; i + 1 < xy.size(); i += 2)
    e.x_min = std::min(e.x_min, xy[i]), e.x_max = std::max(e.x_max, xy[i]), e.y_abs = std::max(e.y_abs, std::abs(xy[i + 1]));
  return e;
}

std::vector<double> H5Reader::column(const std::string& dataset) const {
  hid_t ds = H5Dopen2(file_, dataset.c_str(), H5P_DEFAULT);
  if (ds < 0) throw std::runtime_error("no dataset " + dataset);
  hid_t space = H5Dget_space(ds);
  // Any rank, read flat in row-major order.
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  std::vector<double> out(n > 0 ? static_cast<std::size_t>(n) : 0);
  if (n) H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Sclose(space);
  H5Dclose(ds);
  return out;
}

namespace {
// Reads a scalar string written either variable-length or fixed-length, in the file's cset.
std::string read_string(hid_t obj, bool attribute) {
  hid_t type = attribute ? H5Aget_type(obj) : H5Dget_type(obj);
  std::string out;
  if (H5Tis_variable_str(type) > 0) {
    char* text = nullptr;
    const herr_t status = attribute ? H5Aread(obj, type, &text) : H5Dread(obj, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &text);
    if (status >= 0 && text) out = text;
    H5free_memory(text);
  } else {
    out.assign(H5Tget_size(type), '\0');
    if (attribute) H5Aread(obj, type, out.data());
    else H5Dread(obj, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
    while (!out.empty() && out.back() == '\0') out.pop_back();
  }
  H5Tclose(type);
  return out;
}
}  // namespace

std::string H5Reader::string_dataset(const std::string& dataset) const {
  hid_t ds = H5Dopen2(file_, dataset.c_str(), H5P_DEFAULT);
  if (ds < 0) throw std::runtime_error("no dataset " + dataset);
  std::string s = read_string(ds, false);
  H5Dclose(ds);
  return s;
}

std::string H5Reader::string_attribute(const std::string& name) const {
  hid_t a = H5Aopen(file_, name.c_str(), H5P_DEFAULT);
  if (a < 0) throw std::runtime_error("no attribute " + name);
  std::string s = read_string(a, true);
  H5Aclose(a);
  return s;
}

double H5Reader::number_attribute(const std::string& name) const {
  hid_t a = H5Aopen(file_, name.c_str(), H5P_DEFAULT);
  if (a < 0) throw std::runtime_error("no attribute " + name);
  double v = 0;
  H5Aread(a, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(a);
  return v;
}

}  // namespace hydrofrac::testing
