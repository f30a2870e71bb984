#include "relief/core/large_allocator.hpp"

#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace relief {

namespace {
constexpr std::size_t huge_page = std::size_t{2} << 20;

std::size_t rounded_to_huge_pages(std::size_t bytes) {
  return (bytes + huge_page - 1) / huge_page * huge_page;
}
}  // namespace

void* allocate_large(std::size_t bytes) {
  if (bytes < huge_page) return ::operator new(bytes);
  // Aligned to a huge page so that the kernel can back the block with them from its first byte.
  void* pointer = std::aligned_alloc(huge_page, rounded_to_huge_pages(bytes));
  if (pointer == nullptr) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  (void)madvise(pointer, rounded_to_huge_pages(bytes), MADV_HUGEPAGE);  // a hint: refusal changes nothing
#endif
  return pointer;
}

void deallocate_large(void* pointer, std::size_t bytes) noexcept {
  if (bytes < huge_page) {
    ::operator delete(pointer);
  } else {
    std::free(pointer);
  }
}

}  // namespace relief
