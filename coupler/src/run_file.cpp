#include "hydrofrac/coupler/run_file.hpp"

#include <filesystem>
#include <stdexcept>

namespace hydrofrac::coupler {

namespace {

constexpr hsize_t kChunkRows = 512;
constexpr std::size_t kBufferRows = 1024;

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: " + what + " failed");
}

// Variable-length UTF-8 strings: h5py reads them as str, h5dump prints them as text.
hid_t utf8_string_type() {
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  return type;
}

void write_string_attribute(hid_t object, const std::string& name, const std::string& value) {
  hid_t type = utf8_string_type();
  hid_t space = H5Screate(H5S_SCALAR);
  if (H5Aexists(object, name.c_str()) > 0) H5Adelete(object, name.c_str());
  hid_t attr = H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  const char* text = value.c_str();
  herr_t status = H5Awrite(attr, type, &text);
  H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
  check(status, "writing attribute '" + name + "'");
}

}  // namespace

RunFile::RunFile(const std::string& path, const std::string& scene_text, double flush_interval_s)
    : path_(path), flush_interval_s_(flush_interval_s), last_flush_(std::chrono::steady_clock::now()) {
  const auto parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0)
    throw std::runtime_error("cannot create the result file '" + path + "' (check run.output and that its folder is writable)");

  // The scene text, verbatim.
  hid_t type = utf8_string_type();
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t ds = H5Dcreate2(file_, "scene", type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const char* text = scene_text.c_str();
  check(H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &text), "writing /scene");
  H5Dclose(ds);
  H5Sclose(space);
  H5Tclose(type);
  hid_t group = H5Gcreate2(file_, "history", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Gclose(group);
  set_attribute("status", "running");
}

RunFile::RunFile(const std::string& path, const Resume& resume, double flush_interval_s)
    : path_(path), flush_interval_s_(flush_interval_s), last_flush_(std::chrono::steady_clock::now()) {
  file_ = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (file_ < 0)
    throw std::runtime_error("cannot open the result file '" + path + "' to continue the run (is it an HDF5 file "
                             "written by hydrofrac-coupler, and writable?)");
  columns_ = resume.columns;
  hid_t history = H5Gopen2(file_, "history", H5P_DEFAULT);
  if (history < 0) throw std::runtime_error("the result file '" + path + "' has no /history group");
  for (const std::string& name : columns_) {
    hid_t ds = H5Dopen2(history, name.c_str(), H5P_DEFAULT);
    if (ds < 0) {
      H5Gclose(history);
      throw std::runtime_error("the result file '" + path + "' has no history column '" + name +
                               "' that its restart point lists");
    }
    hid_t space = H5Dget_space(ds);
    hsize_t rows = 0;
    H5Sget_simple_extent_dims(space, &rows, nullptr);
    H5Sclose(space);
    if (rows < resume.rows) {
      H5Dclose(ds);
      H5Gclose(history);
      throw std::runtime_error("the result file '" + path + "' holds " + std::to_string(rows) + " rows of '" + name +
                               "', fewer than the " + std::to_string(resume.rows) + " its restart point was written after");
    }
    check(H5Dset_extent(ds, &resume.rows), "cutting history column '" + name + "' back to the restart point");
    datasets_.push_back(ds);
  }
  H5Gclose(history);
  rows_written_ = resume.rows;
  set_attribute("status", "running");
}

void RunFile::set_attribute(const std::string& name, const std::string& value) {
  write_string_attribute(file_, name, value);
}

void RunFile::set_attribute(const std::string& name, double value) {
  hid_t space = H5Screate(H5S_SCALAR);
  if (H5Aexists(file_, name.c_str()) > 0) H5Adelete(file_, name.c_str());
  hid_t attr = H5Acreate2(file_, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
  herr_t status = H5Awrite(attr, H5T_NATIVE_DOUBLE, &value);
  H5Aclose(attr);
  H5Sclose(space);
  check(status, "writing attribute '" + name + "'");
}

void RunFile::define_columns(const std::vector<std::string>& names) {
  if (!columns_.empty()) throw std::logic_error("RunFile::define_columns called twice");
  columns_ = names;
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  const hsize_t chunk = kChunkRows;
  H5Pset_chunk(dcpl, 1, &chunk);
  const hsize_t zero = 0, unlimited = H5S_UNLIMITED;
  hid_t space = H5Screate_simple(1, &zero, &unlimited);
  hid_t history = H5Gopen2(file_, "history", H5P_DEFAULT);
  for (const std::string& name : names) {
    hid_t ds = H5Dcreate2(history, name.c_str(), H5T_NATIVE_DOUBLE, space, lcpl, dcpl, H5P_DEFAULT);
    if (ds < 0) throw std::runtime_error("HDF5: cannot create history column '" + name + "'");
    datasets_.push_back(ds);
  }
  H5Gclose(history);
  H5Sclose(space);
  H5Pclose(dcpl);
  H5Pclose(lcpl);
}

void RunFile::append_row(std::span<const double> row) {
  if (row.size() != columns_.size())
    throw std::logic_error("history row has " + std::to_string(row.size()) + " values for " +
                           std::to_string(columns_.size()) + " columns");
  buffer_.insert(buffer_.end(), row.begin(), row.end());
  const double since = std::chrono::duration<double>(std::chrono::steady_clock::now() - last_flush_).count();
  if (buffer_.size() >= kBufferRows * columns_.size() || since >= flush_interval_s_) flush();
}

void RunFile::write_buffered() {
  if (columns_.empty() || buffer_.empty()) return;
  const std::size_t ncol = columns_.size();
  const hsize_t nrows = buffer_.size() / ncol;
  std::vector<double> column(nrows);
  const hsize_t new_size = rows_written_ + nrows;
  hid_t memspace = H5Screate_simple(1, &nrows, nullptr);
  for (std::size_t c = 0; c < ncol; ++c) {
    for (hsize_t r = 0; r < nrows; ++r) column[r] = buffer_[r * ncol + c];
    check(H5Dset_extent(datasets_[c], &new_size), "extending history column '" + columns_[c] + "'");
    hid_t filespace = H5Dget_space(datasets_[c]);
    H5Sselect_hyperslab(filespace, H5S_SELECT_SET, &rows_written_, nullptr, &nrows, nullptr);
    herr_t status = H5Dwrite(datasets_[c], H5T_NATIVE_DOUBLE, memspace, filespace, H5P_DEFAULT, column.data());
    H5Sclose(filespace);
    check(status, "writing history column '" + columns_[c] + "'");
  }
  H5Sclose(memspace);
  rows_written_ = new_size;
  buffer_.clear();
}

void RunFile::flush() {
  write_buffered();
  check(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flushing '" + path_ + "'");
  last_flush_ = std::chrono::steady_clock::now();
}

RunFile::~RunFile() {
  try {
    write_buffered();
  } catch (...) {
  }
  for (hid_t ds : datasets_) H5Dclose(ds);
  if (file_ >= 0) H5Fclose(file_);
}

}  // namespace hydrofrac::coupler
