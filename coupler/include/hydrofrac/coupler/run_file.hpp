#pragma once
// One HDF5 file per run:
//
//   /scene                 the scene file's text (string)
//   /history/<column>      1-D float64 datasets, one value per coupling window, all the same
//                          length; columns like time_s, step, solid/residual, fluid/pressure_pa
//   root attributes        hydrofrac_version, scheme, status ("running", "completed",
//                          "failed"), message (why it failed), and summary numbers
//
// Rows are buffered and written in blocks, and the file is flushed at least every
// `flush_interval_s`, so a run that fails leaves a readable file with every step up to the
// failure (the coupler flushes once more before it exits).
#include <hdf5.h>

#include <algorithm>
#include <chrono>
#include <span>
#include <string>
#include <vector>

namespace hydrofrac::coupler {

class RunFile {
 public:
  RunFile(const std::string& path, const std::string& scene_text, double flush_interval_s = 1.0);
  // Reopens the file of a run that stopped, to continue it from a restart point: the history
  // keeps its first `rows` rows of `columns` (what the killed run wrote after the restart
  // point is cut), the status is "running" again. Throws naming the file when it cannot be
  // opened or lacks a column.
  struct Resume {
    std::vector<std::string> columns;
    hsize_t rows = 0;
  };
  RunFile(const std::string& path, const Resume& resume, double flush_interval_s = 1.0);
  RunFile(const RunFile&) = delete;
  RunFile& operator=(const RunFile&) = delete;
  ~RunFile();

  const std::string& path() const { return path_; }
  hid_t handle() const { return file_; }  // for writers of other groups (fields)

  void set_attribute(const std::string& name, const std::string& value);
  void set_attribute(const std::string& name, double value);

  // Fixes the history columns; call once before the first row. Names may contain '/'.
  void define_columns(const std::vector<std::string>& names);
  const std::vector<std::string>& columns() const { return columns_; }
  hsize_t rows() const { return rows_written_ + buffer_.size() / std::max<std::size_t>(columns_.size(), 1); }
  void append_row(std::span<const double> row);

  void flush();

 private:
  void write_buffered();
  std::string path_;
  hid_t file_ = -1;
  std::vector<std::string> columns_;
  std::vector<hid_t> datasets_;
  std::vector<double> buffer_;  // row-major, buffered rows
  hsize_t rows_written_ = 0;
  double flush_interval_s_;
  std::chrono::steady_clock::time_point last_flush_;
};

}  // namespace hydrofrac::coupler
