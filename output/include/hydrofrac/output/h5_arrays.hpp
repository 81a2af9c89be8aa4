#pragma once
// Small helpers over the HDF5 C API: 1-D or row-major 2-D arrays, scalar attributes, groups.
// Every failure throws std::runtime_error naming the object.
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace hydrofrac::output {

// `columns` = 0 writes a 1-D dataset; otherwise (size / columns) x columns.
void write_array(hid_t where, const std::string& name, const std::vector<double>& data, hsize_t columns = 0);
// Stored as 32-bit floats, deflate-compressed (fields on a lattice: mostly zeros in the walls).
// `dims` gives the shape (row-major; their product is data.size()).
void write_compressed_float(hid_t where, const std::string& name, const std::vector<float>& data,
                            const std::vector<hsize_t>& dims);
void write_array(hid_t where, const std::string& name, const std::vector<std::int64_t>& data, hsize_t columns = 0);
void write_attribute(hid_t object, const std::string& name, double value);
// Creates `path` (and the groups above it); the caller closes the returned handle.
hid_t create_group(hid_t where, const std::string& path);

// An HDF5 file created (truncated) on construction and closed by the destructor.
class H5File {
 public:
  explicit H5File(const std::string& path);
  H5File(const H5File&) = delete;
  H5File& operator=(const H5File&) = delete;
  ~H5File();
  hid_t handle() const { return file_; }
  const std::string& path() const { return path_; }
  void flush() const;

 private:
  std::string path_;
  hid_t file_ = -1;
};

}  // namespace hydrofrac::output
