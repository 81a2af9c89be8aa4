#pragma once
// Restart files: a solver's or the coupler's whole state as named arrays, written atomically
// (to PATH.tmp, flushed, then renamed over PATH: a reader sees the old file or the new one,
// never half of one) and read back bit for bit.
//
// Format (little-endian, docs/reliability.md "Restart"): "HFRS", u32 version, u64 record
// count, then per record u32 key length, key, u8 kind, u64 byte count, payload; finally the
// FNV-1a 64-bit hash of everything before it. A truncated, altered or foreign file is refused
// with an error naming the file.
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hydrofrac/messages/protocol.hpp"

namespace hydrofrac::protocol {

class StateWriter {
 public:
  void put(const std::string& key, double value) { put(key, std::span<const double>(&value, 1)); }
  void put(const std::string& key, std::span<const double> values);
  void put(const std::string& key, const Eigen::VectorXd& v) { put(key, std::span<const double>(v.data(), v.size())); }
  void put_integers(const std::string& key, std::span<const std::int64_t> values);
  template <class Int>
  void put_integers(const std::string& key, const std::vector<Int>& values) {
    const std::vector<std::int64_t> wide(values.begin(), values.end());
    put_integers(key, std::span<const std::int64_t>(wide));
  }
  void put_integer(const std::string& key, std::int64_t value) { put_integers(key, std::span<const std::int64_t>(&value, 1)); }
  void put_text(const std::string& key, const std::string& text);
  // Interface data (walls, loads) as one encoded protocol message: exact and versioned.
  void put_interface(const std::string& key, const InterfaceData& data);

  bool has(const std::string& key) const { return records_.count(key) > 0; }
  // Writes PATH.tmp and renames it to PATH. Throws naming the path when that fails.
  void write(const std::string& path) const;

 private:
  struct Record {
    std::uint8_t kind;
    std::vector<std::uint8_t> bytes;
  };
  void put_bytes(const std::string& key, std::uint8_t kind, const void* data, std::size_t size);
  std::map<std::string, Record> records_;
};

class StateReader {
 public:
  // Throws std::runtime_error naming `path` when it is missing, truncated, altered or not a
  // hydrofrac state file.
  explicit StateReader(const std::string& path);
  // The same from bytes already read; `name` stands for the file in messages.
  StateReader(std::span<const std::uint8_t> bytes, const std::string& name);

  const std::string& path() const { return path_; }
  bool has(const std::string& key) const { return records_.count(key) > 0; }
  // A missing key or one of another kind is an error naming the file and the key.
  std::vector<double> doubles(const std::string& key) const;
  double scalar(const std::string& key) const;
  Eigen::VectorXd vector(const std::string& key) const;
  std::vector<std::int64_t> integers(const std::string& key) const;
  std::int64_t integer(const std::string& key) const;
  std::string text(const std::string& key) const;
  InterfaceData interface_data(const std::string& key) const;

 private:
  struct Record {
    std::uint8_t kind;
    std::vector<std::uint8_t> bytes;
  };
  const Record& record(const std::string& key, std::uint8_t kind) const;
  void parse(std::span<const std::uint8_t> bytes);
  void whole_values(const std::string& key, std::size_t bytes) const;
  std::string path_;
  std::map<std::string, Record> records_;
};

// The checksum a state file ends with (FNV-1a 64 of every byte before it): for tools and the
// fuzz harness, which must get past it to reach the records.
std::uint64_t state_file_checksum(std::span<const std::uint8_t> bytes);

}  // namespace hydrofrac::protocol
