// The counting allocators behind alloc_counter.hpp. Replacing malloc, not operator new:
// Eigen allocates with std::malloc, and libstdc++'s operator new goes through malloc, so
// one counter sees both. glibc lets the executable interpose malloc and exports its own
// as __libc_*; free stays glibc's.
#include "tests/support/alloc_counter.hpp"

#include <atomic>
#include <cerrno>
#include <cstddef>

namespace {
// Process-wide by necessity: malloc has no context to carry a counter in.
std::atomic<long> g_allocations{0};

void count() noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

long tweezers::test::allocation_count() noexcept {
  return g_allocations.load(std::memory_order_relaxed);
}

#if defined(__SANITIZE_ADDRESS__)
// Under AddressSanitizer malloc is ASan's: memory from an interposed __libc_malloc would be
// freed by ASan's free. ASan reports every allocation to a hook instead (declared here:
// GCC ships no sanitizer/allocator_interface.h; libasan exports it).
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*,
                                                                             std::size_t),
                                                         void (*free_hook)(const volatile void*));
namespace {
void count_allocation(const volatile void*, std::size_t) {
  count();
}
void ignore_free(const volatile void*) {}  // ASan refuses to install a null hook
[[maybe_unused]] const int g_hooks_installed =
    __sanitizer_install_malloc_and_free_hooks(count_allocation, ignore_free);
}  // namespace
#else
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);

void* malloc(std::size_t size) {
  count();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  count();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  count();
  return __libc_realloc(p, size);
}
// Aligned operator new (over-aligned types) goes through aligned_alloc.
void* memalign(std::size_t alignment, std::size_t size) {
  count();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  count();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  if (alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0) return EINVAL;
  count();
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
}
#endif
