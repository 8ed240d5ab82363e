// Strict, located reading of YAML configuration (yaml-cpp kept out of this header).
// Every accessor names the file, line, column and key path in its error, states what was expected,
// and never defaults a value silently. Sections call `expect_keys` so unknown keys are errors too.
#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rotorsim::config {

// Constraints a number must meet; the description goes into the error ("a positive number").
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_inclusive = true;
  bool max_inclusive = true;
  bool allow_infinite = false;  // e.g. `.inf` for a rigid spring

  static Range any() { return {}; }
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), false, true}; }
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), true, true}; }
  static Range closed(double lo, double hi) { return {lo, hi, true, true}; }
  static Range open_closed(double lo, double hi) { return {lo, hi, false, true}; }
  Range with_infinite() const {
    Range r = *this;
    r.allow_infinite = true;
    return r;
  }
  std::string describe() const;
  bool contains(double v) const;
};

class ConfigNode {
 public:
  // Parses a YAML file; syntax errors become InputError with the file's line and column.
  static ConfigNode load_file(const std::string& path);
  // Parses YAML text; `name` stands for the file in messages.
  static ConfigNode load_string(const std::string& text, const std::string& name);

  ConfigNode(const ConfigNode&);
  ConfigNode& operator=(const ConfigNode&);
  ConfigNode(ConfigNode&&) noexcept;
  ConfigNode& operator=(ConfigNode&&) noexcept;
  ~ConfigNode();

  // --- structure -------------------------------------------------------------------------------
  bool is_map() const;
  bool is_sequence() const;
  bool is_scalar() const;
  bool has(std::string_view key) const;
  // Required child of a map (error names the missing key and its parent).
  ConfigNode child(std::string_view key) const;
  std::optional<ConfigNode> optional_child(std::string_view key) const;
  // Errors on any key of this map that is not listed (the message lists the allowed ones).
  void expect_keys(std::initializer_list<std::string_view> allowed) const;
  std::vector<std::string> keys() const;
  std::size_t size() const;            // elements of a sequence or entries of a map
  ConfigNode at(std::size_t i) const;  // element of a sequence

  // --- values of children (required) -----------------------------------------------------------
  double number(std::string_view key, Range range = Range::any()) const;
  int integer(std::string_view key, int min, int max) const;
  bool boolean(std::string_view key) const;
  std::string string(std::string_view key) const;
  // One of `choices`; the error lists them.
  std::string choice(std::string_view key, std::initializer_list<std::string_view> choices) const;
  // A sequence of numbers, each in `range`; `min_size` elements at least.
  std::vector<double> numbers(std::string_view key, Range range = Range::any(),
                              std::size_t min_size = 1) const;

  // --- values of this node itself ----------------------------------------------------------------
  double as_number(Range range = Range::any()) const;
  std::string as_string() const;

  // Every value read so far through any node of this document, in reading order: (key path, text).
  // `rotorsim config check` prints it, so the resolved configuration is exactly what was used.
  struct Resolved {
    std::string key_path;
    std::string value;
  };
  const std::vector<Resolved>& resolved() const;

  // --- location and errors -----------------------------------------------------------------------
  const std::string& file() const;
  int line() const;    // 1-based
  int column() const;  // 1-based
  std::string key_path() const;                      // e.g. "main_rotor.radius_m"
  std::string location() const;                      // "file:line:col"
  std::string child_path(std::string_view key) const;
  // Throws InputError "file:line:col: key.path: expected <expected>[, got <got>]" at this node
  // (or at child `key` when it exists).
  [[noreturn]] void fail(std::string_view expected, std::string_view got = {}) const;
  [[noreturn]] void fail_at(std::string_view key, std::string_view expected,
                            std::string_view got = {}) const;

 private:
  struct Impl;
  explicit ConfigNode(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace rotorsim::config
