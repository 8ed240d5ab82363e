// The strict PLY reader (config/ply_file.cpp), which replaced assimp's PLY importer after tests/fuzz found it
// crashing. Truth: the same random mesh written as OBJ and read by assimp (a second, independent reader) must
// give the same SurfaceMesh as its ASCII, little-endian and big-endian PLY; damaged files are refused with the
// file, the line (or byte) and what was expected.
#include "rotorsim/config/mesh_file.hpp"
#include "rotorsim/config/ply_file.hpp"
#include "rotorsim/core/errors.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>

using rotorsim::config::load_mesh;
using rotorsim::config::parse_ply;

namespace {

std::string write_file(const std::string& name, const std::string& bytes) {
  const std::string path = testing::TempDir() + "/rotorsim_ply_" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

struct Polygons {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::vector<int>> faces;
};

// Coordinates are multiples of 1/16 below 64, exact as float, as double and in short decimal text, so every
// writer carries them unchanged and the comparison can be exact.
Polygons random_polygons(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> coord(-1024, 1024), corners(3, 6);
  Polygons p;
  const int nv = 120;
  for (int v = 0; v < nv; ++v) p.vertices.push_back({coord(rng) / 16.0, coord(rng) / 16.0, coord(rng) / 16.0});
  std::uniform_int_distribution<int> index(0, nv - 1);
  for (int f = 0; f < 90; ++f) {
    std::vector<int> face;
    const int n = corners(rng);
    while (static_cast<int>(face.size()) < n) face.push_back(index(rng));  // repeats allowed: degenerate faces too
    p.faces.push_back(face);
  }
  return p;
}

std::string as_obj(const Polygons& p) {
  std::string s;
  char buf[128];
  for (const auto& v : p.vertices) {
    std::snprintf(buf, sizeof buf, "v %.17g %.17g %.17g\n", v[0], v[1], v[2]);
    s += buf;
  }
  for (const auto& f : p.faces) {
    s += "f";
    for (int c : f) {
      s += ' ';
      s += std::to_string(c + 1);
    }
    s += "\n";
  }
  return s;
}

// extras: an extra vertex property (a normal), a colour list and an element the reader must skip.
std::string ply_header(const Polygons& p, const char* format) {
  return std::string("ply\nformat ") + format + " 1.0\ncomment written by test_ply_file\nelement vertex " +
         std::to_string(p.vertices.size()) +
         "\nproperty float x\nproperty float nx\nproperty float y\nproperty float z\nelement face " +
         std::to_string(p.faces.size()) + "\nproperty list uchar int vertex_indices\nproperty uchar flags\n"
         "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n";
}

std::string as_ascii_ply(const Polygons& p) {
  std::string s = ply_header(p, "ascii");
  char buf[128];
  for (const auto& v : p.vertices) {
    std::snprintf(buf, sizeof buf, "%.17g 0.5 %.17g %.17g\n", v[0], v[1], v[2]);
    s += buf;
  }
  for (const auto& f : p.faces) {
    s += std::to_string(f.size());
    for (int c : f) {
      s += ' ';
      s += std::to_string(c);
    }
    s += " 7\n";
  }
  return s + "0 1\n";
}

template <typename T>
void put(std::string& s, T value, bool big_endian) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  if (big_endian)
    for (std::size_t k = 0; k < sizeof(T) / 2; ++k) std::swap(b[k], b[sizeof(T) - 1 - k]);
  s.append(reinterpret_cast<const char*>(b), sizeof(T));
}

std::string as_binary_ply(const Polygons& p, bool big_endian) {
  std::string s = ply_header(p, big_endian ? "binary_big_endian" : "binary_little_endian");
  for (const auto& v : p.vertices) {
    put(s, static_cast<float>(v[0]), big_endian);
    put(s, 0.5f, big_endian);
    put(s, static_cast<float>(v[1]), big_endian);
    put(s, static_cast<float>(v[2]), big_endian);
  }
  for (const auto& f : p.faces) {
    put(s, static_cast<std::uint8_t>(f.size()), big_endian);
    for (int c : f) put(s, static_cast<std::int32_t>(c), big_endian);
    put(s, std::uint8_t{7}, big_endian);
  }
  put(s, std::int32_t{0}, big_endian);
  put(s, std::int32_t{1}, big_endian);
  return s;
}

void expect_same(const rotorsim::panel::SurfaceMesh& a, const rotorsim::panel::SurfaceMesh& b, const char* what) {
  ASSERT_EQ(a.vertices.size(), b.vertices.size()) << what;
  ASSERT_EQ(a.faces.size(), b.faces.size()) << what;
  EXPECT_EQ(a.n_degenerate_faces_read, b.n_degenerate_faces_read) << what;
  for (std::size_t v = 0; v < a.vertices.size(); ++v) EXPECT_EQ(a.vertices[v], b.vertices[v]) << what << " vertex " << v;
  for (std::size_t f = 0; f < a.faces.size(); ++f) EXPECT_EQ(a.faces[f], b.faces[f]) << what << " face " << f;
}

}  // namespace

TEST(PlyFile, AsciiAndBothBinaryOrdersReadAsAssimpReadsTheSameMeshAsObj) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Polygons p = random_polygons(seed);
    int split_obj = 0;
    const auto obj = load_mesh(write_file("random.obj", as_obj(p)), {}, &split_obj);
    std::printf("seed %u: assimp read the OBJ as %zu vertices, %zu faces (%d n-gons fanned, %zu degenerate)\n", seed,
                obj.vertices.size(), obj.faces.size(), split_obj, obj.n_degenerate_faces_read);
    EXPECT_GT(split_obj, 0);  // the sample has n-gons to fan ...
    for (const auto& [name, bytes] : {std::pair{"ascii.ply", as_ascii_ply(p)},
                                      std::pair{"little.ply", as_binary_ply(p, false)},
                                      std::pair{"big.ply", as_binary_ply(p, true)}}) {
      int split = 0;
      const auto ply = load_mesh(write_file(name, bytes), {}, &split);
      EXPECT_EQ(split, split_obj) << name;
      expect_same(ply, obj, name);
    }
  }
}

TEST(PlyFile, RepeatedCornersMakeTrianglesOrDegenerateFaces) {
  const std::string ply = "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\nproperty double y\n"
                          "property double z\nelement face 3\nproperty list uchar uint vertex_index\nend_header\n"
                          "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 1 2\n3 0 0 3\n4 0 1 2 3\n";
  const auto m = load_mesh(write_file("repeat.ply", ply));
  ASSERT_EQ(m.faces.size(), 2u);
  EXPECT_EQ(m.faces[0], (std::array<int, 4>{0, 1, 2, -1}));
  EXPECT_EQ(m.faces[1], (std::array<int, 4>{0, 1, 2, 3}));
  EXPECT_EQ(m.n_degenerate_faces_read, 1u);
}

TEST(PlyFile, DamagedFilesAreRefusedWithTheirPlace) {
  const std::string good_header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                  "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string good_body = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  ASSERT_NO_THROW(parse_ply(good_header + good_body, "good.ply"));
  struct Case {
    std::string bytes, expected;
  };
  const std::vector<Case> cases = {
      {"plyx\n", "good.ply:1: PLY header: expected the magic line 'ply'"},
      {"ply\nelement vertex 3\n", "good.ply:2: PLY header: expected 'format ascii|binary_little_endian"},
      {"ply\nformat ascii 2.0\nend_header\n", "good.ply:2: PLY header: expected 'format <ascii"},
      // the input tests/fuzz found crashing assimp: a damaged `property` line
      {"ply\nformat binary_little_endian 1.0\nelement vertex 4\npropert$ flrtex_indi\nsceend_header\n",
       "good.ply:4: PLY header: expected 'format', 'comment', 'obj_info', 'element', 'property' or 'end_header', got "
       "'propert$ flrtex_indi'"},
      {"ply\nformat ascii 1.0\nproperty float x\nend_header\n", "good.ply:3: PLY header: expected an 'element' line"},
      {"ply\nformat ascii 1.0\nelement vertex 99999999\n", "good.ply:3: PLY header: element 'vertex': expected a count"},
      {"ply\nformat ascii 1.0\nelement vertex -1\n", "good.ply:3: PLY header: expected 'element <name> <count>'"},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\n", "good.ply:4: PLY header: expected 'property <type>"},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty list float int x\n", "good.ply:4: PLY header: expected 'property"},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float x\n", "a second 'x'"},
      {"ply\nformat ascii 1.0\ncomment x\n", "good.ply:4: PLY header: expected an 'end_header' line, got the end"},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n",
       "good.ply:3: PLY header: element 'vertex': expected properties x, y and z, got 2"},
      {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n",
       "expected elements 'vertex' and 'face', got no 'face'"},
      {good_header + "0 0 0\n1 0 0\n0 1\n3 0 1 2\n", "good.ply:12: element 'vertex' instance 3 property 'z': expected a value"},
      {good_header + "0 0 0\n1 0 0\n0 1 0 9\n3 0 1 2\n", "good.ply:12: element 'vertex' instance 3: expected 3 values on its "
                                                        "line, got 4"},
      {good_header + "0 0 0\n1 0 x\n0 1 0\n3 0 1 2\n", "good.ply:11: element 'vertex' instance 2 property 'z': expected a number, got 'x'"},
      {good_header + "0 0 0\n1e999 0 0\n0 1 0\n3 0 1 2\n", "good.ply:11: element 'vertex' instance 2 property 'x': expected a number"},
      {good_header + "0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n", "good.ply:11: element 'vertex' instance 2: expected finite coordinates"},
      {good_header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "good.ply:13: element 'face' instance 1 property 'vertex_indices': expected "
                                                       "vertex indices from 0 to 2, got 3"},
      {good_header + "0 0 0\n1 0 0\n0 1 0\n3 0 1.5 2\n", "expected a whole number of PLY type int, got '1.5'"},
      {good_header + "0 0 0\n1 0 0\n0 1 0\n300 0 1 2\n", "its count): expected a whole number of PLY type uchar, got '300'"},
      {good_header + "0 0 0\n1 0 0\n0 1 0\n", "good.ply:13: expected instance 1 of 1 of element 'face', got the end"},
      {good_header + good_body + "3 0 1 2\n", "good.ply:14: expected the end of the file after the last element"},
  };
  for (const auto& c : cases) {
    try {
      parse_ply(c.bytes, "good.ply");
      ADD_FAILURE() << "no error for: " << c.bytes;
    } catch (const rotorsim::InputError& e) {
      std::printf("%s\n", e.what());
      EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what() << "\n  expected: " << c.expected;
    }
  }
}

TEST(PlyFile, BinaryRefusalsNameTheByte) {
  Polygons p;
  p.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  p.faces = {{0, 1, 2}};
  const std::string full = as_binary_ply(p, false);
  const std::size_t body = full.find("end_header\n") + 11;
  ASSERT_NO_THROW(parse_ply(full, "b.ply"));
  const auto refusal = [](const std::string& bytes) {
    try {
      parse_ply(bytes, "b.ply");
    } catch (const rotorsim::InputError& e) {
      std::printf("%s\n", e.what());
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // truncated inside the first vertex's second float (x nx | y ...): 4 + 3 bytes in
  EXPECT_NE(refusal(full.substr(0, body + 7)).find("b.ply: byte " + std::to_string(body + 4) +
                                                   ": element 'vertex' instance 1 property 'nx': expected 4 more bytes"),
            std::string::npos);
  EXPECT_NE(refusal(full + "x").find("b.ply: byte " + std::to_string(full.size()) +
                                     ": expected the end of the file after the last element, got 1 more bytes"),
            std::string::npos);
  std::string huge_list = "ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                          "property float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n";
  for (int k = 0; k < 3; ++k) put(huge_list, 0.0f, true);
  put(huge_list, std::uint32_t{4000000000u}, true);  // a damaged count: refused before 16 GB are asked for
  EXPECT_NE(refusal(huge_list).find("its count): expected a list of 0 to 1024 items, got a count of 4000000000"),
            std::string::npos);
}

TEST(PlyFile, UnknownExtensionsAreNotGuessed) {
  // assimp sniffs a file whose extension it does not know (its PLY importer claims any "ply" in the first 200
  // bytes); such a file is refused by its name instead.
  try {
    load_mesh(write_file("mesh.xyzq", "# ply\nv 0 0 0\n"));
    ADD_FAILURE() << "an unknown extension was read";
  } catch (const rotorsim::InputError& e) {
    std::printf("%s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("named by its format (.obj, .stl, .ply, ...), got the extension '.xyzq'"),
              std::string::npos);
  }
}
