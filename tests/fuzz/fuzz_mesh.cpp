// Fuzz target: the fuselage mesh reader (config::load_mesh: config::parse_ply for PLY, assimp for OBJ and STL).
// The first byte picks the format by file extension (OBJ, STL, PLY; a `ply` magic line is PLY whatever the
// name), the rest is the file. A mesh
// that loads has finite vertices and faces that index them; anything else is refused with InputError.
// assimp itself is the system library, not instrumented: its own reads are checked only where they
// reach an intercepted call (memcpy, malloc, ...), and its code adds no coverage feedback.
#include "fuzz_support.hpp"

#include "rotorsim/config/mesh_file.hpp"
#include "rotorsim/core/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using rotorsim::fuzz::check;
  static const rotorsim::fuzz::ScratchDir dir;
  if (size < 1) return 0;
  static const char* const kNames[] = {"mesh.obj", "mesh.stl", "mesh.ply"};
  const std::string path = dir.write(kNames[data[0] % 3], data + 1, size - 1);
  try {
    int split = 0;
    const auto mesh = rotorsim::config::load_mesh(path, {}, &split);
    check(!mesh.faces.empty(), "a loaded mesh has faces");
    const int n = static_cast<int>(mesh.vertices.size());
    for (const auto& v : mesh.vertices) check(v.allFinite(), "finite vertices");
    for (const auto& q : mesh.faces) {
      for (int k = 0; k < 3; ++k) check(q[k] >= 0 && q[k] < n, "triangle corners index the vertices");
      check(q[3] >= -1 && q[3] < n, "a fourth corner indexes the vertices or is -1");
    }
    check(split >= 0, "split count");
  } catch (const rotorsim::InputError&) {
  }
  return 0;
}
