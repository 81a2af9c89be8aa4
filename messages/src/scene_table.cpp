#include "hydrofrac/messages/scene_table.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace hydrofrac::protocol {
namespace {

std::string format_number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string: return "a string (\"" + std::string(*node.as_string()) + "\")";
    case toml::node_type::integer: return "an integer (" + std::to_string(node.as_integer()->get()) + ")";
    case toml::node_type::floating_point: return "a number (" + format_number(node.as_floating_point()->get()) + ")";
    case toml::node_type::boolean: return node.as_boolean()->get() ? "a boolean (true)" : "a boolean (false)";
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    default: return "a date or time";
  }
}

}  // namespace

std::string Bounds::describe() const {
  std::string lo = exclusive_min ? "> " : ">= ";
  if (std::isinf(min) && std::isinf(max)) return "any finite number";
  if (std::isinf(max)) return lo + format_number(min);
  if (std::isinf(min)) return "<= " + format_number(max);
  return lo + format_number(min) + " and <= " + format_number(max);
}

bool Bounds::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (exclusive_min ? !(v > min) : !(v >= min)) return false;
  return v <= max;
}

SceneTable::SceneTable(toml::table table, std::string source, std::string prefix)
    : table_(std::move(table)), source_(std::move(source)), prefix_(std::move(prefix)) {}

SceneTable SceneTable::parse(std::string_view text, std::string source, std::string prefix) {
  try {
    return SceneTable(toml::parse(text, source), source, std::move(prefix));
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << "scene '" << source << "' is not valid TOML at line " << e.source().begin.line << ", column "
       << e.source().begin.column << ": " << e.description();
    throw SceneError(os.str());
  }
}

SceneTable SceneTable::parse_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SceneError("cannot open scene file '" + path + "'");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse(buffer.str(), path);
}

std::string SceneTable::full_key(std::string_view key) const {
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

void SceneTable::fail(std::string_view key, const std::string& what) const {
  throw SceneError("scene '" + source_ + "': key '" + full_key(key) + "' " + what);
}

const toml::node* SceneTable::find(std::string_view key) const {
  return table_.at_path(key).node();
}

bool SceneTable::has(std::string_view key) const { return find(key) != nullptr; }

bool SceneTable::is_string(std::string_view key) const {
  const toml::node* node = find(key);
  return node && node->is_string();
}

double SceneTable::checked(std::string_view key, const toml::node& node, Bounds bounds, bool integral) const {
  double v = 0;
  if (const auto* i = node.as_integer()) {
    v = static_cast<double>(i->get());
  } else if (const auto* f = node.as_floating_point(); f && !integral) {
    v = f->get();
  } else {
    fail(key, std::string("must be ") + (integral ? "an integer" : "a number") + ", got " + type_name(node));
  }
  if (!bounds.contains(v)) fail(key, "= " + format_number(v) + " is out of range: must be " + bounds.describe());
  return v;
}

double SceneTable::number(std::string_view key, Bounds bounds) const {
  const toml::node* node = find(key);
  if (!node) fail(key, "is missing (expected a number " + bounds.describe() + ")");
  return checked(key, *node, bounds, false);
}

double SceneTable::number_or(std::string_view key, double fallback, Bounds bounds) const {
  const toml::node* node = find(key);
  return node ? checked(key, *node, bounds, false) : fallback;
}

std::int64_t SceneTable::integer(std::string_view key, Bounds bounds) const {
  const toml::node* node = find(key);
  if (!node) fail(key, "is missing (expected an integer " + bounds.describe() + ")");
  return static_cast<std::int64_t>(checked(key, *node, bounds, true));
}

std::int64_t SceneTable::integer_or(std::string_view key, std::int64_t fallback, Bounds bounds) const {
  const toml::node* node = find(key);
  return node ? static_cast<std::int64_t>(checked(key, *node, bounds, true)) : fallback;
}

std::string SceneTable::string(std::string_view key) const {
  const toml::node* node = find(key);
  if (!node) fail(key, "is missing (expected a string)");
  if (!node->is_string()) fail(key, "must be a string, got " + type_name(*node));
  return std::string(*node->as_string());
}

std::string SceneTable::string_or(std::string_view key, std::string fallback) const {
  return has(key) ? string(key) : fallback;
}

bool SceneTable::boolean_or(std::string_view key, bool fallback) const {
  const toml::node* node = find(key);
  if (!node) return fallback;
  if (!node->is_boolean()) fail(key, "must be true or false, got " + type_name(*node));
  return node->as_boolean()->get();
}

std::vector<double> SceneTable::numbers(std::string_view key, std::size_t size) const {
  const toml::node* node = find(key);
  const std::string expected = size ? "an array of " + std::to_string(size) + " numbers" : "an array of numbers";
  if (!node) fail(key, "is missing (expected " + expected + ")");
  const toml::array* array = node->as_array();
  if (!array) fail(key, "must be " + expected + ", got " + type_name(*node));
  if (size && array->size() != size) fail(key, "must be " + expected + ", got " + std::to_string(array->size()));
  std::vector<double> out;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& item = *array->get(i);
    if (const auto* f = item.as_floating_point()) out.push_back(f->get());
    else if (const auto* n = item.as_integer()) out.push_back(static_cast<double>(n->get()));
    else fail(key, "must be " + expected + ", but element " + std::to_string(i) + " is " + type_name(item));
    if (!std::isfinite(out.back())) fail(key, "element " + std::to_string(i) + " is not finite");
  }
  return out;
}

std::vector<SceneTable> SceneTable::tables(std::string_view key) const {
  const toml::node* node = find(key);
  if (!node) return {};
  const toml::array* array = node->as_array();
  if (!array) fail(key, "must be an array of tables ([[" + full_key(key) + "]]), got " + type_name(*node));
  std::vector<SceneTable> out;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::table* t = array->get(i)->as_table();
    if (!t) fail(key, "element " + std::to_string(i) + " must be a table, got " + type_name(*array->get(i)));
    out.push_back(SceneTable(*t, source_, full_key(key) + "[" + std::to_string(i) + "]"));
  }
  return out;
}

std::vector<std::string> SceneTable::keys() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : table_) out.emplace_back(k.str());
  return out;
}

SceneTable SceneTable::section(std::string_view key) const {
  const toml::node* node = find(key);
  if (!node) fail(key, "is missing (expected a table [" + full_key(key) + "])");
  if (!node->is_table()) fail(key, "must be a table, got " + type_name(*node));
  return SceneTable(*node->as_table(), source_, full_key(key));
}

std::optional<SceneTable> SceneTable::optional_section(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return section(key);
}

std::string SceneTable::to_toml() const {
  std::ostringstream os;
  os << table_;
  return os.str();
}

}  // namespace hydrofrac::protocol
