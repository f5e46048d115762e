// The allocation counter of controllers/conformance/allocation_counter.cc, the one every
// allocation-counting test links: it must see every form of global operator new, or a test
// that counts zero allocations proves nothing. Over-aligned types (Eigen's, or alignas(64))
// use the std::align_val_t overloads, which libstdc++'s default does not route through the
// plain operator new: a counter without them misses those allocations.
#include <gtest/gtest.h>

#include <cstdint>
#include <new>
#include <vector>

#include "controllers/conformance/conformance.h"

namespace eodbench {
namespace {

struct alignas(64) CacheLine {
  double values[8];
};
static_assert(alignof(CacheLine) > __STDCPP_DEFAULT_NEW_ALIGNMENT__,
              "the aligned overloads are used only above the default alignment");

// Where each pointer goes, so that the compiler cannot elide a new/delete pair.
void* volatile g_sink = nullptr;

bool AlignedTo64(const void* p) { return reinterpret_cast<std::uintptr_t>(p) % 64 == 0; }

TEST(AllocationCounter, CountsOneVectorAllocation) {
  const long long before = HeapAllocations();
  std::vector<double> v(100);
  g_sink = v.data();
  EXPECT_EQ(HeapAllocations() - before, 1);
}

TEST(AllocationCounter, CountsPlainAndArrayNew) {
  const long long before = HeapAllocations();
  int* one = new int(7);
  g_sink = one;
  int* many = new int[5];
  g_sink = many;
  EXPECT_EQ(HeapAllocations() - before, 2);
  delete one;
  delete[] many;
  EXPECT_EQ(HeapAllocations() - before, 2) << "a delete is not an allocation";
}

TEST(AllocationCounter, CountsAnOverAlignedNewAndAlignsIt) {
  const long long before = HeapAllocations();
  CacheLine* one = new CacheLine{};
  g_sink = one;
  EXPECT_EQ(HeapAllocations() - before, 1);
  EXPECT_TRUE(AlignedTo64(one));
  delete one;
}

TEST(AllocationCounter, CountsAnOverAlignedArrayNewAndAlignsIt) {
  const long long before = HeapAllocations();
  CacheLine* many = new CacheLine[3];
  g_sink = many;
  EXPECT_EQ(HeapAllocations() - before, 1);
  EXPECT_TRUE(AlignedTo64(many));
  delete[] many;
}

TEST(AllocationCounter, CountsAVectorOfOverAlignedElements) {
  const long long before = HeapAllocations();
  std::vector<CacheLine> v(4);
  g_sink = v.data();
  EXPECT_EQ(HeapAllocations() - before, 1);
  EXPECT_TRUE(AlignedTo64(v.data()));
}

TEST(AllocationCounter, CountsNothrowNewPlainAndAligned) {
  const long long before = HeapAllocations();
  int* plain = new (std::nothrow) int(3);
  g_sink = plain;
  int* array = new (std::nothrow) int[4];
  g_sink = array;
  CacheLine* aligned = new (std::nothrow) CacheLine{};
  g_sink = aligned;
  CacheLine* aligned_array = new (std::nothrow) CacheLine[2];
  g_sink = aligned_array;
  EXPECT_EQ(HeapAllocations() - before, 4);
  EXPECT_TRUE(AlignedTo64(aligned));
  EXPECT_TRUE(AlignedTo64(aligned_array));
  delete plain;
  delete[] array;
  delete aligned;
  delete[] aligned_array;
}

}  // namespace
}  // namespace eodbench
