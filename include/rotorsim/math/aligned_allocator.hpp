// A std::allocator that places its arrays on a 64-byte boundary (a cache line, and a multiple of the 32-byte AVX
// vector): the run-time tables read in whole lane vectors (panel/rotor_plane_operator) then never split a vector
// load across two cache lines where their runs start at multiples of 32 bytes. Allocation happens at set-up only.
#pragma once

#include <cstddef>
#include <new>

namespace rotorsim::math {

template <class T, std::size_t Alignment = 64>
struct AlignedAllocator {
  using value_type = T;
  static constexpr std::align_val_t kAlignment{Alignment};
  template <class U>
  struct rebind {
    using other = AlignedAllocator<U, Alignment>;
  };
  AlignedAllocator() noexcept = default;
  template <class U>
  AlignedAllocator(const AlignedAllocator<U, Alignment>&) noexcept {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlignment)); }
  void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, kAlignment); }
  template <class U>
  bool operator==(const AlignedAllocator<U, Alignment>&) const noexcept {
    return true;
  }
};

}  // namespace rotorsim::math
