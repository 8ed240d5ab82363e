// Loads and stores of GCC vector types (vector_size 16 or 32 bytes of doubles; the loads also of floats) from and to
// plain arrays: by memcpy, so no alignment is assumed and the compiler emits one unaligned vector move. Shared by the
// hot kernels that work on lanes of elements or stations (aero/lb_batch.cpp, panel/rotor_plane_operator.cpp,
// rotor/element_kinematics.cpp, rotor/rotor_step.cpp). always_inline: a 32-byte instance must be compiled inside its
// caller's target("avx2") function, never as a stand-alone function of the SSE2 build (where its vector argument
// would change the ABI).
#pragma once

#include <cstring>

// The 32-byte instances never cross a call (always_inline), so GCC's note on the ABI of AVX vector arguments and
// returns in an SSE2 build does not apply to them.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace rotorsim::math {

template <class V, class T>
__attribute__((always_inline)) inline V load_lanes(const T* p) {  // T: the lanes' element type (double or float)
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

template <class V>
__attribute__((always_inline)) inline void store_lanes(double* p, V v) {
  std::memcpy(p, &v, sizeof v);
}

}  // namespace rotorsim::math

#pragma GCC diagnostic pop
