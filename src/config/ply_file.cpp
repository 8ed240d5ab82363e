// Boundary code (config layer): the strict PLY reader (see ply_file.hpp). Format as in Greg Turk's PLY
// description (1994): a text header of `element` and `property` lines ended by `end_header`, then the elements in
// header order, ASCII one instance per line or binary packed in the stated byte order.
#include "rotorsim/config/ply_file.hpp"

#include "rotorsim/core/errors.hpp"

#include <fmt/format.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace rotorsim::config {

namespace {

// The most corners one face may list: a fuselage panel is a triangle or a quad; 1024 leaves room for any
// exporter's n-gons while a damaged count (e.g. 4e9 in a uint) is refused before anything is allocated.
constexpr long long kMaxFaceCorners = 1024;

enum class Scalar { i8, u8, i16, u16, i32, u32, f32, f64 };

struct Property {
  std::string name;
  bool is_list = false;
  Scalar count_type = Scalar::u8;  // lists only
  Scalar type = Scalar::f32;       // the value's, or the list items'
};

struct Element {
  std::string name;
  long long count = 0;
  int header_line = 0;
  std::vector<Property> properties;
};

enum class Format { ascii, binary_le, binary_be };

bool parse_scalar_name(std::string_view s, Scalar* out) {
  static const std::pair<const char*, Scalar> kNames[] = {
      {"char", Scalar::i8},     {"int8", Scalar::i8},     {"uchar", Scalar::u8},   {"uint8", Scalar::u8},
      {"short", Scalar::i16},   {"int16", Scalar::i16},   {"ushort", Scalar::u16}, {"uint16", Scalar::u16},
      {"int", Scalar::i32},     {"int32", Scalar::i32},   {"uint", Scalar::u32},   {"uint32", Scalar::u32},
      {"float", Scalar::f32},   {"float32", Scalar::f32}, {"double", Scalar::f64}, {"float64", Scalar::f64}};
  for (const auto& [name, type] : kNames)
    if (s == name) {
      *out = type;
      return true;
    }
  return false;
}

bool is_integer(Scalar t) { return t != Scalar::f32 && t != Scalar::f64; }

std::size_t size_of(Scalar t) {
  switch (t) {
    case Scalar::i8: case Scalar::u8: return 1;
    case Scalar::i16: case Scalar::u16: return 2;
    case Scalar::i32: case Scalar::u32: case Scalar::f32: return 4;
    case Scalar::f64: return 8;
  }
  return 1;
}

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

// Cuts `bytes` at `pos` into the next line (without its '\n' and a '\r' before it); false at the end.
bool next_line(std::string_view bytes, std::size_t* pos, std::string_view* line) {
  if (*pos >= bytes.size()) return false;
  const std::size_t end = bytes.find('\n', *pos);
  const std::size_t stop = end == std::string_view::npos ? bytes.size() : end;
  *line = bytes.substr(*pos, stop - *pos);
  if (!line->empty() && line->back() == '\r') line->remove_suffix(1);
  *pos = end == std::string_view::npos ? bytes.size() : end + 1;
  return true;
}

std::string shown(std::string_view s) {  // a damaged line quoted without flooding the message
  std::string out;
  for (char c : s.substr(0, 60)) out += (c >= 32 && c < 127) ? c : '?';
  if (s.size() > 60) out += "...";
  return out;
}

struct Header {
  Format format = Format::ascii;
  std::vector<Element> elements;
  std::size_t body_offset = 0;
  int n_lines = 0;
};

Header parse_header(std::string_view bytes, const std::string& path) {
  Header h;
  std::size_t pos = 0;
  std::string_view line;
  bool have_format = false;
  const auto fail = [&](const std::string& what) {
    throw InputError(fmt::format("{}:{}: PLY header: {}", path, h.n_lines, what));
  };
  while (true) {
    if (!next_line(bytes, &pos, &line)) {
      ++h.n_lines;
      fail("expected an 'end_header' line, got the end of the file (a truncated or damaged PLY file)");
    }
    ++h.n_lines;
    if (h.n_lines == 1) {
      if (line != "ply") fail(fmt::format("expected the magic line 'ply', got '{}'", shown(line)));
      continue;
    }
    const auto w = split_words(line);
    if (w.empty()) fail("expected a header line, got an empty line");
    const std::string_view key = w[0];
    if (key == "comment" || key == "obj_info") continue;
    if (h.n_lines == 2 && key != "format")
      fail(fmt::format("expected 'format ascii|binary_little_endian|binary_big_endian 1.0' as the second line, got '{}'",
                       shown(line)));
    if (key == "format") {
      if (have_format) fail("expected one 'format' line, got a second");
      if (w.size() != 3 || (w[2] != "1.0" && w[2] != "1"))
        fail(fmt::format("expected 'format <ascii|binary_little_endian|binary_big_endian> 1.0', got '{}'", shown(line)));
      if (w[1] == "ascii") h.format = Format::ascii;
      else if (w[1] == "binary_little_endian") h.format = Format::binary_le;
      else if (w[1] == "binary_big_endian") h.format = Format::binary_be;
      else fail(fmt::format("expected the format ascii, binary_little_endian or binary_big_endian, got '{}'", shown(w[1])));
      have_format = true;
    } else if (key == "element") {
      long long count = -1;
      if (w.size() != 3 || std::from_chars(w[2].data(), w[2].data() + w[2].size(), count).ptr != w[2].data() + w[2].size() ||
          count < 0)
        fail(fmt::format("expected 'element <name> <count>' with a whole count >= 0, got '{}'", shown(line)));
      // Every instance takes at least one byte of the file, so a larger count is a damaged header (and would
      // otherwise size the allocations below).
      if (count > static_cast<long long>(bytes.size()))
        fail(fmt::format("element '{}': expected a count the file's {} bytes can hold, got {}", shown(w[1]),
                         bytes.size(), count));
      for (const auto& e : h.elements)
        if (e.name == w[1]) fail(fmt::format("expected each element once, got a second '{}'", shown(w[1])));
      h.elements.push_back({std::string(w[1]), count, h.n_lines, {}});
    } else if (key == "property") {
      if (h.elements.empty()) fail("expected an 'element' line before the first 'property'");
      Property p;
      bool ok = false;
      if (w.size() == 3) {
        ok = parse_scalar_name(w[1], &p.type);
        p.name = std::string(w[2]);
      } else if (w.size() == 5 && w[1] == "list") {
        p.is_list = true;
        ok = parse_scalar_name(w[2], &p.count_type) && is_integer(p.count_type) && parse_scalar_name(w[3], &p.type);
        p.name = std::string(w[4]);
      }
      if (!ok)
        fail(fmt::format("expected 'property <type> <name>' or 'property list <integer type> <type> <name>' (types "
                         "char uchar short ushort int uint float double, or int8 ... float64), got '{}'",
                         shown(line)));
      for (const auto& q : h.elements.back().properties)
        if (q.name == p.name) fail(fmt::format("expected each property of an element once, got a second '{}'", shown(p.name)));
      h.elements.back().properties.push_back(p);
    } else if (key == "end_header") {
      if (w.size() != 1) fail(fmt::format("expected 'end_header' alone on its line, got '{}'", shown(line)));
      if (!have_format) fail("expected a 'format' line before 'end_header'");
      for (const auto& e : h.elements)
        if (e.properties.empty() && e.count > 0)
          throw InputError(fmt::format("{}:{}: PLY header: element '{}': expected at least one property, got none",
                                       path, e.header_line, e.name));
      h.body_offset = pos;
      return h;
    } else {
      fail(fmt::format("expected 'format', 'comment', 'obj_info', 'element', 'property' or 'end_header', got '{}'",
                       shown(line)));
    }
  }
}

// What the reader keeps of an element's properties: x, y, z of `vertex`, the corner list of `face`.
enum class Role { skip, x, y, z, corners };

struct Layout {
  std::vector<Role> roles;  // one per property
};

// Reads the body one value at a time, in ASCII or binary; every refusal says where.
class BodyReader {
 public:
  BodyReader(std::string_view bytes, const Header& h, const std::string& path)
      : bytes_(bytes), pos_(h.body_offset), format_(h.format), path_(path), line_no_(h.n_lines) {}

  // ASCII: moves to the next non-blank line, which holds one element instance.
  void begin_instance(const Element& e, long long i) {
    if (format_ != Format::ascii) return;
    while (true) {
      if (!next_line(bytes_, &pos_, &line_)) {
        ++line_no_;
        fail_here(fmt::format("expected instance {} of {} of element '{}', got the end of the file", i + 1, e.count,
                              e.name));
      }
      ++line_no_;
      words_ = split_words(line_);
      if (!words_.empty()) break;
    }
    word_ = 0;
  }
  void end_instance(const Element& e, long long i) {
    if (format_ == Format::ascii && word_ != words_.size())
      fail_here(fmt::format("element '{}' instance {}: expected {} values on its line, got {} (line '{}')", e.name,
                            i + 1, word_, words_.size(), shown(line_)));
  }

  // One value of type t: integers exactly, floats as doubles. A refusal names element e's instance i, property p.
  double value(Scalar t, const Element& e, long long i, const Property& p, const char* part = "") {
    const auto what = [&] { return fmt::format("element '{}' instance {} property '{}'{}", e.name, i + 1, p.name, part); };
    if (format_ == Format::ascii) {
      if (word_ >= words_.size())
        fail_here(fmt::format("{}: expected a value, got the end of the line '{}'", what(), shown(line_)));
      const std::string_view s = words_[word_++];
      if (is_integer(t)) {
        long long v = 0;
        const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
        if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !in_range(t, v))
          fail_here(fmt::format("{}: expected a whole number of PLY type {}, got '{}'", what(), type_name(t), shown(s)));
        return static_cast<double>(v);
      }
      double v = 0.0;
      const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
      if (r.ec != std::errc() || r.ptr != s.data() + s.size())
        fail_here(fmt::format("{}: expected a number, got '{}'", what(), shown(s)));
      return v;
    }
    const std::size_t n = size_of(t);
    if (bytes_.size() - pos_ < n)
      throw InputError(fmt::format("{}: byte {}: {}: expected {} more bytes, got the end of the file (a truncated PLY "
                                   "file)", path_, pos_, what(), n));
    unsigned char b[8];
    std::memcpy(b, bytes_.data() + pos_, n);
    pos_ += n;
    if (format_ == Format::binary_be)
      for (std::size_t k = 0; k < n / 2; ++k) std::swap(b[k], b[n - 1 - k]);
    // Values are assembled in the host's order, which must be little-endian (x86-64 and arm64 Linux).
    static_assert(std::endian::native == std::endian::little && sizeof(float) == 4 && sizeof(double) == 8);
    switch (t) {
      case Scalar::i8: { std::int8_t v; std::memcpy(&v, b, 1); return v; }
      case Scalar::u8: { std::uint8_t v; std::memcpy(&v, b, 1); return v; }
      case Scalar::i16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
      case Scalar::u16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
      case Scalar::i32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
      case Scalar::u32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
      case Scalar::f32: { float v; std::memcpy(&v, b, 4); return v; }
      case Scalar::f64: { double v; std::memcpy(&v, b, 8); return v; }
    }
    return 0.0;
  }

  void check_end() {
    if (format_ == Format::ascii) {
      std::string_view line;
      while (next_line(bytes_, &pos_, &line)) {
        ++line_no_;
        if (!split_words(line).empty())
          fail_here(fmt::format("expected the end of the file after the last element, got '{}'", shown(line)));
      }
    } else if (pos_ != bytes_.size()) {
      throw InputError(fmt::format("{}: byte {}: expected the end of the file after the last element, got {} more "
                                   "bytes (a header that does not match its body)", path_, pos_, bytes_.size() - pos_));
    }
  }

  [[noreturn]] void fail_here(const std::string& what) const {
    if (format_ == Format::ascii) throw InputError(fmt::format("{}:{}: {}", path_, line_no_, what));
    throw InputError(fmt::format("{}: byte {}: {}", path_, pos_, what));
  }

 private:
  static bool in_range(Scalar t, long long v) {
    switch (t) {
      case Scalar::i8: return v >= -128 && v <= 127;
      case Scalar::u8: return v >= 0 && v <= 255;
      case Scalar::i16: return v >= -32768 && v <= 32767;
      case Scalar::u16: return v >= 0 && v <= 65535;
      case Scalar::i32: return v >= std::numeric_limits<std::int32_t>::min() && v <= std::numeric_limits<std::int32_t>::max();
      case Scalar::u32: return v >= 0 && v <= std::numeric_limits<std::uint32_t>::max();
      default: return true;
    }
  }
  static const char* type_name(Scalar t) {
    switch (t) {
      case Scalar::i8: return "char";
      case Scalar::u8: return "uchar";
      case Scalar::i16: return "short";
      case Scalar::u16: return "ushort";
      case Scalar::i32: return "int";
      case Scalar::u32: return "uint";
      case Scalar::f32: return "float";
      case Scalar::f64: return "double";
    }
    return "?";
  }

  std::string_view bytes_;
  std::size_t pos_;
  Format format_;
  const std::string& path_;
  int line_no_;
  std::string_view line_;
  std::vector<std::string_view> words_;
  std::size_t word_ = 0;
};

}  // namespace

bool looks_like_ply(std::string_view bytes) {
  return bytes.rfind("ply\n", 0) == 0 || bytes.rfind("ply\r\n", 0) == 0;
}

PlyPolygons parse_ply(std::string_view bytes, const std::string& path) {
  const Header h = parse_header(bytes, path);
  const Element* vertex = nullptr;
  const Element* face = nullptr;
  std::vector<Layout> layouts(h.elements.size());
  for (std::size_t ie = 0; ie < h.elements.size(); ++ie) {
    const Element& e = h.elements[ie];
    Layout& L = layouts[ie];
    L.roles.assign(e.properties.size(), Role::skip);
    if (e.name == "vertex") vertex = &e;
    if (e.name == "face") face = &e;
    int found_xyz = 0, found_corners = 0;
    for (std::size_t ip = 0; ip < e.properties.size(); ++ip) {
      const Property& p = e.properties[ip];
      if (e.name == "vertex" && (p.name == "x" || p.name == "y" || p.name == "z")) {
        if (p.is_list)
          throw InputError(fmt::format("{}:{}: PLY header: element 'vertex': expected property '{}' to be a number, "
                                       "got a list", path, e.header_line, p.name));
        L.roles[ip] = p.name == "x" ? Role::x : p.name == "y" ? Role::y : Role::z;
        ++found_xyz;
      }
      if (e.name == "face" && (p.name == "vertex_indices" || p.name == "vertex_index")) {
        if (!p.is_list || !is_integer(p.type))
          throw InputError(fmt::format("{}:{}: PLY header: element 'face': expected '{}' to be a list of whole "
                                       "numbers, got another type", path, e.header_line, p.name));
        L.roles[ip] = Role::corners;
        ++found_corners;
      }
    }
    if (e.name == "vertex" && found_xyz != 3)
      throw InputError(fmt::format("{}:{}: PLY header: element 'vertex': expected properties x, y and z, got {} of them",
                                   path, e.header_line, found_xyz));
    if (e.name == "face" && found_corners != 1)
      throw InputError(fmt::format("{}:{}: PLY header: element 'face': expected one list property 'vertex_indices' "
                                   "(or 'vertex_index'), got {}", path, e.header_line, found_corners));
  }
  if (!vertex || !face)
    throw InputError(fmt::format("{}: PLY header: expected elements 'vertex' and 'face', got {}", path,
                                 !vertex && !face ? "neither" : !vertex ? "no 'vertex'" : "no 'face'"));

  PlyPolygons out;
  out.vertices.reserve(static_cast<std::size_t>(vertex->count));
  out.offset.reserve(static_cast<std::size_t>(face->count) + 1);
  BodyReader r(bytes, h, path);
  for (std::size_t ie = 0; ie < h.elements.size(); ++ie) {
    const Element& e = h.elements[ie];
    const Layout& L = layouts[ie];
    for (long long i = 0; i < e.count; ++i) {
      r.begin_instance(e, i);
      Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
      for (std::size_t ip = 0; ip < e.properties.size(); ++ip) {
        const Property& p = e.properties[ip];
        const auto what = [&] { return fmt::format("element '{}' instance {} property '{}'", e.name, i + 1, p.name); };
        if (!p.is_list) {
          const double v = r.value(p.type, e, i, p);
          if (L.roles[ip] == Role::x) xyz.x() = v;
          if (L.roles[ip] == Role::y) xyz.y() = v;
          if (L.roles[ip] == Role::z) xyz.z() = v;
          continue;
        }
        const double n_items = r.value(p.count_type, e, i, p, " (its count)");
        if (n_items < 0 || n_items > kMaxFaceCorners)
          r.fail_here(fmt::format("{} (its count): expected a list of 0 to {} items, got a count of {}", what(), kMaxFaceCorners,
                                  n_items));
        for (long long k = 0; k < static_cast<long long>(n_items); ++k) {
          const double v = r.value(p.type, e, i, p);
          if (L.roles[ip] != Role::corners) continue;
          if (v < 0 || v >= static_cast<double>(vertex->count))
            r.fail_here(fmt::format("{}: expected vertex indices from 0 to {}, got {}", what(), vertex->count - 1, v));
          out.corner.push_back(static_cast<int>(v));
        }
      }
      r.end_instance(e, i);
      if (&e == vertex) {
        if (!xyz.allFinite())
          r.fail_here(fmt::format("element 'vertex' instance {}: expected finite coordinates, got ({}, {}, {})", i + 1,
                                  xyz.x(), xyz.y(), xyz.z()));
        out.vertices.push_back(xyz);
      }
      if (&e == face) out.offset.push_back(static_cast<int>(out.corner.size()));
    }
  }
  r.check_end();
  return out;
}

}  // namespace rotorsim::config
