#ifndef MPTEB_FRAMEWORK_BAND_STRUCTURE_CACHE_H_
#define MPTEB_FRAMEWORK_BAND_STRUCTURE_CACHE_H_

// The block pattern of J^T J in SolveSparseLm (sparse_lm.h) and the cache of
// banded orderings and patterns it keeps per thread, so that a solve whose
// blocks and block adjacency are an earlier one's skips the ordering and
// the pattern.

#include <algorithm>
#include <cstddef>
#include <vector>

namespace mpteb {
namespace sparse_lm {

// One J_a^T J_b block of the upper triangle: row block a <= column block b.
struct Pair {
  int row_block = 0;
  int col_block = 0;
  // Index into the matrix' values of the pair's first row, per column.
  int slots_begin = 0;
};

// The index in `pairs` of the upper-triangle block (row, col), row <= col,
// of a pattern whose column b's pairs are pairs[column_begin[b] ..
// column_begin[b + 1]), rows ascending, the diagonal last; -1 if the
// pattern has no such block.
inline int FindPair(const std::vector<Pair>& pairs,
                    const std::vector<int>& column_begin, int row, int col) {
  const int begin = column_begin[col];
  const int end = column_begin[col + 1];
  if (row == col) return end - 1;
  // A column whose rows are consecutive blocks (every column of a band
  // numbered along it) is indexed directly.
  const int top = pairs[begin].row_block;
  if (end - begin == col - top + 1) {
    return row >= top ? begin + (row - top) : -1;
  }
  int lo = begin;
  int hi = end - 1;  // the diagonal is not searched
  while (lo < hi) {
    const int mid = (lo + hi) / 2;
    if (pairs[mid].row_block < row) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  return lo < end - 1 && pairs[lo].row_block == row ? lo : -1;
}

// A banded ordering and pattern that OrderBlocks() and BuildPattern()
// found, kept for later solves whose blocks and block adjacency are the
// same (SolveSparseLm's UseCachedBand).
struct BandStructure {
  std::vector<int> sizes;      // the blocks' sizes, the lookup key
  std::vector<int> order;      // block order (reverse Cuthill-McKee)
  std::vector<int> new_index;  // position of each block in `order`
  std::vector<Pair> pairs;
  std::vector<int> column_begin;
  std::vector<int> slots;
  int bandwidth = 0;
  int off_diagonal_pairs = 0;
};

// The least recently used structures are dropped first.
class BandStructureCache {
 public:
  // The most recently used entry with these sizes that `match` accepts,
  // made the most recently used; nullptr when none does.  `match` is asked
  // in order of use, most recent first.
  template <typename Match>
  const BandStructure* Find(const std::vector<int>& sizes, Match&& match) {
    for (size_t i = 0; i < entries_.size(); ++i) {
      if (entries_[i].sizes != sizes || !match(entries_[i])) continue;
      std::rotate(entries_.begin(), entries_.begin() + i,
                  entries_.begin() + i + 1);
      return &entries_.front();
    }
    return nullptr;
  }

  // A slot to fill with a new structure, made the most recently used: a
  // new one while fewer than `capacity` are kept, else the least recently
  // used one (its arrays' capacity reused).  Entries beyond `capacity` are
  // dropped first; nullptr when capacity is 0.
  BandStructure* Store(int capacity) {
    const size_t n = static_cast<size_t>(std::max(capacity, 0));
    if (entries_.size() > n) entries_.resize(n);
    if (n == 0) return nullptr;
    if (entries_.size() < n) entries_.emplace_back();
    std::rotate(entries_.begin(), entries_.end() - 1, entries_.end());
    return &entries_.front();
  }

  size_t size() const { return entries_.size(); }

 private:
  std::vector<BandStructure> entries_;  // most recently used first
};

}  // namespace sparse_lm
}  // namespace mpteb

#endif  // MPTEB_FRAMEWORK_BAND_STRUCTURE_CACHE_H_
