#pragma once

#include <cstddef>
#include <new>

namespace relief {

// Memory of large blocks (2 MiB and more) in transparent huge pages where the kernel offers them
// (Linux madvise mode, the Debian default). A first touch of every 4 KiB page costs a fault: on the
// virtual machines we build on a fresh 64 MiB height map took ~150 ms in faults alone, with huge
// pages ~5 ms. Smaller blocks come from operator new as usual.
void* allocate_large(std::size_t bytes);
void deallocate_large(void* pointer, std::size_t bytes) noexcept;

// The allocator of containers that may grow large (Grid's samples).
template <class T>
struct LargeAllocator {
  using value_type = T;
  LargeAllocator() = default;
  template <class U>
  LargeAllocator(const LargeAllocator<U>&) noexcept {}  // NOLINT: converting, as allocators are
  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(allocate_large(n * sizeof(T)));
  }
  void deallocate(T* pointer, std::size_t n) noexcept { deallocate_large(pointer, n * sizeof(T)); }
  template <class U>
  bool operator==(const LargeAllocator<U>&) const noexcept {
    return true;
  }
};

}  // namespace relief
