// Unit tests of the huge-page buffers (Filters/Math/tsHugePages.h): large
// blocks are 2 MiB aligned and, where the kernel offers transparent huge
// pages, backed by them; small blocks are ordinary; LargeVector behaves as a
// std::vector; LargeArena packs many small arrays into few such blocks.
#include "tsHugePages.h"
#include "tsProceduralMeshes.h"
#include "tsTriangleMesh.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <algorithm>
#include <utility>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace
{
bool Aligned(const void* p, std::size_t alignment)
{
  return reinterpret_cast<std::uintptr_t>(p) % alignment == 0;
}

/// "madvise", "always" or "never" (the bracketed word), "" when unknown.
std::string TransparentHugePageMode()
{
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  std::getline(in, line);
  const auto a = line.find('['), b = line.find(']');
  return a != std::string::npos && b != std::string::npos && b > a ? line.substr(a + 1, b - a - 1) : "";
}

/// AnonHugePages (kB) of the mapping of /proc/self/smaps that holds @p p,
/// -1 when not found.
long AnonHugePagesAt(const void* p)
{
  std::ifstream in("/proc/self/smaps");
  const auto address = reinterpret_cast<std::uintptr_t>(p);
  std::string line;
  bool inside = false;
  while (std::getline(in, line))
  {
    std::uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> lo >> dash >> hi && dash == '-')
    {
      inside = lo <= address && address < hi;
      continue;
    }
    if (inside && line.rfind("AnonHugePages:", 0) == 0)
    {
      return std::stol(line.substr(14));
    }
  }
  return -1;
}
} // namespace

TEST(HugePages, LargeBlocksAreAlignedAndWritable)
{
  const std::size_t bytes = tensorscope::HugePageThreshold + 12345;
  auto* p = static_cast<unsigned char*>(tensorscope::AllocateLarge(bytes));
  ASSERT_NE(p, nullptr);
  EXPECT_TRUE(Aligned(p, tensorscope::HugePageSize));
  std::memset(p, 0xab, bytes);
  EXPECT_EQ(p[0], 0xab);
  EXPECT_EQ(p[bytes - 1], 0xab);
  std::free(p);
}

TEST(HugePages, SmallBlocksAreOrdinary)
{
  for (std::size_t bytes : { std::size_t(0), std::size_t(1), std::size_t(4096), tensorscope::HugePageThreshold - 1 })
  {
    auto* p = static_cast<unsigned char*>(tensorscope::AllocateLarge(bytes));
    ASSERT_NE(p, nullptr) << bytes;
    if (bytes > 0)
    {
      p[bytes - 1] = 7;
      EXPECT_EQ(p[bytes - 1], 7);
    }
    std::free(p);
  }
  EXPECT_EQ(tensorscope::AllocateLarge(std::numeric_limits<std::size_t>::max() - 16), nullptr);
  tensorscope::HugePageAllocator<double> a;
  EXPECT_THROW(a.allocate(std::numeric_limits<std::size_t>::max() / 4), std::bad_array_new_length);
}

TEST(HugePages, LargeVectorIsAVector)
{
  tensorscope::LargeVector<double> v(std::size_t(1) << 20, 2.5); // 8 MiB
  EXPECT_TRUE(Aligned(v.data(), tensorscope::HugePageSize));
  for (int i = 0; i < 1000; ++i)
  {
    v.push_back(i);
  }
  ASSERT_EQ(v.size(), (std::size_t(1) << 20) + 1000);
  EXPECT_EQ(v.front(), 2.5);
  EXPECT_EQ(v.back(), 999.0);
  EXPECT_TRUE(Aligned(v.data(), tensorscope::HugePageSize)); // reallocated, still large
  const std::vector<double> copy(v.begin(), v.end());
  EXPECT_TRUE(std::equal(copy.begin(), copy.end(), v.begin()));
  tensorscope::LargeVector<double> w;
  w.swap(v);
  EXPECT_TRUE(v.empty());
  EXPECT_EQ(w.size(), copy.size());
  EXPECT_TRUE(tensorscope::HugePageAllocator<int>() == tensorscope::HugePageAllocator<double>());
}

// The arena: many small arrays in few huge-page chunks, each aligned for
// its type, none overlapping another, all intact until the arena goes.
TEST(HugePages, ArenaHoldsManySmallArrays)
{
  tensorscope::LargeArena arena(std::size_t(8) << 20); // 8 MiB chunks
  EXPECT_EQ(arena.Allocate<double>(0), nullptr);
  EXPECT_EQ(arena.NumberOfChunks(), 0u);
  struct Piece
  {
    const void* Data;
    std::size_t Bytes;
    int Seed;
  };
  std::vector<Piece> pieces;
  std::size_t total = 0;
  for (int i = 0; i < 20000; ++i)
  {
    const std::size_t n = 1 + static_cast<std::size_t>(i % 97) * 7;
    if (i % 3 == 0)
    {
      const std::vector<std::uint8_t> bytes(n, static_cast<std::uint8_t>(i));
      const std::uint8_t* p = arena.Copy(bytes.data(), n);
      pieces.push_back({ p, n, i });
      total += n;
    }
    else
    {
      std::vector<double> values(n);
      for (std::size_t k = 0; k < n; ++k)
      {
        values[k] = i + 0.001 * double(k);
      }
      const double* p = arena.Copy(values.data(), n);
      EXPECT_TRUE(Aligned(p, alignof(double)));
      pieces.push_back({ p, n * sizeof(double), i });
      total += n * sizeof(double);
    }
  }
  // Everything intact after all the allocations (no piece overwrote another).
  for (const Piece& piece : pieces)
  {
    if (piece.Seed % 3 == 0)
    {
      const auto* p = static_cast<const std::uint8_t*>(piece.Data);
      const auto seed = static_cast<std::uint8_t>(piece.Seed);
      ASSERT_TRUE(std::all_of(p, p + piece.Bytes, [&](std::uint8_t b) { return b == seed; })) << piece.Seed;
    }
    else
    {
      const auto* p = static_cast<const double*>(piece.Data);
      for (std::size_t k = 0; k < piece.Bytes / sizeof(double); ++k)
      {
        ASSERT_EQ(p[k], piece.Seed + 0.001 * double(k)) << piece.Seed;
      }
    }
  }
  // Few chunks: the bytes over the chunk size, plus alignment waste.
  const std::size_t chunk = std::size_t(8) << 20;
  EXPECT_GE(arena.NumberOfChunks(), (total + chunk - 1) / chunk);
  EXPECT_LE(arena.NumberOfChunks(), (total + chunk - 1) / chunk + 1);
  // A request over the chunk size gets a chunk of its own, and the current
  // chunk stays in use for the next small one.
  const std::size_t before = arena.NumberOfChunks();
  double* big = arena.Allocate<double>(std::size_t(2) << 20); // 16 MiB
  EXPECT_TRUE(Aligned(big, tensorscope::HugePageSize));
  std::fill_n(big, std::size_t(2) << 20, 1.5);
  EXPECT_EQ(arena.NumberOfChunks(), before + 1);
  arena.Allocate<double>(1);
  EXPECT_EQ(arena.NumberOfChunks(), before + 1);
  // Moving hands the chunks over; Release frees them.
  tensorscope::LargeArena other(std::move(arena));
  EXPECT_EQ(arena.NumberOfChunks(), 0u); // NOLINT(bugprone-use-after-move): moved-from is empty
  EXPECT_EQ(other.NumberOfChunks(), before + 1);
  EXPECT_EQ(big[(std::size_t(2) << 20) - 1], 1.5);
  other.Release();
  EXPECT_EQ(other.NumberOfChunks(), 0u);
  EXPECT_NE(other.Allocate<int>(3), nullptr); // usable again
}

// A mesh's connectivity lives in these buffers: the same mesh as before.
TEST(HugePages, MeshBuffersAreLargeVectors)
{
  tensorscope::TriangleMesh m = tensorscope::MakeSphere(7, 1.0); // 327,680 triangles
  ASSERT_EQ(m.Build(), "");
  EXPECT_EQ(m.EulerCharacteristic(), 2);
  int large = 0;
  auto check = [&](const void* data, std::size_t bytes, const char* name) {
    if (bytes >= tensorscope::HugePageThreshold)
    {
      ++large;
      EXPECT_TRUE(Aligned(data, tensorscope::HugePageSize)) << name;
    }
  };
  check(m.Points.data(), m.Points.size() * sizeof(m.Points[0]), "Points");
  check(m.Triangles.data(), m.Triangles.size() * sizeof(m.Triangles[0]), "Triangles");
  check(m.Neighbour.data(), m.Neighbour.size() * sizeof(m.Neighbour[0]), "Neighbour");
  check(m.EdgeId.data(), m.EdgeId.size() * sizeof(m.EdgeId[0]), "EdgeId");
  check(m.Edges.data(), m.Edges.size() * sizeof(m.Edges[0]), "Edges");
  check(m.FaceNormals.data(), m.FaceNormals.size() * sizeof(m.FaceNormals[0]), "FaceNormals");
  check(m.VertexNormals.data(), m.VertexNormals.size() * sizeof(m.VertexNormals[0]), "VertexNormals");
  EXPECT_GE(large, 1); // FaceNormals: 7.9 MB
}

// Where the kernel has transparent huge pages in madvise or always mode,
// a touched large block is backed by huge pages (the point of all this:
// its first touch costs a fault per 2 MiB instead of per 4 KiB).
TEST(HugePages, BackedByHugePagesWhereTheKernelHasThem)
{
  const std::string mode = TransparentHugePageMode();
  if (mode != "madvise" && mode != "always")
  {
    GTEST_SKIP() << "transparent huge pages are \"" << mode << "\" here";
  }
  if (!tensorscope::HugePagesEnabled())
  {
    GTEST_SKIP() << "TENSORSCOPE_HUGE_PAGES=0";
  }
  const std::size_t bytes = std::size_t(16) << 20;
  auto* p = static_cast<char*>(tensorscope::AllocateLarge(bytes));
  ASSERT_NE(p, nullptr);
  std::memset(p, 1, bytes);
  const long kb = AnonHugePagesAt(p);
  std::free(p);
  ASSERT_GE(kb, 0) << "no mapping in /proc/self/smaps holds the block";
  EXPECT_GE(kb, 2048) << "THP mode \"" << mode << "\" but the touched 16 MiB block has no huge page";
}
