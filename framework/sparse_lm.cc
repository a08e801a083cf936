#include "framework/sparse_lm.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <typeinfo>
#include <utility>
#include <vector>

#include "Eigen/SparseCholesky"
#include "Eigen/SparseCore"
#include "ceres/cost_function.h"
#include "ceres/loss_function.h"
#include "framework/band_cholesky.h"
#include "framework/band_structure_cache.h"
#include "glog/logging.h"

namespace mpteb {
namespace {

// Ceres' defaults (Solver::Options), so a solve here behaves as
// ceres::Solve with LEVENBERG_MARQUARDT would.
constexpr double kMinDiagonal = 1e-6;
constexpr double kMaxDiagonal = 1e32;
constexpr double kMaxRadius = 1e16;
constexpr double kMinRadius = 1e-32;
constexpr double kMinRelativeDecrease = 1e-3;
constexpr int kMaxConsecutiveInvalidSteps = 5;
// Largest ambient size of a free vertex: fixed-size scratch in
// MoveToCandidate / MaxProjectedGradient and the Jacobian scratch stride.
constexpr int kMaxAmbient = 16;

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using sparse_lm::BandStructure;
using sparse_lm::BandStructureCache;
using sparse_lm::FindPair;
using sparse_lm::Pair;

// A free (not fixed) vertex: its coordinates in the tangent space.
struct Block {
  VertexBase* vertex = nullptr;
  int offset = 0;
  int tangent = 0;
  int ambient = 0;
  // Offset in plus_jacobians_ of the block's ambient x tangent PlusJacobian
  // (row-major, at the current point); none for an identity_manifold, unused
  // when plus_identity.
  int plus_offset = 0;
  bool plus_identity = true;
  // No manifold, or an IdentityPlusJacobianManifold: plus_identity always.
  bool identity_manifold = true;
};

// One enabled edge as the solver sees it; its vertices' parameter pointers,
// block indices (-1: fixed) and sizes are in the solver's flat arrays from
// first_vertex on, and the upper-triangle pairs (k, l) of its free vertices,
// in the order the accumulation loop visits them, from first_pair on.
struct Term {
  const EdgeBase* edge = nullptr;
  std::unique_ptr<ceres::LossFunction> loss;
  int num_residuals = 0;
  int first_weight = 0;  // sqrt(w_i * scale) in sqrt_weights_
  int first_vertex = 0;
  int num_vertices = 0;
  // The blocks of its free vertices, in vertex order, in free_blocks_.
  int first_free = 0;
  int num_free = 0;
  int first_pair = 0;
};

// Whether a vertex's manifold is none or an IdentityPlusJacobianManifold.
// The answer depends on the manifold's dynamic type alone, so there is one
// dynamic_cast per type met (a band alternates two), not per vertex.
class IdentityManifoldTest {
 public:
  bool operator()(const ceres::Manifold* manifold) {
    if (manifold == nullptr) return true;
    const std::type_info* type = &typeid(*manifold);
    for (int i = 0; i < num_types_; ++i) {
      if (types_[i] == type) return identity_[i];
    }
    const bool identity =
        dynamic_cast<const IdentityPlusJacobianManifold*>(manifold) != nullptr;
    if (num_types_ < kTypes) {
      types_[num_types_] = type;
      identity_[num_types_++] = identity;
    }
    return identity;
  }

 private:
  static constexpr int kTypes = 4;
  const std::type_info* types_[kTypes] = {};
  bool identity_[kTypes] = {};
  int num_types_ = 0;
};

// Sorts a short list of ints in place (adjacency lists of a few entries,
// where std::sort's set-up costs more than the sort).
inline void SortShort(int* begin, int* end) {
  for (int* i = begin + 1; i < end; ++i) {
    const int moving = *i;
    int* j = i;
    for (; j > begin && *(j - 1) > moving; --j) *j = *(j - 1);
    *j = moving;
  }
}

// values[slots[c] + r] += sum_i jk(i, r) jl(i, c) for an off-diagonal block
// of fixed sizes (row-major m x ta and m x tb Jacobians).
template <int M, int TA, int TB>
inline void AddBlockProduct(const double* jk, const double* jl,
                            const int* slots, double* values) {
  for (int c = 0; c < TB; ++c) {
    double* column = values + slots[c];
    for (int r = 0; r < TA; ++r) {
      double sum = 0.0;
      for (int i = 0; i < M; ++i) sum += jk[i * TA + r] * jl[i * TB + c];
      column[r] += sum;
    }
  }
}

// The upper triangle of a diagonal block: rows r <= c.
template <int M, int T>
inline void AddDiagonalBlockProduct(const double* j, const int* slots,
                                    double* values) {
  for (int c = 0; c < T; ++c) {
    double* column = values + slots[c];
    for (int r = 0; r <= c; ++r) {
      double sum = 0.0;
      for (int i = 0; i < M; ++i) sum += j[i * T + r] * j[i * T + c];
      column[r] += sum;
    }
  }
}

// Copies n doubles; the usual block sizes (dT 1, pose 3) without a call to
// memcpy (a solve copies every block several times per iteration).
inline void CopySmall(const double* from, int n, double* to) {
  switch (n) {
    case 1:
      to[0] = from[0];
      return;
    case 3:
      to[0] = from[0];
      to[1] = from[1];
      to[2] = from[2];
      return;
    default:
      std::copy(from, from + n, to);
  }
}

// Cost and count of the terms of one edge type (by Name() pointer).
struct TypeCost {
  const char* name;
  EdgeTypeCost cost;
};

// One solve's state.  SolveSparseLm keeps one per thread and reuses it, so
// that its arrays keep their capacity from solve to solve (a TEB planning
// call makes one solve per outer iteration, all of about the same size):
// once warm, a solve allocates nothing but the result.  Solve() resets
// everything it reads.
class SparseLmSolver {
 public:
  OptimizerResult Solve(const OptimizerOptions& options, Graph* graph,
                        const EdgeConfig* config);

 private:
  void Reset();
  void BuildTerms();
  // True if the blocks and the terms on two or more free blocks that
  // BuildTerms() found have the structure of the previous solve on this
  // thread (the same structure_key_), whose ordering and pattern are then
  // still valid; stores the new key if not.  Sets size_key_.
  bool SameStructureAsBefore();
  // Renumbers the blocks in reverse Cuthill-McKee order.
  void OrderBlocks();
  // Renumbers the blocks in the order OrderBlocks() found last.
  void ApplyOrder();
  void BuildPattern();
  // Term::first_pair and term_pairs_: each term's pairs in the pattern
  // BuildPattern() built last.
  void FindTermPairs();
  // The same for terms whose key matched the last FindTermPairs() call's.
  void AssignTermPairs();
  void AssignSingleBlockPairs();
  // band_, work_, values_ and diagonal_slots_ for bandwidth_.
  void SizeBand();
  // The blocks' ambient and tangent sizes and identity_manifold, in
  // BuildTerms' numbering, into size_key_.
  void SizeKey();
  // If a kept banded structure has the blocks' sizes (size_key_, after
  // SameStructureAsBefore()) and the terms' block adjacency, makes it this
  // solve's (as OrderBlocks() and BuildPattern() would have built it) and
  // returns true.
  bool UseCachedBand();
  // The terms' pairs in `s` (term_pairs_, as FindTermPairs() would find
  // them after `s`'s ordering), if `s` has every block pair of the terms on
  // two or more free blocks and no other.
  bool MatchTermPairs(const BandStructure& s);
  // term_pairs_ and Term::first_pair of the terms on two or more free
  // blocks, their blocks renumbered by new_index (nullptr: as they are),
  // looked up in the pattern (pairs, column_begin); false if one is
  // missing.  With `covered`, also counts the distinct off-diagonal pairs
  // found.
  bool LookUpMultiBlockPairs(const std::vector<Pair>& pairs,
                             const std::vector<int>& column_begin,
                             const int* new_index, int* covered);
  void CacheBand();
  // The per-solve arrays sized for the terms and blocks (and the blocks'
  // PlusJacobian offsets).
  void SizeScratch();
  // Cost at the vertices' current values (and, with `linearize`, J^T J into
  // values_ and J^T r into gradient_).  False if any edge could not be
  // evaluated or gave a non-finite value.
  bool Evaluate(bool linearize, double* cost);
  // Adds one term's J^T r and J^T J (tangent Jacobians in
  // tangent_pointers_, residuals r) into gradient_ and `values`;
  // kResiduals 0: the term's own count.
  template <int kResiduals>
  void Accumulate(const Term& term, const double* r, double* values);
  bool ComputeStep(double radius);
  double ModelCostChange();
  // Moves the vertices to x + step (backing x up); returns |x_new - x|.
  double MoveToCandidate();
  void RestoreBackup();
  double MaxProjectedGradient() const;
  double StateNorm() const;

  OptimizerOptions options_;
  Graph* graph_ = nullptr;
  const EdgeConfig* config_ = nullptr;
  std::vector<Block> blocks_;
  std::vector<double> plus_jacobians_;
  std::vector<Term> terms_;
  std::vector<Pair> pairs_;
  std::vector<int> slots_;
  // Per term vertex (see Term).
  std::vector<double*> parameters_;
  std::vector<int> vertex_blocks_;
  std::vector<int> free_blocks_;  // per term, see Term
  // Scratch ambient Jacobians (m x ambient, row-major) of one term, one
  // per vertex slot, jacobian_stride_ apart; nullptr for fixed vertices.
  std::vector<double*> jacobian_pointers_;
  std::vector<double> jacobian_storage_;
  int jacobian_stride_ = 0;
  std::vector<int> term_pairs_;
  // term_pairs_' leading entries that belong to terms on two or more free
  // blocks (see FindTermPairs).
  int shared_pairs_ = 0;
  // Block adjacency after OrderBlocks() (CSR, sorted lists).
  std::vector<int> neighbours_first_;
  std::vector<int> neighbours_;
  std::vector<double> term_costs_;
  std::vector<double> sqrt_weights_;
  std::vector<double> candidate_term_costs_;
  std::vector<TypeCost> type_costs_;
  int num_parameters_ = 0;
  int max_residuals_ = 0;

  // J^T J's upper triangle, in one of two storages that the slots index:
  // banded (band_, when the half-bandwidth after OrderBlocks() is at most
  // kMaxBandwidth: a dense band, row i of the lower triangle holding
  // columns i - bandwidth_ .. i) or sparse (hessian_'s values).
  bool banded_ = false;
  int bandwidth_ = 0;
  std::vector<double> band_;
  std::vector<double> work_;
  SparseMatrix hessian_;
  SparseMatrix system_;
  double* values_ = nullptr;
  int num_values_ = 0;
  std::vector<int> diagonal_slots_;
  Eigen::VectorXd gradient_;
  Eigen::VectorXd lm_diagonal_;  // Ceres' D (scaled), reused after a rejection
  Eigen::VectorXd scale_;        // Jacobi scaling
  Eigen::VectorXd step_;
  Eigen::VectorXd rhs_;
  // Natural ordering: OrderBlocks() already numbered the blocks for little
  // fill.
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Upper, Eigen::NaturalOrdering<int>>
      ldlt_;
  bool analyzed_ = false;
  std::vector<double> backup_;

  // Scratch for one edge.
  std::vector<double> residuals_;
  std::vector<std::vector<double>> tangent_jacobians_;
  std::vector<const double*> tangent_pointers_;
  Eigen::VectorXd h_step_;

  // Scratch of BuildTerms, OrderBlocks and BuildPattern.
  std::vector<int> block_of_;
  std::vector<int> first_;
  std::vector<int> raw_;
  std::vector<int> fill_;
  std::vector<int> mark_;
  std::vector<int> adjacency_first_;
  std::vector<int> adjacency_;
  std::vector<int> order_;
  std::vector<char> visited_;
  std::vector<int> new_index_;
  std::vector<Block> reordered_;
  std::vector<int> column_begin_;
  std::vector<int> outer_;
  std::vector<int> inner_;
  // What OrderBlocks() and BuildPattern() depend on: the blocks' ambient
  // and tangent sizes and identity_manifold, and the free blocks (in
  // BuildTerms' numbering) of each term on two or more of them.  Terms on
  // one free block add only to its diagonal block, which every block has,
  // so they are left out.  The results (order_, pairs_, slots_, the
  // bandwidth, the matrix pattern, ldlt_'s analysis) are functions of the
  // key alone, so a solve with the key of the one before reuses them and
  // only looks its terms' pairs up: a TEB planning call rebuilds the same
  // band in its later outer iterations, and MP-TEB's and the obstacles'
  // terms, which change with the association, are all on one pose.
  std::vector<int> structure_key_;
  std::vector<int> candidate_key_;
  bool has_structure_ = false;
  // Most recently used first.
  BandStructureCache band_cache_;
  std::vector<int> size_key_;
  // MatchTermPairs' marks of the pairs seen, by stamp.
  std::vector<int> pair_stamps_;
  int stamp_ = 0;
};

void SparseLmSolver::Reset() {
  blocks_.clear();
  terms_.clear();
  parameters_.clear();
  vertex_blocks_.clear();
  free_blocks_.clear();
  sqrt_weights_.clear();
  num_parameters_ = 0;
  max_residuals_ = 0;
}

bool SparseLmSolver::SameStructureAsBefore() {
  SizeKey();
  std::vector<int>& key = candidate_key_;
  key.assign(size_key_.begin(), size_key_.end());
  for (const Term& term : terms_) {
    if (term.num_free < 2) continue;
    key.push_back(term.num_free);
    const int* free = free_blocks_.data() + term.first_free;
    key.insert(key.end(), free, free + term.num_free);
  }
  if (has_structure_ && key == structure_key_) return true;
  structure_key_.swap(key);
  has_structure_ = true;
  return false;
}

void SparseLmSolver::BuildTerms() {
  // Block index per vertex id (ids are unique within the graph).
  int max_id = -1;
  for (const auto& v : graph_->vertices()) max_id = std::max(max_id, v->id());
  std::vector<int>& block_of = block_of_;
  block_of.assign(max_id + 1, -1);
  terms_.reserve(graph_->NumEdges());
  sqrt_weights_.reserve(3 * graph_->NumEdges());
  IdentityManifoldTest is_identity;
  for (const auto& edge : graph_->edges()) {
    const char* name = edge->Name();
    if (config_ != nullptr && !config_->Enabled(name)) continue;
    const double scale = config_ == nullptr ? 1.0 : config_->WeightScale(name);
    Term term;
    term.edge = edge.get();
    CHECK(std::isfinite(scale) && scale >= 0.0) << name << ": scale " << scale;
    term.first_weight = static_cast<int>(sqrt_weights_.size());
    for (double w : edge->weights())
      sqrt_weights_.push_back(std::sqrt(w * scale));
    term.loss.reset(edge->loss().MakeLossFunction());
    term.num_residuals = edge->NumResiduals();
    term.first_vertex = static_cast<int>(parameters_.size());
    term.num_vertices = static_cast<int>(edge->vertices().size());
    max_residuals_ = std::max(max_residuals_, term.num_residuals);
    for (VertexBase* v : edge->vertices()) {
      parameters_.push_back(v->data());
      if (v->fixed()) {
        vertex_blocks_.push_back(-1);
        continue;
      }
      int& index = block_of[v->id()];
      if (index < 0) {
        index = static_cast<int>(blocks_.size());
        Block block;
        block.vertex = v;
        block.ambient = v->Dimension();
        block.tangent = v->manifold() == nullptr ? v->Dimension()
                                                 : v->manifold()->TangentSize();
        CHECK_LE(block.ambient, kMaxAmbient) << name << ": vertex too large";
        CHECK(!v->HasBounds()) << "bounded vertices are solved by Ceres";
        block.identity_manifold = is_identity(v->manifold());
        block.offset = num_parameters_;
        num_parameters_ += block.tangent;
        blocks_.push_back(std::move(block));
      }
      vertex_blocks_.push_back(index);
    }
    const int* blocks = vertex_blocks_.data() + term.first_vertex;
    term.first_free = static_cast<int>(free_blocks_.size());
    for (int k = 0; k < term.num_vertices; ++k) {
      if (blocks[k] >= 0) free_blocks_.push_back(blocks[k]);
    }
    term.num_free = static_cast<int>(free_blocks_.size()) - term.first_free;
    const int* free = free_blocks_.data() + term.first_free;
    for (int k = 0; k < term.num_free; ++k) {
      for (int l = k + 1; l < term.num_free; ++l) {
        CHECK(free[k] != free[l])
            << name << ": the same vertex twice in one edge";
      }
    }
    terms_.push_back(std::move(term));
  }
}

void SparseLmSolver::OrderBlocks() {
  // A chain (a TEB band: pose, dT, pose, ...) numbered along the chain has
  // a banded J^T J whose LDL^T has no fill, so the factorisation needs no
  // fill-reducing permutation (and, with the upper triangle stored, no
  // permuted copy of the matrix per step).  Reverse Cuthill-McKee finds
  // that numbering from any input order (blocks arrive in edge order:
  // every dT, then every pose).  Other graphs are still solved exactly,
  // with more fill.
  const int num_blocks = static_cast<int>(blocks_.size());
  // Adjacency of the blocks (CSR, duplicates removed); only terms on two
  // or more free vertices join blocks.
  std::vector<int>& first = first_;
  first.assign(num_blocks + 1, 0);
  for (const Term& term : terms_) {
    const int nf = term.num_free;
    if (nf < 2) continue;
    const int* free = free_blocks_.data() + term.first_free;
    for (int k = 0; k < nf; ++k) first[free[k] + 1] += nf - 1;
  }
  for (int b = 0; b < num_blocks; ++b) first[b + 1] += first[b];
  std::vector<int>& raw = raw_;
  raw.resize(first[num_blocks]);
  std::vector<int>& fill = fill_;
  fill.assign(first.begin(), first.end() - 1);
  for (const Term& term : terms_) {
    const int nf = term.num_free;
    if (nf < 2) continue;
    const int* free = free_blocks_.data() + term.first_free;
    for (int k = 0; k < nf; ++k) {
      int* out = raw.data() + fill[free[k]];
      for (int l = 0; l < nf; ++l) {
        if (l != k) *out++ = free[l];
      }
      fill[free[k]] += nf - 1;
    }
  }
  // Each list sorted and without duplicates: the distinct neighbours are
  // picked with a mark per block (a pose appears in some ten edges with
  // each neighbour), then the short list is sorted.
  std::vector<int>& adjacency_first = adjacency_first_;
  adjacency_first.assign(num_blocks + 1, 0);
  std::vector<int>& adjacency = adjacency_;
  adjacency.clear();
  std::vector<int>& mark = mark_;
  mark.assign(num_blocks, -1);
  for (int b = 0; b < num_blocks; ++b) {
    const size_t begin = adjacency.size();
    for (int e = first[b]; e < first[b + 1]; ++e) {
      if (mark[raw[e]] != b) {
        mark[raw[e]] = b;
        adjacency.push_back(raw[e]);
      }
    }
    SortShort(adjacency.data() + begin, adjacency.data() + adjacency.size());
    adjacency_first[b + 1] = static_cast<int>(adjacency.size());
  }
  auto degree = [&](int b) {
    return adjacency_first[b + 1] - adjacency_first[b];
  };

  std::vector<int>& order = order_;
  order.clear();
  std::vector<char>& visited = visited_;
  visited.assign(num_blocks, 0);
  for (;;) {
    // Start each component at an unvisited block of least degree.
    int start = -1;
    for (int b = 0; b < num_blocks; ++b) {
      if (!visited[b] && (start < 0 || degree(b) < degree(start))) start = b;
    }
    if (start < 0) break;
    visited[start] = 1;
    size_t head = order.size();
    order.push_back(start);
    while (head < order.size()) {
      const int b = order[head++];
      const size_t begin = order.size();
      for (int e = adjacency_first[b]; e < adjacency_first[b + 1]; ++e) {
        const int n = adjacency[e];
        if (!visited[n]) {
          visited[n] = 1;
          order.push_back(n);
        }
      }
      // By degree, ties in the order found (a stable insertion sort: the
      // lists are short, and std::stable_sort allocates).
      for (size_t i = begin + 1; i < order.size(); ++i) {
        const int moving = order[i];
        size_t j = i;
        for (; j > begin && degree(order[j - 1]) > degree(moving); --j) {
          order[j] = order[j - 1];
        }
        order[j] = moving;
      }
    }
  }
  std::reverse(order.begin(), order.end());
  ApplyOrder();

  // The adjacency in the new numbering, each list sorted.
  const std::vector<int>& new_index = new_index_;
  neighbours_first_.assign(num_blocks + 1, 0);
  neighbours_.clear();
  neighbours_.reserve(adjacency.size());
  for (int i = 0; i < num_blocks; ++i) {
    const int old = order[i];
    const size_t begin = neighbours_.size();
    for (int e = adjacency_first[old]; e < adjacency_first[old + 1]; ++e) {
      neighbours_.push_back(new_index[adjacency[e]]);
    }
    SortShort(neighbours_.data() + begin,
              neighbours_.data() + neighbours_.size());
    neighbours_first_[i + 1] = static_cast<int>(neighbours_.size());
  }
}

void SparseLmSolver::ApplyOrder() {
  const int num_blocks = static_cast<int>(blocks_.size());
  const std::vector<int>& order = order_;
  std::vector<int>& new_index = new_index_;
  new_index.resize(num_blocks);
  std::vector<Block>& reordered = reordered_;
  reordered.clear();
  int offset = 0;
  for (int i = 0; i < num_blocks; ++i) {
    new_index[order[i]] = i;
    reordered.push_back(std::move(blocks_[order[i]]));
    reordered.back().offset = offset;
    offset += reordered.back().tangent;
  }
  blocks_.swap(reordered);
  for (int& b : vertex_blocks_) {
    if (b >= 0) b = new_index[b];
  }
  for (int& b : free_blocks_) b = new_index[b];
}

void SparseLmSolver::BuildPattern() {
  // The upper triangle, block by block: column block b holds the row
  // blocks a <= b it shares an edge with, ascending, the diagonal last.
  const int num_blocks = static_cast<int>(blocks_.size());
  std::vector<int>& column_begin = column_begin_;
  column_begin.assign(num_blocks + 1, 0);
  pairs_.clear();
  int slot_count = 0;
  for (int b = 0; b < num_blocks; ++b) {
    auto add = [&](int a) {
      Pair pair;
      pair.row_block = a;
      pair.col_block = b;
      pair.slots_begin = slot_count;
      slot_count += blocks_[b].tangent;
      pairs_.push_back(pair);
    };
    for (int e = neighbours_first_[b]; e < neighbours_first_[b + 1]; ++e) {
      if (neighbours_[e] < b) add(neighbours_[e]);
    }
    add(b);
    column_begin[b + 1] = static_cast<int>(pairs_.size());
  }
  slots_.resize(slot_count);

  // Half-bandwidth: the farthest row above the diagonal in any column.
  bandwidth_ = 0;
  for (const Pair& pair : pairs_) {
    const Block& row_block = blocks_[pair.row_block];
    const Block& column_block = blocks_[pair.col_block];
    bandwidth_ =
        std::max(bandwidth_, column_block.offset + column_block.tangent - 1 -
                                 row_block.offset);
  }
  banded_ = bandwidth_ <= kMaxBandwidth;
  if (banded_) {
    // Upper entry (r, c), r <= c, is lower entry (c, r) of the band.
    const int width = bandwidth_ + 1;
    for (const Pair& pair : pairs_) {
      const Block& row_block = blocks_[pair.row_block];
      const Block& column_block = blocks_[pair.col_block];
      for (int c = 0; c < column_block.tangent; ++c) {
        const int column = column_block.offset + c;
        slots_[pair.slots_begin + c] =
            column * width + (row_block.offset - column + bandwidth_);
      }
    }
    SizeBand();
  } else {
    // Compressed columns; rows ascend within a column.
    std::vector<int>& outer = outer_;
    outer.assign(num_parameters_ + 1, 0);
    std::vector<int>& inner = inner_;
    inner.clear();
    for (int b = 0; b < num_blocks; ++b) {
      const Block& column_block = blocks_[b];
      for (int c = 0; c < column_block.tangent; ++c) {
        for (int e = column_begin[b]; e < column_begin[b + 1]; ++e) {
          const Pair& pair = pairs_[e];
          const Block& row_block = blocks_[pair.row_block];
          const int rows = pair.row_block == b ? c + 1 : row_block.tangent;
          slots_[pair.slots_begin + c] = static_cast<int>(inner.size());
          for (int r = 0; r < rows; ++r) inner.push_back(row_block.offset + r);
        }
        outer[column_block.offset + c + 1] = static_cast<int>(inner.size());
      }
    }
    hessian_.resize(num_parameters_, num_parameters_);
    hessian_.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
    std::copy(outer.begin(), outer.end(), hessian_.outerIndexPtr());
    std::copy(inner.begin(), inner.end(), hessian_.innerIndexPtr());
    values_ = hessian_.valuePtr();
    num_values_ = static_cast<int>(inner.size());
    std::fill(values_, values_ + num_values_, 0.0);
    diagonal_slots_.resize(num_parameters_);
    for (int j = 0; j < num_parameters_; ++j) {
      diagonal_slots_[j] = outer[j + 1] - 1;
    }
  }
  FindTermPairs();
}

void SparseLmSolver::SizeBand() {
  const int width = bandwidth_ + 1;
  // Evaluate() zeroes the values before it accumulates.
  band_.resize(static_cast<size_t>(num_parameters_) * width);
  work_.resize(band_.size());
  values_ = band_.data();
  num_values_ = static_cast<int>(band_.size());
  diagonal_slots_.resize(num_parameters_);
  for (int j = 0; j < num_parameters_; ++j) {
    diagonal_slots_[j] = j * width + bandwidth_;
  }
}

void SparseLmSolver::FindTermPairs() {
  // The pairs of the terms on two or more free blocks first, in term
  // order: they are what the structure key holds, so a solve that reuses
  // the structure reuses them too (AssignTermPairs).
  CHECK(LookUpMultiBlockPairs(pairs_, column_begin_, nullptr, nullptr))
      << "a term's block pair is missing from the J^T J pattern";
  shared_pairs_ = static_cast<int>(term_pairs_.size());
  AssignSingleBlockPairs();
}

bool SparseLmSolver::LookUpMultiBlockPairs(const std::vector<Pair>& pairs,
                                           const std::vector<int>& column_begin,
                                           const int* new_index, int* covered) {
  int stamp = 0;
  if (covered != nullptr) {
    *covered = 0;
    if (pair_stamps_.size() < pairs.size()) pair_stamps_.resize(pairs.size());
    if (stamp_ == std::numeric_limits<int>::max()) {
      std::fill(pair_stamps_.begin(), pair_stamps_.end(), 0);
      stamp_ = 0;
    }
    stamp = ++stamp_;
  }
  term_pairs_.clear();
  for (Term& term : terms_) {
    if (term.num_free < 2) continue;
    term.first_pair = static_cast<int>(term_pairs_.size());
    const int* free = free_blocks_.data() + term.first_free;
    for (int k = 0; k < term.num_free; ++k) {
      const int a = new_index == nullptr ? free[k] : new_index[free[k]];
      for (int l = 0; l < term.num_free; ++l) {
        const int b = new_index == nullptr ? free[l] : new_index[free[l]];
        if (a > b) continue;
        const int pair = FindPair(pairs, column_begin, a, b);
        if (pair < 0) return false;
        term_pairs_.push_back(pair);
        if (covered != nullptr && a != b && pair_stamps_[pair] != stamp) {
          pair_stamps_[pair] = stamp;
          ++*covered;
        }
      }
    }
  }
  return true;
}

void SparseLmSolver::AssignTermPairs() {
  // The terms on two or more free blocks have the structure FindTermPairs()
  // saw last, so their pairs are its first shared_pairs_, in term order.
  int next = 0;
  for (Term& term : terms_) {
    if (term.num_free < 2) continue;
    term.first_pair = next;
    next += term.num_free * (term.num_free + 1) / 2;
  }
  CHECK_EQ(next, shared_pairs_);
  AssignSingleBlockPairs();
}

void SparseLmSolver::AssignSingleBlockPairs() {
  // A term on one free block adds to that block's diagonal pair, its
  // column's last.
  term_pairs_.resize(shared_pairs_);
  for (Term& term : terms_) {
    if (term.num_free >= 2) continue;
    term.first_pair = static_cast<int>(term_pairs_.size());
    if (term.num_free == 1) {
      const int b = free_blocks_[term.first_free];
      term_pairs_.push_back(column_begin_[b + 1] - 1);
    }
  }
}

void SparseLmSolver::SizeKey() {
  size_key_.clear();
  size_key_.push_back(static_cast<int>(blocks_.size()));
  for (const Block& block : blocks_) {
    size_key_.push_back(block.ambient);
    size_key_.push_back(block.tangent);
    size_key_.push_back(block.identity_manifold ? 1 : 0);
  }
}

bool SparseLmSolver::MatchTermPairs(const BandStructure& s) {
  int covered = 0;
  return LookUpMultiBlockPairs(s.pairs, s.column_begin, s.new_index.data(),
                               &covered) &&
         covered == s.off_diagonal_pairs;
}

bool SparseLmSolver::UseCachedBand() {
  // size_key_ is SameStructureAsBefore()'s, in BuildTerms' numbering.
  const BandStructure* found = band_cache_.Find(
      size_key_, [this](const BandStructure& s) { return MatchTermPairs(s); });
  if (found != nullptr) {
    const BandStructure& s = *found;
    // The same ordering: the reverse Cuthill-McKee order is a function of
    // the adjacency alone.
    order_ = s.order;
    ApplyOrder();
    pairs_ = s.pairs;
    column_begin_ = s.column_begin;
    slots_ = s.slots;
    bandwidth_ = s.bandwidth;
    banded_ = true;
    SizeBand();
    shared_pairs_ = static_cast<int>(term_pairs_.size());
    AssignSingleBlockPairs();
    return true;
  }
  return false;
}

void SparseLmSolver::CacheBand() {
  BandStructure* slot = band_cache_.Store(options_.band_cache_size);
  if (slot == nullptr) return;
  BandStructure& s = *slot;
  s.sizes = size_key_;  // SameStructureAsBefore()'s, in BuildTerms' numbering
  s.order = order_;
  s.new_index = new_index_;
  s.pairs = pairs_;
  s.column_begin = column_begin_;
  s.slots = slots_;
  s.bandwidth = bandwidth_;
  s.off_diagonal_pairs =
      static_cast<int>(pairs_.size()) - static_cast<int>(blocks_.size());
}

void SparseLmSolver::SizeScratch() {
  gradient_.resize(num_parameters_);
  lm_diagonal_.resize(num_parameters_);
  scale_.resize(num_parameters_);
  step_.resize(num_parameters_);
  rhs_.resize(num_parameters_);
  h_step_.resize(num_parameters_);
  term_costs_.resize(terms_.size());
  candidate_term_costs_.resize(terms_.size());
  residuals_.resize(max_residuals_);
  // One scratch Jacobian per vertex slot of an edge, reused by every term
  // (they stay in the L1 cache; a buffer per term was slower).
  int max_vertices = 0;
  for (const Term& term : terms_) {
    max_vertices = std::max(max_vertices, term.num_vertices);
  }
  jacobian_stride_ = max_residuals_ * kMaxAmbient;
  jacobian_storage_.assign(static_cast<size_t>(jacobian_stride_) * max_vertices,
                           0.0);
  jacobian_pointers_.assign(max_vertices, nullptr);
  tangent_jacobians_.resize(max_vertices);
  tangent_pointers_.resize(max_vertices);
  int plus_size = 0;
  for (Block& block : blocks_) {
    block.plus_offset = plus_size;
    if (!block.identity_manifold) {
      plus_size += block.ambient * block.tangent;
    }
  }
  plus_jacobians_.resize(plus_size);
}

template <int kResiduals>
void SparseLmSolver::Accumulate(const Term& term, const double* r,
                                double* values) {
  const int m = kResiduals > 0 ? kResiduals : term.num_residuals;
  const int n = term.num_vertices;
  const int* term_blocks = vertex_blocks_.data() + term.first_vertex;
  const int* pair_ids = term_pairs_.data() + term.first_pair;
  for (int k = 0; k < n; ++k) {
    const int a = term_blocks[k];
    if (a < 0) continue;
    const Block& row_block = blocks_[a];
    const int ta = row_block.tangent;
    const double* jk = tangent_pointers_[k];
    for (int rr = 0; rr < ta; ++rr) {
      double sum = 0.0;
      for (int i = 0; i < m; ++i) sum += jk[i * ta + rr] * r[i];
      gradient_[row_block.offset + rr] += sum;
    }
    for (int l = 0; l < n; ++l) {
      const int b = term_blocks[l];
      if (b < 0 || a > b) continue;
      const Pair& pair = pairs_[*pair_ids++];
      const int tb = blocks_[b].tangent;
      const double* jl = tangent_pointers_[l];
      const int* slots = slots_.data() + pair.slots_begin;
      // Poses (3) and time differences (1) make up the usual blocks.
      if (kResiduals > 0 && a != b && ta == 3 && tb == 3) {
        AddBlockProduct<kResiduals, 3, 3>(jk, jl, slots, values);
      } else if (kResiduals > 0 && a != b && ta == 3 && tb == 1) {
        AddBlockProduct<kResiduals, 3, 1>(jk, jl, slots, values);
      } else if (kResiduals > 0 && a != b && ta == 1 && tb == 3) {
        AddBlockProduct<kResiduals, 1, 3>(jk, jl, slots, values);
      } else if (kResiduals > 0 && a == b && ta == 3) {
        AddDiagonalBlockProduct<kResiduals, 3>(jk, slots, values);
      } else if (kResiduals > 0 && a == b && ta == 1) {
        AddDiagonalBlockProduct<kResiduals, 1>(jk, slots, values);
      } else {
        for (int c = 0; c < tb; ++c) {
          double* column = values + slots[c];
          const int rows = a == b ? c + 1 : ta;
          for (int rr = 0; rr < rows; ++rr) {
            double sum = 0.0;
            for (int i = 0; i < m; ++i) sum += jk[i * ta + rr] * jl[i * tb + c];
            column[rr] += sum;
          }
        }
      }
    }
  }
}

bool SparseLmSolver::Evaluate(bool linearize, double* cost) {
  std::vector<double>& costs = linearize ? term_costs_ : candidate_term_costs_;
  if (linearize) {
    std::fill(values_, values_ + num_values_, 0.0);
    gradient_.setZero();
    for (Block& block : blocks_) {
      if (block.identity_manifold) continue;
      const ceres::Manifold* manifold = block.vertex->manifold();
      double* plus_jacobian = plus_jacobians_.data() + block.plus_offset;
      if (!manifold->PlusJacobian(block.vertex->data(), plus_jacobian)) {
        return false;
      }
      // Most manifolds here (pose, dT) have the identity as PlusJacobian;
      // then the ambient Jacobian is used as it is.
      block.plus_identity = block.ambient == block.tangent;
      for (int a = 0; a < block.ambient && block.plus_identity; ++a) {
        for (int c = 0; c < block.tangent; ++c) {
          if (plus_jacobian[a * block.tangent + c] != (a == c ? 1.0 : 0.0)) {
            block.plus_identity = false;
            break;
          }
        }
      }
    }
  }
  double* const values = values_;
  double total = 0.0;
  for (size_t t = 0; t < terms_.size(); ++t) {
    Term& term = terms_[t];
    const int m = term.num_residuals;
    const int n = term.num_vertices;
    const int* term_blocks = vertex_blocks_.data() + term.first_vertex;
    double** jacobians = nullptr;
    if (linearize) {
      for (int k = 0; k < n; ++k) {
        jacobian_pointers_[k] =
            term_blocks[k] < 0 ? nullptr
                               : jacobian_storage_.data() +
                                     static_cast<size_t>(k) * jacobian_stride_;
      }
      jacobians = jacobian_pointers_.data();
    }
    double* r = residuals_.data();
    const double* sqrt_weights = sqrt_weights_.data() + term.first_weight;
    const double* const* parameters = parameters_.data() + term.first_vertex;
    bool zero_jacobian = false;
    if (linearize && options_.skip_zero_hinges) {
      const EdgeBase::Linearization done =
          term.edge->Linearize(sqrt_weights, parameters, r, jacobians);
      if (done == EdgeBase::Linearization::kFailed) return false;
      zero_jacobian = done == EdgeBase::Linearization::kZeroJacobian;
    } else if (!term.edge->EvaluateWeighted(sqrt_weights, parameters, r,
                                            jacobians)) {
      return false;
    }
    double squared_norm = 0.0;
    for (int i = 0; i < m; ++i) {
      if (!std::isfinite(r[i])) return false;
      squared_norm += r[i] * r[i];
    }
    // Robust loss: cost 1/2 rho(s), and Triggs' correction of residual and
    // Jacobian so that the Gauss-Newton model matches rho to second order
    // (Ceres' internal::Corrector).
    double residual_scaling = 1.0;
    double alpha_sq_norm = 0.0;
    double sqrt_rho1 = 1.0;
    double term_cost = 0.5 * squared_norm;
    if (term.loss != nullptr) {
      double rho[3];
      term.loss->Evaluate(squared_norm, rho);
      term_cost = 0.5 * rho[0];
      if (linearize) {
        sqrt_rho1 = std::sqrt(std::max(rho[1], 0.0));
        if (squared_norm == 0.0 || rho[2] <= 0.0) {
          residual_scaling = sqrt_rho1;
        } else {
          const double d = 1.0 + 2.0 * squared_norm * rho[2] / rho[1];
          const double alpha = 1.0 - std::sqrt(std::max(d, 0.0));
          residual_scaling = sqrt_rho1 / (1.0 - alpha);
          alpha_sq_norm = alpha / squared_norm;
        }
      }
    }
    costs[t] = term_cost;
    total += term_cost;
    // A hinge at rest: residuals and Jacobians 0, nothing to add.
    if (!linearize || zero_jacobian) continue;

    // Tangent-space Jacobians J_k (m x tangent_k, row-major), corrected.
    for (int k = 0; k < n; ++k) {
      const int b = term_blocks[k];
      if (b < 0) continue;
      const Block& block = blocks_[b];
      // Non-finite entries are caught after the loop, on J^T J's diagonal.
      double* const ja = jacobians[k];
      if (term.loss != nullptr) {
        for (int c = 0; c < block.ambient; ++c) {
          double rj = 0.0;
          for (int i = 0; i < m; ++i) rj += r[i] * ja[i * block.ambient + c];
          for (int i = 0; i < m; ++i) {
            ja[i * block.ambient + c] = sqrt_rho1 * (ja[i * block.ambient + c] -
                                                     alpha_sq_norm * r[i] * rj);
          }
        }
      }
      if (block.plus_identity) {
        tangent_pointers_[k] = ja;
      } else {
        std::vector<double>& jt = tangent_jacobians_[k];
        jt.assign(m * block.tangent, 0.0);
        tangent_pointers_[k] = jt.data();
        const double* plus_jacobian =
            plus_jacobians_.data() + block.plus_offset;
        for (int i = 0; i < m; ++i) {
          for (int c = 0; c < block.tangent; ++c) {
            double sum = 0.0;
            for (int a = 0; a < block.ambient; ++a) {
              sum += ja[i * block.ambient + a] *
                     plus_jacobian[a * block.tangent + c];
            }
            jt[i * block.tangent + c] = sum;
          }
        }
      }
    }
    if (term.loss != nullptr) {
      for (int i = 0; i < m; ++i) r[i] *= residual_scaling;
    }
    // g += J_k^T r; H(a, b) += J_k^T J_l over the upper triangle (a <= b),
    // with the residual count a compile-time constant for the usual sizes.
    switch (m) {
      case 1:
        Accumulate<1>(term, r, values);
        break;
      case 2:
        Accumulate<2>(term, r, values);
        break;
      case 3:
        Accumulate<3>(term, r, values);
        break;
      default:
        Accumulate<0>(term, r, values);
        break;
    }
  }
  *cost = total;
  if (linearize) {
    // Every Jacobian entry J_ij adds J_ij^2 to diagonal entry j and every
    // residual entry reaches the gradient, so a NaN or infinite entry
    // anywhere leaves one of these non-finite: one check per parameter
    // instead of one per entry.
    if (!gradient_.allFinite()) return false;
    for (int j = 0; j < num_parameters_; ++j) {
      if (!std::isfinite(values_[diagonal_slots_[j]])) return false;
    }
  }
  return std::isfinite(total);
}

bool SparseLmSolver::ComputeStep(double radius) {
  // Ceres' LevenbergMarquardtStrategy on the Jacobi-scaled system
  // J' = J S: (J'^T J' + D'/radius) dx' = -J'^T r with D' = diag(J'^T J')
  // clamped, dx = S dx'.  In unscaled terms the diagonal gets
  // D'_jj / (radius s_j^2).
  rhs_ = -gradient_;
  if (banded_) {
    const int n = num_parameters_;
    const int w = bandwidth_;
    work_ = band_;
    double* a = work_.data();
    for (int j = 0; j < n; ++j) {
      a[diagonal_slots_[j]] +=
          lm_diagonal_[j] / (radius * scale_[j] * scale_[j]);
    }
    const bool ok = SolveBandCholesky(a, n, w, rhs_.data(), step_.data());
    return ok && step_.allFinite();
  }
  system_ = hessian_;
  double* values = system_.valuePtr();
  for (int j = 0; j < num_parameters_; ++j) {
    const double s2 = scale_[j] * scale_[j];
    values[diagonal_slots_[j]] += lm_diagonal_[j] / (radius * s2);
  }
  if (!analyzed_) {
    ldlt_.analyzePattern(system_);
    analyzed_ = true;
  }
  ldlt_.factorize(system_);
  if (ldlt_.info() != Eigen::Success) return false;
  step_ = ldlt_.solve(rhs_);
  return ldlt_.info() == Eigen::Success && step_.allFinite();
}

double SparseLmSolver::ModelCostChange() {
  // -(g^T dx + 1/2 dx^T H dx), H = J^T J stored as its upper triangle.
  if (banded_) {
    const int n = num_parameters_;
    const int w = bandwidth_;
    BandTimesVector(band_.data(), n, w, step_.data(), h_step_.data());
  } else {
    h_step_.noalias() = hessian_.selfadjointView<Eigen::Upper>() * step_;
  }
  return -(gradient_.dot(step_) + 0.5 * step_.dot(h_step_));
}

double SparseLmSolver::MoveToCandidate() {
  int cursor = 0;
  double squared_norm = 0.0;
  double candidate[kMaxAmbient];
  for (const Block& block : blocks_) {
    double* x = block.vertex->data();
    CopySmall(x, block.ambient, backup_.data() + cursor);
    cursor += block.ambient;
    const double* delta = step_.data() + block.offset;
    const ceres::Manifold* manifold = block.vertex->manifold();
    CHECK_LE(block.ambient, kMaxAmbient);
    if (manifold == nullptr) {
      for (int i = 0; i < block.ambient; ++i) candidate[i] = x[i] + delta[i];
    } else {
      CHECK(manifold->Plus(x, delta, candidate));
    }
    for (int i = 0; i < block.ambient; ++i) {
      squared_norm += (candidate[i] - x[i]) * (candidate[i] - x[i]);
    }
    CopySmall(candidate, block.ambient, x);
  }
  return std::sqrt(squared_norm);
}

void SparseLmSolver::RestoreBackup() {
  int cursor = 0;
  for (const Block& block : blocks_) {
    CopySmall(backup_.data() + cursor, block.ambient, block.vertex->data());
    cursor += block.ambient;
  }
}

double SparseLmSolver::MaxProjectedGradient() const {
  // Ceres' gradient test: |x - Plus(x, -g)|_inf.
  double max_norm = 0.0;
  double moved[kMaxAmbient];
  double negative[kMaxAmbient];
  for (const Block& block : blocks_) {
    const double* x = block.vertex->data();
    for (int i = 0; i < block.tangent; ++i) {
      negative[i] = -gradient_[block.offset + i];
    }
    const ceres::Manifold* manifold = block.vertex->manifold();
    if (manifold == nullptr) {
      for (int i = 0; i < block.ambient; ++i) moved[i] = x[i] + negative[i];
    } else if (!manifold->Plus(x, negative, moved)) {
      return std::numeric_limits<double>::infinity();
    }
    for (int i = 0; i < block.ambient; ++i) {
      max_norm = std::max(max_norm, std::abs(x[i] - moved[i]));
    }
  }
  return max_norm;
}

double SparseLmSolver::StateNorm() const {
  double sum = 0.0;
  for (const Block& block : blocks_) {
    const double* x = block.vertex->data();
    for (int i = 0; i < block.ambient; ++i) sum += x[i] * x[i];
  }
  return std::sqrt(sum);
}

OptimizerResult SparseLmSolver::Solve(const OptimizerOptions& options,
                                      Graph* graph, const EdgeConfig* config) {
  CHECK_GE(options.band_cache_size, 0);
  options_ = options;
  graph_ = graph;
  config_ = config;
  Reset();
  OptimizerResult result;
  BuildTerms();
  if (terms_.empty()) {
    result.status = OptimizerStatus::kConverged;
    result.message = "no enabled edges: nothing to optimise";
    return result;
  }
  if (SameStructureAsBefore()) {
    result.structure_reused = true;
    ApplyOrder();
    AssignTermPairs();
  } else {
    analyzed_ = false;
    if (UseCachedBand()) {
      result.structure_reused = true;
    } else {
      OrderBlocks();
      BuildPattern();
      if (banded_) CacheBand();
    }
  }
  SizeScratch();
  int ambient_total = 0;
  for (const Block& block : blocks_) ambient_total += block.ambient;
  backup_.resize(ambient_total);

  ceres::Solver::Summary& summary = result.summary;
  summary.minimizer_type = ceres::TRUST_REGION;
  summary.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  summary.num_parameters = ambient_total;
  summary.num_effective_parameters = num_parameters_;
  summary.num_residual_blocks = static_cast<int>(terms_.size());
  // Ceres counts iteration 0 (the initial point) as a successful step.
  summary.num_successful_steps = 1;
  summary.num_unsuccessful_steps = 0;

  double cost = 0.0;
  if (!Evaluate(/*linearize=*/true, &cost)) {
    result.status = OptimizerStatus::kFailed;
    result.message = "the initial point could not be evaluated";
    summary.termination_type = ceres::FAILURE;
    summary.message = result.message;
    return result;
  }
  result.initial_cost = cost;
  // Ceres computes the Jacobi scaling once, at iteration 0.
  for (int j = 0; j < num_parameters_; ++j) {
    scale_[j] = 1.0 / (1.0 + std::sqrt(values_[diagonal_slots_[j]]));
  }
  double radius = options_.initial_trust_region_radius;
  double decrease_factor = 2.0;
  bool reuse_diagonal = false;
  int consecutive_invalid = 0;
  double x_norm = StateNorm();
  ceres::TerminationType termination = ceres::NO_CONVERGENCE;
  std::string message = "maximum number of iterations reached";
  if (num_parameters_ == 0) {
    termination = ceres::CONVERGENCE;
    message = "no free vertices";
  }
  auto reject = [&]() {
    ++summary.num_unsuccessful_steps;
    radius /= decrease_factor;
    decrease_factor *= 2.0;
    reuse_diagonal = true;
  };

  // The loop of ceres::internal::TrustRegionMinimizer::Minimize.
  for (int iteration = 1; termination == ceres::NO_CONVERGENCE &&
                          iteration <= options_.max_iterations;
       ++iteration) {
    if (!reuse_diagonal) {
      for (int j = 0; j < num_parameters_; ++j) {
        const double s2 = scale_[j] * scale_[j];
        lm_diagonal_[j] =
            std::min(std::max(values_[diagonal_slots_[j]] * s2, kMinDiagonal),
                     kMaxDiagonal);
      }
    }
    double model_change = 0.0;
    if (!ComputeStep(radius) || (model_change = ModelCostChange()) <= 0.0) {
      if (++consecutive_invalid >= kMaxConsecutiveInvalidSteps) {
        termination = ceres::FAILURE;
        message = "too many consecutive invalid steps";
        break;
      }
      reject();
      if (radius <= kMinRadius) {
        termination = ceres::CONVERGENCE;
        message = "trust region radius below its minimum";
      }
      continue;
    }
    consecutive_invalid = 0;
    const double step_norm = MoveToCandidate();
    double candidate_cost = std::numeric_limits<double>::max();
    if (!Evaluate(/*linearize=*/false, &candidate_cost)) {
      candidate_cost = std::numeric_limits<double>::max();
    }
    // Ceres ends on these before deciding on the step, at the old point.
    if (step_norm <= options_.parameter_tolerance *
                         (x_norm + options_.parameter_tolerance)) {
      RestoreBackup();
      termination = ceres::CONVERGENCE;
      message = "parameter tolerance reached";
      break;
    }
    if (std::abs(cost - candidate_cost) <= options_.function_tolerance * cost) {
      RestoreBackup();
      termination = ceres::CONVERGENCE;
      message = "function tolerance reached";
      break;
    }
    const double relative_decrease = (cost - candidate_cost) / model_change;
    if (relative_decrease > kMinRelativeDecrease) {
      ++summary.num_successful_steps;
      cost = candidate_cost;
      term_costs_.swap(candidate_term_costs_);
      x_norm = StateNorm();
      radius = std::min(
          kMaxRadius,
          radius / std::max(1.0 / 3.0,
                            1.0 - std::pow(2.0 * relative_decrease - 1.0, 3)));
      decrease_factor = 2.0;
      reuse_diagonal = false;
      // Linearise at the new point for the next step; after the last
      // iteration nothing would use it.
      if (iteration < options_.max_iterations) {
        double relinearized_cost = 0.0;
        if (!Evaluate(/*linearize=*/true, &relinearized_cost)) {
          termination = ceres::FAILURE;
          message = "the accepted point could not be linearised";
          break;
        }
        if (MaxProjectedGradient() <= options_.gradient_tolerance) {
          termination = ceres::CONVERGENCE;
          message = "gradient tolerance reached";
        }
      }
    } else {
      RestoreBackup();
      reject();
    }
    if (termination == ceres::NO_CONVERGENCE && radius <= kMinRadius) {
      termination = ceres::CONVERGENCE;
      message = "trust region radius below its minimum";
    }
  }

  summary.initial_cost = result.initial_cost;
  summary.final_cost = cost;
  result.linear_solver = banded_ ? "banded_cholesky" : "sparse_ldlt";
  summary.termination_type = termination;
  summary.message = message;
  result.final_cost = cost;
  result.final_trust_region_radius = radius;
  result.message = message;
  switch (termination) {
    case ceres::CONVERGENCE:
      result.status = OptimizerStatus::kConverged;
      break;
    case ceres::NO_CONVERGENCE:
      result.status = OptimizerStatus::kIterationLimit;
      break;
    default:
      result.status = OptimizerStatus::kFailed;
      break;
  }
  // Summed per Name() pointer first (each edge type returns its static
  // kName), so the map and its string keys are touched once per type.
  std::vector<TypeCost>& per_type = type_costs_;
  per_type.clear();
  for (size_t t = 0; t < terms_.size(); ++t) {
    const char* name = terms_[t].edge->Name();
    auto it =
        std::find_if(per_type.begin(), per_type.end(),
                     [name](const TypeCost& e) { return e.name == name; });
    if (it == per_type.end()) {
      per_type.push_back({name, EdgeTypeCost()});
      it = per_type.end() - 1;
    }
    it->cost.cost += term_costs_[t];
    ++it->cost.count;
  }
  for (const TypeCost& e : per_type) {
    EdgeTypeCost& entry = result.cost_per_edge_type[e.name];
    entry.cost += e.cost.cost;
    entry.count += e.cost.count;
  }
  return result;
}

}  // namespace

OptimizerResult SolveSparseLm(const OptimizerOptions& options, Graph* graph,
                              const EdgeConfig* config) {
  CHECK(graph != nullptr);
  static thread_local SparseLmSolver solver;
  return solver.Solve(options, graph, config);
}

}  // namespace mpteb
