#pragma once
// Typed, checked access to a TOML scene file or to one of its sections. Every error names the
// file, the full key and the bad value, so a user can fix the scene without reading code.
// The solvers use it too: Configure carries their section as TOML text.
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace hydrofrac::protocol {

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Allowed interval for a number; `exclusive_min` for "strictly positive" and the like.
struct Bounds {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool exclusive_min = false;

  static Bounds positive() { return {0.0, std::numeric_limits<double>::infinity(), true}; }
  static Bounds at_least(double lo) { return {lo}; }
  static Bounds between(double lo, double hi) { return {lo, hi}; }
  std::string describe() const;
  bool contains(double v) const;
};

class SceneTable {
 public:
  // Parses TOML text; `source` names it in errors (a file path). `prefix` is the section the
  // text came from (a participant's "solid"), so errors name the key as it is in the file.
  static SceneTable parse(std::string_view text, std::string source, std::string prefix = "");
  static SceneTable parse_file(const std::string& path);

  bool has(std::string_view key) const;
  bool is_string(std::string_view key) const;

  double number(std::string_view key, Bounds bounds = {}) const;
  double number_or(std::string_view key, double fallback, Bounds bounds = {}) const;
  std::int64_t integer(std::string_view key, Bounds bounds = {}) const;
  std::int64_t integer_or(std::string_view key, std::int64_t fallback, Bounds bounds = {}) const;
  std::string string(std::string_view key) const;
  std::string string_or(std::string_view key, std::string fallback) const;
  bool boolean_or(std::string_view key, bool fallback) const;

  // An array of numbers, e.g. from = [0.0, 1.5]; `size` > 0 requires exactly that many.
  std::vector<double> numbers(std::string_view key, std::size_t size = 0) const;
  // An array of tables ([[key]] in the file), possibly empty when the key is absent.
  std::vector<SceneTable> tables(std::string_view key) const;
  // Keys of this table, in file order.
  std::vector<std::string> keys() const;

  SceneTable section(std::string_view key) const;
  std::optional<SceneTable> optional_section(std::string_view key) const;

  // The table as TOML text (what a participant receives in Configure).
  std::string to_toml() const;
  const std::string& source() const { return source_; }
  // Full dotted name of `key` inside this table, e.g. "solid.relaxation".
  std::string full_key(std::string_view key) const;

 private:
  SceneTable(toml::table table, std::string source, std::string prefix);
  const toml::node* find(std::string_view key) const;
  [[noreturn]] void fail(std::string_view key, const std::string& what) const;
  double checked(std::string_view key, const toml::node& node, Bounds bounds, bool integral) const;

  toml::table table_;
  std::string source_;
  std::string prefix_;
};

}  // namespace hydrofrac::protocol
