/**
 * @file tsHugePages.h
 * @brief Large buffers backed by transparent huge pages: an allocation of
 * at least HugePageThreshold bytes is aligned to 2 MiB and advised
 * MADV_HUGEPAGE, so that the kernel backs it with 2 MiB pages instead of
 * 4 KiB ones. VTK-free C++17, header-only.
 *
 * Why: the first touch of fresh memory costs one page fault per 4 KiB
 * page. On Linux with transparent huge pages in "madvise" mode (the default
 * of many distributions, and of this project's test machine) a 400 MB
 * buffer costs 1.1 s of page faults with 4 KiB pages and 0.05 s with huge
 * pages; for the meshes and surfaces of the benchmarks that is most of the
 * difference between a fresh run and a repeated one (README, Performance).
 * Where the kernel has no transparent huge pages, or they are "never",
 * the advice is ignored and the buffer is an ordinary one.
 *
 * Memory from AllocateLarge() is released with std::free(), so it can also
 * be handed to a VTK array with VTK_DATA_ARRAY_FREE (tsVTKHugePages.h).
 * Setting the environment variable TENSORSCOPE_HUGE_PAGES=0 turns the
 * advice off (for comparisons); the alignment stays.
 */
#ifndef tsHugePages_h
#define tsHugePages_h

#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace tensorscope
{

/// The transparent huge page size of x86-64 and most aarch64 kernels.
constexpr std::size_t HugePageSize = std::size_t(2) << 20;
/// Allocations below this many bytes are plain std::malloc().
constexpr std::size_t HugePageThreshold = std::size_t(4) << 20;

/// False when TENSORSCOPE_HUGE_PAGES=0 is set (read once).
inline bool HugePagesEnabled()
{
  static const bool enabled = [] {
    const char* v = std::getenv("TENSORSCOPE_HUGE_PAGES");
    return !(v && std::strcmp(v, "0") == 0);
  }();
  return enabled;
}

/// @p bytes of uninitialised memory (nullptr when out of memory), released
/// with std::free(). At least HugePageThreshold bytes: 2 MiB aligned, size
/// rounded up to whole huge pages, advised MADV_HUGEPAGE before any page is
/// touched.
inline void* AllocateLarge(std::size_t bytes)
{
  if (bytes < HugePageThreshold)
  {
    return std::malloc(bytes > 0 ? bytes : 1);
  }
  if (bytes > std::numeric_limits<std::size_t>::max() - HugePageSize)
  {
    return nullptr;
  }
  const std::size_t rounded = (bytes + HugePageSize - 1) / HugePageSize * HugePageSize;
  void* p = std::aligned_alloc(HugePageSize, rounded);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (p && HugePagesEnabled())
  {
    // Only advice: failure (no THP in this kernel) leaves ordinary pages.
    (void)madvise(p, rounded, MADV_HUGEPAGE);
  }
#endif
  return p;
}

/// A std::allocator replacement whose large blocks come from AllocateLarge().
template <class T>
struct HugePageAllocator
{
  using value_type = T;

  HugePageAllocator() noexcept = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept
  {
  }

  T* allocate(std::size_t n)
  {
    if (n > std::numeric_limits<std::size_t>::max() / sizeof(T))
    {
      throw std::bad_array_new_length();
    }
    void* p = AllocateLarge(n * sizeof(T));
    if (!p)
    {
      throw std::bad_alloc();
    }
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t) noexcept { std::free(p); }

  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept
  {
    return true;
  }
  template <class U>
  bool operator!=(const HugePageAllocator<U>&) const noexcept
  {
    return false;
  }
};

/// A std::vector whose storage, when large, is backed by huge pages.
template <class T>
using LargeVector = std::vector<T, HugePageAllocator<T>>;

} // namespace tensorscope

#endif
