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
 * be handed to a VTK array with VTK_DATA_ARRAY_FREE (tsLargeArrays.h).
 * Setting the environment variable TENSORSCOPE_HUGE_PAGES=0 turns the
 * advice off (for comparisons); the alignment stays.
 */
#ifndef tsHugePages_h
#define tsHugePages_h

#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <cstdint>
#include <limits>
#include <new>
#include <type_traits>
#include <utility>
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

/**
 * HugePageAllocator whose value construction default-initializes: resize()
 * leaves trivial elements unwritten (no serial zero fill of memory that a
 * parallel pass writes next, which is also its first touch).
 */
template <class T>
struct UninitializedHugePageAllocator : HugePageAllocator<T>
{
  template <class U>
  struct rebind
  {
    using other = UninitializedHugePageAllocator<U>;
  };
  UninitializedHugePageAllocator() noexcept = default;
  template <class U>
  UninitializedHugePageAllocator(const UninitializedHugePageAllocator<U>&) noexcept
  {
  }
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible<U>::value)
  {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args)
  {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

/// A LargeVector whose resize() does not zero its (trivial) elements.
template <class T>
using UninitializedLargeVector = std::vector<T, UninitializedHugePageAllocator<T>>;

/**
 * A bump allocator over huge-page chunks, for many small arrays that live
 * and die together (the pieces of a surface collected per block of cells):
 * each small array would otherwise be its own heap block, below the
 * huge-page threshold and, once glibc's mmap threshold is passed, fresh
 * 4 KiB pages of its own. Allocate() returns uninitialised, suitably aligned
 * storage for trivially copyable values that stays valid until the arena is
 * destroyed or Release()d; a request larger than a chunk gets a chunk of its
 * own. Not thread-safe: one arena per thread.
 */
class LargeArena
{
public:
  explicit LargeArena(std::size_t chunkBytes = std::size_t(16) << 20)
    : ChunkBytes(chunkBytes > 0 ? chunkBytes : 1)
  {
  }
  LargeArena(const LargeArena&) = delete;
  LargeArena& operator=(const LargeArena&) = delete;
  LargeArena(LargeArena&& o) noexcept { *this = std::move(o); }
  LargeArena& operator=(LargeArena&& o) noexcept
  {
    if (this != &o)
    {
      this->Release();
      this->Chunks.swap(o.Chunks);
      this->ChunkBytes = o.ChunkBytes;
      this->Next = o.Next;
      this->Left = o.Left;
      o.Next = nullptr;
      o.Left = 0;
    }
    return *this;
  }
  ~LargeArena() { this->Release(); }

  /// Storage for @p n values of T (nullptr for n = 0); throws std::bad_alloc.
  template <class T>
  T* Allocate(std::size_t n)
  {
    static_assert(alignof(T) <= alignof(std::max_align_t), "over-aligned type");
    if (n == 0)
    {
      return nullptr;
    }
    if (n > std::numeric_limits<std::size_t>::max() / sizeof(T) - alignof(T))
    {
      throw std::bad_array_new_length();
    }
    const std::size_t bytes = n * sizeof(T);
    const std::size_t pad =
      (alignof(T) - reinterpret_cast<std::uintptr_t>(this->Next) % alignof(T)) % alignof(T);
    if (this->Next == nullptr || pad + bytes > this->Left)
    {
      const std::size_t size = bytes > this->ChunkBytes ? bytes : this->ChunkBytes;
      void* chunk = AllocateLarge(size);
      if (!chunk)
      {
        throw std::bad_alloc();
      }
      this->Chunks.push_back(chunk);
      if (bytes >= this->ChunkBytes)
      {
        // A chunk of its own; the current chunk's space stays available.
        return static_cast<T*>(chunk);
      }
      this->Next = static_cast<unsigned char*>(chunk);
      this->Left = size;
      return this->Allocate<T>(n);
    }
    T* p = reinterpret_cast<T*>(this->Next + pad);
    this->Next += pad + bytes;
    this->Left -= pad + bytes;
    return p;
  }

  /// A copy of [first, first + n) in the arena.
  template <class T>
  T* Copy(const T* first, std::size_t n)
  {
    T* p = this->Allocate<T>(n);
    if (n > 0)
    {
      std::memcpy(static_cast<void*>(p), first, n * sizeof(T));
    }
    return p;
  }

  /// Frees every chunk: all storage handed out becomes invalid.
  void Release() noexcept
  {
    for (void* c : this->Chunks)
    {
      std::free(c);
    }
    this->Chunks.clear();
    this->Next = nullptr;
    this->Left = 0;
  }

  /// Number of chunks held (for tests).
  std::size_t NumberOfChunks() const { return this->Chunks.size(); }

private:
  std::vector<void*> Chunks;
  std::size_t ChunkBytes = std::size_t(16) << 20;
  unsigned char* Next = nullptr;
  std::size_t Left = 0;
};

} // namespace tensorscope

#endif
