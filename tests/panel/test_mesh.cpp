// Mesh reading through assimp (OBJ, STL, PLY; quads kept) and the panel-building checks: missing,
// unsupported, empty and NaN files; degenerate faces, warped quads, open edges, inward normals.
#include "rotorsim/config/mesh_file.hpp"
#include "rotorsim/core/errors.hpp"
#include "rotorsim/panel/mesh.hpp"
#include "rotorsim/panel/shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

using namespace rotorsim::panel;
using rotorsim::config::load_mesh;
using rotorsim::config::write_obj;
using Eigen::Vector3d;

namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/rotorsim_panel_" + name;
  std::ofstream(path) << text;
  return path;
}

const char* kCubeVertices =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n";
// Outward (counter-clockwise seen from outside) faces of the unit cube.
const char* kCubeFaces[6] = {"f 1 4 3 2\n", "f 5 6 7 8\n", "f 1 2 6 5\n", "f 2 3 7 6\n", "f 3 4 8 7\n", "f 4 1 5 8\n"};

std::string cube_obj(int skip = -1, int flip = -1, bool all_flipped = false) {
  std::string s = kCubeVertices;
  for (int f = 0; f < 6; ++f) {
    if (f == skip) continue;
    std::string line = kCubeFaces[f];
    if (f == flip || all_flipped) {  // reverse the corner order
      int a, b, c, d;
      std::sscanf(line.c_str(), "f %d %d %d %d", &a, &b, &c, &d);
      line = "f " + std::to_string(d) + " " + std::to_string(c) + " " + std::to_string(b) + " " + std::to_string(a) + "\n";
    }
    s += line;
  }
  return s;
}

}  // namespace

TEST(PanelMesh, ObjQuadsAreKeptAsQuadsAndTheCubeIsClosedAndOutward) {
  SurfaceMesh m = load_mesh(write_file("cube.obj", cube_obj()));
  EXPECT_EQ(m.vertices.size(), 8u);
  ASSERT_EQ(m.faces.size(), 6u);
  for (std::size_t f = 0; f < 6; ++f) EXPECT_EQ(m.face_size(f), 4);
  MeshReport rep;
  const auto panels = build_panels(m, &rep);
  EXPECT_EQ(panels.size(), 6u);
  EXPECT_EQ(rep.n_open_edges, 0u);
  EXPECT_EQ(rep.n_faces_reoriented, 0u);
  EXPECT_EQ(rep.n_components_inverted, 0u);
  EXPECT_NEAR(rep.enclosed_volume, 1.0, 1e-14);
  for (const auto& p : panels) EXPECT_GT(p.normal.dot(p.centroid - Vector3d(0.5, 0.5, 0.5)), 0.0);
  for (const auto& line : rep.messages()) std::printf("%s\n", line.c_str());
}

TEST(PanelMesh, StlAndPlyAreRead) {
  const std::string stl = write_file("tri.stl",
                                     "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
                                     "endloop\nendfacet\nfacet normal 0 0 1\nouter loop\nvertex 1 0 0\nvertex 1 1 0\n"
                                     "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n");
  SurfaceMesh a = load_mesh(stl);
  EXPECT_EQ(a.faces.size(), 2u);
  EXPECT_EQ(a.vertices.size(), 4u);  // welded
  const std::string ply = write_file("quads.ply",
                                     "ply\nformat ascii 1.0\nelement vertex 6\nproperty float x\nproperty float y\n"
                                     "property float z\nelement face 2\nproperty list uchar int vertex_indices\n"
                                     "end_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n2 1 0\n4 0 1 2 3\n4 1 4 5 2\n");
  SurfaceMesh b = load_mesh(ply);
  ASSERT_EQ(b.faces.size(), 2u);
  EXPECT_EQ(b.face_size(0), 4);
  EXPECT_EQ(b.face_size(1), 4);
  MeshReport rep;
  build_panels(b, &rep);
  EXPECT_EQ(rep.n_open_edges, 6u);  // an open strip: the checks warn
}

TEST(PanelMesh, TransformScalesRotatesAndTranslates) {
  MeshTransform T;
  T.scale = 2.0;
  T.rotation_rad = {0.0, M_PI, 0.0};  // e.g. ROBIN axes (x aft, z up) to body axes (x forward, z down)
  T.translation_m = {1.0, 2.0, 3.0};
  const Vector3d p = T.apply({1.0, 0.5, 0.25});
  EXPECT_NEAR(p.x(), 1.0 - 2.0, 1e-14);
  EXPECT_NEAR(p.y(), 2.0 + 1.0, 1e-14);
  EXPECT_NEAR(p.z(), 3.0 - 0.5, 1e-14);
  SurfaceMesh m = load_mesh(write_file("cube_t.obj", cube_obj()), T);
  MeshReport rep;
  build_panels(m, &rep);
  EXPECT_NEAR(rep.enclosed_volume, 8.0, 1e-12);
  EXPECT_EQ(rep.n_components_inverted, 0u);  // a proper rotation keeps the orientation
}

TEST(PanelMesh, BadFilesAreLocatedInputErrors) {
  const auto expect_error = [](const std::string& path, const std::string& fragment) {
    try {
      load_mesh(path);
      ADD_FAILURE() << "no error for " << path;
    } catch (const rotorsim::InputError& e) {
      const std::string msg = e.what();
      std::printf("%s\n", msg.c_str());
      EXPECT_NE(msg.find(path), std::string::npos);
      EXPECT_NE(msg.find(fragment), std::string::npos) << msg;
    }
  };
  expect_error(testing::TempDir() + "/rotorsim_panel_missing.obj", "not found");
  expect_error(write_file("junk.xyzq", "this is not a mesh\n"), "assimp can read");
  expect_error(write_file("empty.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "no faces");
  expect_error(write_file("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"), "finite");
  // Found by tests/fuzz (regress_ply_*): assimp 5.2.5 read a PLY header without `end_header` forever,
  // under either name (it sniffs the `ply` magic too). The reader now refuses it at once.
  expect_error(write_file("no_end.ply", "ply\nformat ascii 1.0\ncomment x\nv 0 0 0\n"), "'end_header'");
  expect_error(write_file("no_end_binary.ply", "ply\nformat binary_little_endian 1.0\n"), "'end_header'");
  expect_error(write_file("no_end_ply.obj", "ply\nformat ascii 1.0\n"), "'end_header'");
}

TEST(PanelMesh, DegenerateFacesAreDroppedAndCounted) {
  // A zero-area (collinear) triangle and a quad with a repeated corner (kept as a triangle).
  std::string s = cube_obj();
  s += "v 2 0 0\nv 3 0 0\nv 4 0 0\nf 9 10 11\n";
  SurfaceMesh m = load_mesh(write_file("degenerate.obj", s));
  MeshReport rep;
  const auto panels = build_panels(m, &rep);
  EXPECT_EQ(panels.size(), 6u);
  EXPECT_EQ(rep.n_degenerate_dropped, 1u);
  SurfaceMesh q;
  q.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  q.faces = {{0, 1, 1, 2}};
  const auto tp = build_panels(q, &rep);
  ASSERT_EQ(tp.size(), 1u);
  EXPECT_EQ(tp[0].n_vertices, 3);
  EXPECT_EQ(rep.n_degenerate_dropped, 0u);
}

TEST(PanelMesh, WarpedQuadsAreReportedAndSplitOverTheThreshold) {
  SurfaceMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.2}, {0, 1, 0}, {3, 0, 0}, {4, 0, 0}, {4, 1, 0.001}, {3, 1, 0}};
  m.faces = {{0, 1, 2, 3}, {4, 5, 6, 7}};
  MeshReport rep;
  const auto panels = build_panels(m, &rep);
  std::printf("warp: max %.4f, split %zu\n", rep.max_warp, rep.n_warped_split);
  EXPECT_NEAR(rep.max_warp, 0.05 / std::sqrt(2.0 + 0.04), 2e-3);
  EXPECT_EQ(rep.n_warped_split, 1u);
  EXPECT_EQ(panels.size(), 3u);  // the second quad's warp (~0.0003) keeps it whole
}

TEST(PanelMesh, OpenEdgesAndInconsistentOrInwardNormalsAreFoundAndFixed) {
  {
    SurfaceMesh m = load_mesh(write_file("open.obj", cube_obj(2)));
    MeshReport rep;
    build_panels(m, &rep);
    EXPECT_EQ(rep.n_open_edges, 4u);
  }
  {
    SurfaceMesh m = load_mesh(write_file("oneflip.obj", cube_obj(-1, 3)));
    MeshReport rep;
    const auto panels = build_panels(m, &rep);
    EXPECT_EQ(rep.n_faces_reoriented, 1u);
    for (const auto& p : panels) EXPECT_GT(p.normal.dot(p.centroid - Vector3d(0.5, 0.5, 0.5)), 0.0);
  }
  {
    SurfaceMesh m = load_mesh(write_file("inward.obj", cube_obj(-1, -1, true)));
    MeshReport rep;
    const auto panels = build_panels(m, &rep);
    EXPECT_EQ(rep.n_components_inverted, 1u);
    EXPECT_NEAR(rep.enclosed_volume, 1.0, 1e-14);
    for (const auto& p : panels) EXPECT_GT(p.normal.dot(p.centroid - Vector3d(0.5, 0.5, 0.5)), 0.0);
    for (const auto& line : rep.messages()) std::printf("%s\n", line.c_str());
  }
}

TEST(PanelMesh, AnalyticShapesAreClosedAndOutward) {
  for (SurfaceMesh m : {make_cube_sphere(6, 1.0), make_ellipsoid(12, 16, 1.0, 0.25, 0.25)}) {
    MeshReport rep;
    build_panels(m, &rep);
    EXPECT_EQ(rep.n_open_edges, 0u);
    EXPECT_EQ(rep.n_faces_reoriented + rep.n_components_inverted, 0u);
    EXPECT_GT(rep.enclosed_volume, 0.0);
  }
}

TEST(PanelMesh, ObjRoundTrip) {
  SurfaceMesh m = make_ellipsoid(6, 8, 1.0, 0.5, 0.5);
  const std::string path = testing::TempDir() + "/rotorsim_panel_roundtrip.obj";
  write_obj(m, path, {"round trip"});
  SurfaceMesh r = load_mesh(path);
  EXPECT_EQ(r.faces.size(), m.faces.size());
  EXPECT_EQ(r.vertices.size(), m.vertices.size());
}
