#include "hydrofrac/output/h5_arrays.hpp"

#include <filesystem>
#include <stdexcept>

namespace hydrofrac::output {

namespace {

template <class T>
void write(hid_t where, const std::string& name, hid_t type, const std::vector<T>& data, hsize_t columns) {
  const hsize_t dims[2] = {columns ? data.size() / columns : data.size(), columns};
  hid_t space = H5Screate_simple(columns ? 2 : 1, dims, nullptr);
  hid_t ds = H5Dcreate2(where, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = ds < 0 ? -1 : data.empty() ? 0 : H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  if (ds >= 0) H5Dclose(ds);
  H5Sclose(space);
  if (status < 0) throw std::runtime_error("HDF5: writing dataset '" + name + "' failed");
}

}  // namespace

void write_array(hid_t where, const std::string& name, const std::vector<double>& data, hsize_t columns) {
  write(where, name, H5T_NATIVE_DOUBLE, data, columns);
}

void write_array(hid_t where, const std::string& name, const std::vector<std::int64_t>& data, hsize_t columns) {
  write(where, name, H5T_NATIVE_INT64, data, columns);
}

void write_compressed_float(hid_t where, const std::string& name, const std::vector<float>& data,
                            const std::vector<hsize_t>& dims) {
  const int rank = static_cast<int>(dims.size());
  hid_t space = H5Screate_simple(rank, dims.data(), nullptr);
  hid_t plist = H5Pcreate(H5P_DATASET_CREATE);
  if (!data.empty()) {
    H5Pset_chunk(plist, rank, dims.data());
    H5Pset_shuffle(plist);
    H5Pset_deflate(plist, 1);
  }
  hid_t ds = H5Dcreate2(where, name.c_str(), H5T_NATIVE_FLOAT, space, H5P_DEFAULT, plist, H5P_DEFAULT);
  const herr_t status =
      ds < 0 ? -1 : data.empty() ? 0 : H5Dwrite(ds, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  if (ds >= 0) H5Dclose(ds);
  H5Pclose(plist);
  H5Sclose(space);
  if (status < 0) throw std::runtime_error("HDF5: writing dataset '" + name + "' failed");
}

void write_attribute(hid_t object, const std::string& name, double value) {
  hid_t space = H5Screate(H5S_SCALAR);
  if (H5Aexists(object, name.c_str()) > 0) H5Adelete(object, name.c_str());
  hid_t attr = H5Acreate2(object, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = attr < 0 ? -1 : H5Awrite(attr, H5T_NATIVE_DOUBLE, &value);
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
  if (status < 0) throw std::runtime_error("HDF5: writing attribute '" + name + "' failed");
}

hid_t create_group(hid_t where, const std::string& path) {
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  hid_t g = H5Gcreate2(where, path.c_str(), lcpl, H5P_DEFAULT, H5P_DEFAULT);
  H5Pclose(lcpl);
  if (g < 0) throw std::runtime_error("HDF5: creating group '" + path + "' failed");
  return g;
}

H5File::H5File(const std::string& path) : path_(path) {
  const auto parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) throw std::runtime_error("cannot create the HDF5 file '" + path + "' (is its folder writable?)");
}

H5File::~H5File() {
  if (file_ >= 0) H5Fclose(file_);
}

void H5File::flush() const { H5Fflush(file_, H5F_SCOPE_GLOBAL); }

}  // namespace hydrofrac::output
