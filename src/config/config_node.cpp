// Strict, located YAML reading on top of yaml-cpp (see include/rotorsim/config/config_node.hpp).
#include "rotorsim/config/config_node.hpp"

#include "rotorsim/config/text_file.hpp"
#include "rotorsim/core/errors.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace rotorsim::config {

struct ConfigNode::Impl {
  YAML::Node node;
  std::shared_ptr<const std::string> file;
  std::string path;     // dotted key path; "" for the document root
  YAML::Mark mark;      // where this node (or, for a missing key, its parent) sits
  std::shared_ptr<std::vector<ConfigNode::Resolved>> resolved;  // shared by the whole document

  void record(const std::string& value) const { resolved->push_back({path, value}); }
};

namespace {

std::string scalar_text(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}

std::string format_number(double v) { return fmt::format("{:g}", v); }

// yaml-cpp accepts `.inf`, `-.inf`, `.nan` (YAML 1.2 core schema) and ordinary decimals.
bool parse_double(const YAML::Node& n, double& out) {
  if (!n.IsScalar()) return false;
  try {
    out = n.as<double>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

// yaml-cpp keeps every key of a map and its lookup returns the first: a key written twice would silently lose the
// second value, so a repeated key is refused where it repeats (file:line:col of the second).
void refuse_duplicate_keys(const YAML::Node& n, const std::string& file, const std::string& path) {
  if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) refuse_duplicate_keys(n[i], file, fmt::format("{}[{}]", path, i));
    return;
  }
  if (!n.IsMap()) return;
  std::vector<std::pair<std::string, YAML::Mark>> seen;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = it->first.IsScalar() ? it->first.Scalar() : std::string("<non-scalar key>");
    const std::string kp = path.empty() ? k : path + "." + k;
    for (const auto& [other, first] : seen)
      if (other == k) {
        const YAML::Mark m = it->first.Mark();
        throw InputError(fmt::format("{}:{}:{}: {}: duplicate key (first given at line {}; each key once)", file,
                                     m.line + 1, m.column + 1, kp, first.line + 1));
      }
    seen.emplace_back(k, it->first.Mark());
    refuse_duplicate_keys(it->second, file, kp);
  }
}

// The line (1-based) of the last document-start marker "---" in `text` (1 when absent).
int last_document_marker_line(const std::string& text) {
  int line = 1, found = 1;
  for (std::size_t i = 0; i < text.size(); ++line) {
    const std::size_t end = std::min(text.find('\n', i), text.size());
    if (text.compare(i, 3, "---") == 0 && (i + 3 == end || text[i + 3] == ' ' || text[i + 3] == '\r')) found = line;
    i = end + 1;
  }
  return found;
}

}  // namespace

// --- Range ----------------------------------------------------------------------------------------
bool Range::contains(double v) const {
  if (std::isnan(v)) return false;
  if (std::isinf(v) && !allow_infinite) return false;
  if (min_inclusive ? v < min : v <= min) return false;
  if (max_inclusive ? v > max : v >= max) return false;
  return true;
}

std::string Range::describe() const {
  const bool lo = std::isfinite(min), hi = std::isfinite(max);
  std::string s;
  if (!lo && !hi) s = "a finite number";
  else if (lo && !hi && min == 0.0 && !min_inclusive) s = "a positive number";
  else if (lo && !hi && min == 0.0 && min_inclusive) s = "a non-negative number";
  else if (lo && !hi) s = fmt::format("a number {} {}", min_inclusive ? ">=" : ">", format_number(min));
  else if (!lo && hi) s = fmt::format("a number {} {}", max_inclusive ? "<=" : "<", format_number(max));
  else
    s = fmt::format("a number in {}{}, {}{}", min_inclusive ? "[" : "(", format_number(min),
                    format_number(max), max_inclusive ? "]" : ")");
  if (allow_infinite) s += " (or .inf)";
  return s;
}

// --- construction -----------------------------------------------------------------------------------
ConfigNode::ConfigNode(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ConfigNode::ConfigNode(const ConfigNode& o) : impl_(std::make_unique<Impl>(*o.impl_)) {}
ConfigNode& ConfigNode::operator=(const ConfigNode& o) {
  if (this != &o) impl_ = std::make_unique<Impl>(*o.impl_);
  return *this;
}
ConfigNode::ConfigNode(ConfigNode&&) noexcept = default;
ConfigNode& ConfigNode::operator=(ConfigNode&&) noexcept = default;
ConfigNode::~ConfigNode() = default;

ConfigNode ConfigNode::load_string(const std::string& text, const std::string& name) {
  auto impl = std::make_unique<Impl>();
  impl->file = std::make_shared<const std::string>(name);
  impl->resolved = std::make_shared<std::vector<ConfigNode::Resolved>>();
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(fmt::format("{}:{}:{}: YAML syntax error: {}", name, e.mark.line + 1,
                                 e.mark.column + 1, e.msg));
  }
  if (documents.size() > 1) {
    // yaml-cpp's YAML::Load would read the first document and drop the rest without a word.
    const YAML::Mark m = documents[1].Mark();
    // An empty second document (a trailing '---') has its mark after the marker: point at the marker instead.
    const bool empty = m.is_null() || documents[1].IsNull();
    const int line = empty ? last_document_marker_line(text) : m.line + 1;
    throw InputError(fmt::format("{}:{}:{}: expected one YAML document, got a second one (a '---' line); put every "
                                 "section in one map", name, line, empty ? 1 : m.column + 1));
  }
  if (!documents.empty()) impl->node = documents[0];
  refuse_duplicate_keys(impl->node, name, "");
  if (!impl->node.IsMap())
    throw InputError(fmt::format("{}:1:1: expected a YAML map of sections at the top level, got {}",
                                 name, scalar_text(impl->node)));
  impl->mark = impl->node.Mark();
  return ConfigNode(std::move(impl));
}

ConfigNode ConfigNode::load_file(const std::string& path) {
  return load_string(read_text_file(path, "YAML file"), path);
}

// --- structure ------------------------------------------------------------------------------------------
bool ConfigNode::is_map() const { return impl_->node.IsMap(); }
bool ConfigNode::is_sequence() const { return impl_->node.IsSequence(); }
bool ConfigNode::is_scalar() const { return impl_->node.IsScalar(); }

bool ConfigNode::has(std::string_view key) const {
  return impl_->node.IsMap() && impl_->node[std::string(key)].IsDefined();
}

std::string ConfigNode::child_path(std::string_view key) const {
  return impl_->path.empty() ? std::string(key) : impl_->path + "." + std::string(key);
}

std::optional<ConfigNode> ConfigNode::optional_child(std::string_view key) const {
  if (!impl_->node.IsMap()) fail(fmt::format("a map containing '{}'", key), scalar_text(impl_->node));
  const YAML::Node c = impl_->node[std::string(key)];
  if (!c.IsDefined()) return std::nullopt;
  auto impl = std::make_unique<Impl>();
  impl->node = c;
  impl->file = impl_->file;
  impl->resolved = impl_->resolved;
  impl->path = child_path(key);
  impl->mark = c.Mark().is_null() ? impl_->mark : c.Mark();
  return ConfigNode(std::move(impl));
}

ConfigNode ConfigNode::child(std::string_view key) const {
  auto c = optional_child(key);
  if (!c) {
    throw InputError(fmt::format("{}: {}: missing required key (expected '{}' inside {})", location(),
                                 child_path(key), key,
                                 impl_->path.empty() ? std::string("the top level") : "'" + impl_->path + "'"));
  }
  return *c;
}

void ConfigNode::expect_keys(std::initializer_list<std::string_view> allowed) const {
  if (!impl_->node.IsMap()) fail("a map", scalar_text(impl_->node));
  for (auto it = impl_->node.begin(); it != impl_->node.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), k) != allowed.end()) continue;
    std::string list;
    for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    const YAML::Mark m = it->first.Mark();
    throw InputError(fmt::format("{}:{}:{}: {}: unknown key (expected one of: {})", *impl_->file,
                                 m.line + 1, m.column + 1, child_path(k), list));
  }
}

std::vector<std::string> ConfigNode::keys() const {
  std::vector<std::string> out;
  if (!impl_->node.IsMap()) return out;
  for (auto it = impl_->node.begin(); it != impl_->node.end(); ++it) out.push_back(it->first.Scalar());
  return out;
}

std::size_t ConfigNode::size() const { return impl_->node.size(); }

ConfigNode ConfigNode::at(std::size_t i) const {
  if (!impl_->node.IsSequence()) fail("a list", scalar_text(impl_->node));
  if (i >= impl_->node.size()) fail(fmt::format("a list of at least {} elements", i + 1));
  auto impl = std::make_unique<Impl>();
  impl->node = impl_->node[i];
  impl->file = impl_->file;
  impl->resolved = impl_->resolved;
  impl->path = fmt::format("{}[{}]", impl_->path, i);
  impl->mark = impl->node.Mark().is_null() ? impl_->mark : impl->node.Mark();
  return ConfigNode(std::move(impl));
}

// --- values ------------------------------------------------------------------------------------------------
double ConfigNode::as_number(Range range) const {
  double v = 0.0;
  if (!parse_double(impl_->node, v)) fail(range.describe(), scalar_text(impl_->node));
  if (!range.contains(v)) fail(range.describe(), format_number(v));
  impl_->record(format_number(v));
  return v;
}

std::string ConfigNode::as_string() const {
  if (!impl_->node.IsScalar()) fail("a text value", scalar_text(impl_->node));
  impl_->record(impl_->node.Scalar());
  return impl_->node.Scalar();
}

double ConfigNode::number(std::string_view key, Range range) const { return child(key).as_number(range); }

int ConfigNode::integer(std::string_view key, int min, int max) const {
  const ConfigNode c = child(key);
  const std::string what = fmt::format("an integer in [{}, {}]", min, max);
  double v = 0.0;
  if (!parse_double(c.impl_->node, v) || !std::isfinite(v) || v != std::floor(v))
    c.fail(what, scalar_text(c.impl_->node));
  if (v < min || v > max) c.fail(what, format_number(v));
  c.impl_->record(format_number(v));
  return static_cast<int>(v);
}

bool ConfigNode::boolean(std::string_view key) const {
  const ConfigNode c = child(key);
  try {
    if (c.impl_->node.IsScalar()) {
      const bool b = c.impl_->node.as<bool>();
      c.impl_->record(b ? "true" : "false");
      return b;
    }
  } catch (const YAML::Exception&) {
  }
  c.fail("true or false", scalar_text(c.impl_->node));
}

std::string ConfigNode::string(std::string_view key) const { return child(key).as_string(); }

std::string ConfigNode::choice(std::string_view key, std::initializer_list<std::string_view> choices) const {
  const ConfigNode c = child(key);
  std::string list;
  for (auto a : choices) list += (list.empty() ? "" : " | ") + std::string(a);
  if (!c.impl_->node.IsScalar()) c.fail("one of " + list, scalar_text(c.impl_->node));
  const std::string v = c.impl_->node.Scalar();
  if (std::find(choices.begin(), choices.end(), v) == choices.end()) c.fail("one of " + list, "'" + v + "'");
  c.impl_->record(v);
  return v;
}

std::vector<double> ConfigNode::numbers(std::string_view key, Range range, std::size_t min_size) const {
  const ConfigNode c = child(key);
  if (!c.impl_->node.IsSequence())
    c.fail(fmt::format("a list of at least {} numbers", min_size), scalar_text(c.impl_->node));
  if (c.size() < min_size)
    c.fail(fmt::format("a list of at least {} numbers", min_size), fmt::format("{} elements", c.size()));
  std::vector<double> out;
  out.reserve(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) out.push_back(c.at(i).as_number(range));
  return out;
}

const std::vector<ConfigNode::Resolved>& ConfigNode::resolved() const { return *impl_->resolved; }

// --- location and errors ---------------------------------------------------------------------------------------
const std::string& ConfigNode::file() const { return *impl_->file; }
int ConfigNode::line() const { return impl_->mark.is_null() ? 1 : impl_->mark.line + 1; }
int ConfigNode::column() const { return impl_->mark.is_null() ? 1 : impl_->mark.column + 1; }
std::string ConfigNode::key_path() const { return impl_->path.empty() ? std::string("(top level)") : impl_->path; }
std::string ConfigNode::location() const { return fmt::format("{}:{}:{}", file(), line(), column()); }

void ConfigNode::fail(std::string_view expected, std::string_view got) const {
  if (got.empty())
    throw InputError(fmt::format("{}: {}: expected {}", location(), key_path(), expected));
  throw InputError(fmt::format("{}: {}: expected {}, got {}", location(), key_path(), expected, got));
}

void ConfigNode::fail_at(std::string_view key, std::string_view expected, std::string_view got) const {
  if (auto c = optional_child(key)) c->fail(expected, got);
  throw InputError(fmt::format("{}: {}: expected {}{}{}", location(), child_path(key), expected,
                               got.empty() ? "" : ", got ", got));
}

}  // namespace rotorsim::config
