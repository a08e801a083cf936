#include "framework/band_structure_cache.h"

#include <vector>

#include "gtest/gtest.h"

namespace mpteb {
namespace sparse_lm {
namespace {

void Put(BandStructureCache* cache, int capacity, std::vector<int> sizes,
         int bandwidth) {
  BandStructure* s = cache->Store(capacity);
  ASSERT_NE(s, nullptr);
  s->sizes = std::move(sizes);
  s->bandwidth = bandwidth;
}

auto Any = [](const BandStructure&) { return true; };

TEST(BandStructureCache, FindsByKeyAndMatchAndDropsTheLeastRecentlyUsed) {
  BandStructureCache cache;
  Put(&cache, 2, {3, 3}, 1);
  Put(&cache, 2, {3, 1}, 2);
  ASSERT_NE(cache.Find({3, 3}, Any), nullptr);  // now the most recent
  EXPECT_EQ(cache.Find({3, 3}, Any)->bandwidth, 1);
  // The match decides among entries of the same key.
  EXPECT_EQ(cache.Find({3, 3},
                       [](const BandStructure& s) { return s.bandwidth == 7; }),
            nullptr);
  Put(&cache, 2, {1}, 3);  // drops {3, 1}, the least recently used
  EXPECT_EQ(cache.size(), 2u);
  EXPECT_EQ(cache.Find({3, 1}, Any), nullptr);
  EXPECT_NE(cache.Find({3, 3}, Any), nullptr);
  EXPECT_NE(cache.Find({1}, Any), nullptr);
  // A smaller capacity drops the oldest; zero keeps nothing.
  Put(&cache, 1, {2}, 4);
  EXPECT_EQ(cache.size(), 1u);
  EXPECT_NE(cache.Find({2}, Any), nullptr);
  EXPECT_EQ(cache.Store(0), nullptr);
  EXPECT_EQ(cache.size(), 0u);
  EXPECT_EQ(cache.Find({2}, Any), nullptr);
}

TEST(FindPair, FindsBlocksOfBandedAndSparseColumns) {
  // Column 0: (0,0); column 1: (0,1), (1,1); column 2: (0,2), (2,2) (not
  // consecutive: searched).
  std::vector<Pair> pairs(5);
  const int rows[] = {0, 0, 1, 0, 2};
  for (int i = 0; i < 5; ++i) pairs[i].row_block = rows[i];
  const std::vector<int> column_begin = {0, 1, 3, 5};
  EXPECT_EQ(FindPair(pairs, column_begin, 0, 0), 0);
  EXPECT_EQ(FindPair(pairs, column_begin, 0, 1), 1);
  EXPECT_EQ(FindPair(pairs, column_begin, 1, 1), 2);
  EXPECT_EQ(FindPair(pairs, column_begin, 0, 2), 3);
  EXPECT_EQ(FindPair(pairs, column_begin, 1, 2), -1);
  EXPECT_EQ(FindPair(pairs, column_begin, 2, 2), 4);
}

}  // namespace
}  // namespace sparse_lm
}  // namespace mpteb
