#include "supernodal_cholesky.h"

#include <algorithm>

#include <Eigen/CholmodSupport>

#include "spheremesh/errors.h"

namespace spheremesh {

SupernodalCholesky::SupernodalCholesky(const Eigen::SparseMatrix<double>& matrix)
    : size_(matrix.rows()), common_(new cholmod_common) {
  if (matrix.rows() != matrix.cols()) throw InputError("Cholesky: the matrix is not square");
  cholmod_start(common_);
  common_->supernodal = CHOLMOD_SUPERNODAL;  // the solve below walks supernodes
  // CHOLMOD's default tries METIS only when AMD's fill looks bad; on mesh Laplacians AMD's is
  // "good" yet nested dissection has a third less fill and a third of the flops (measured on
  // 100k vertices). Try both and keep the sparser factor, so tiny or odd meshes keep AMD.
  common_->nmethods = 2;
  common_->method[0].ordering = CHOLMOD_METIS;
  common_->method[1].ordering = CHOLMOD_AMD;
  const Eigen::SparseMatrix<double> lower = matrix.triangularView<Eigen::Lower>();
  cholmod_sparse view = Eigen::viewAsCholmod(lower.selfadjointView<Eigen::Lower>());
  factor_ = cholmod_analyze(&view, common_);
  if (factor_ != nullptr) cholmod_factorize(&view, factor_, common_);
  const bool factored = factor_ != nullptr && common_->status == CHOLMOD_OK &&
                        factor_->is_super && factor_->minor == static_cast<size_t>(size_);
  if (!factored) {
    if (factor_ != nullptr) cholmod_free_factor(&factor_, common_);
    cholmod_finish(common_);
    delete common_;
    throw InputError("Cholesky: the matrix is not positive definite");
  }
  const auto* super = static_cast<const int*>(factor_->super);
  row_supernode_.resize(size_);
  for (size_t s = 0; s < factor_->nsuper; ++s)
    std::fill(row_supernode_.begin() + super[s], row_supernode_.begin() + super[s + 1], static_cast<int>(s));
}

SupernodalCholesky::~SupernodalCholesky() {
  cholmod_free_factor(&factor_, common_);
  cholmod_finish(common_);
  delete common_;
}

const int* SupernodalCholesky::permutation() const { return static_cast<const int*>(factor_->Perm); }

void SupernodalCholesky::solve_permuted_in_place(RowMajorBlock& rhs, Scratch& scratch) const {
  const Eigen::Index n = size_;
  const Eigen::Index m = rhs.cols();
  const auto* super = static_cast<const int*>(factor_->super);
  const auto* pi = static_cast<const int*>(factor_->pi);
  const auto* px = static_cast<const int*>(factor_->px);
  const auto* rows = static_cast<const int*>(factor_->s);
  const auto* values = static_cast<const double*>(factor_->x);
  const int supernodes = static_cast<int>(factor_->nsuper);
  RowMajorBlock& below = scratch.below;
  below.resize(static_cast<Eigen::Index>(factor_->maxesize), m);
  std::vector<unsigned char>& live = scratch.live_supernode;
  live.assign(supernodes, 0);
  for (Eigen::Index k = 0; k < n; ++k)
    if (!rhs.row(k).isZero(0.0)) live[row_supernode_[k]] = 1;

  using ConstBlock = Eigen::Map<const Eigen::MatrixXd>;
  // Forward: L y = P b. A supernode all of whose rows are still zero has y = 0 there and
  // updates nothing. L is lower triangular, so a supernode only updates later ones: every
  // update, and the mark it leaves, arrives before the supernode is reached.
  for (int s = 0; s < supernodes; ++s) {
    if (!live[s]) continue;
    const int first = super[s], columns = super[s + 1] - first;
    const int height = pi[s + 1] - pi[s], outside = height - columns;
    const ConstBlock block(values + px[s], height, columns);
    auto own = rhs.middleRows(first, columns);
    block.topRows(columns).triangularView<Eigen::Lower>().solveInPlace(own);
    if (outside == 0) continue;
    below.topRows(outside).noalias() = block.bottomRows(outside) * own;
    const int* outside_rows = rows + pi[s] + columns;
    for (int r = 0; r < outside; ++r) {
      rhs.row(outside_rows[r]) -= below.row(r);
      live[row_supernode_[outside_rows[r]]] = 1;
    }
  }
  // Backward: L^T x = y, dense (the solution is non-zero everywhere).
  for (int s = supernodes - 1; s >= 0; --s) {
    const int first = super[s], columns = super[s + 1] - first;
    const int height = pi[s + 1] - pi[s], outside = height - columns;
    const ConstBlock block(values + px[s], height, columns);
    auto own = rhs.middleRows(first, columns);
    if (outside > 0) {
      const int* outside_rows = rows + pi[s] + columns;
      for (int r = 0; r < outside; ++r) below.row(r) = rhs.row(outside_rows[r]);
      own.noalias() -= block.bottomRows(outside).transpose() * below.topRows(outside);
    }
    block.topRows(columns).triangularView<Eigen::Lower>().transpose().solveInPlace(own);
  }
}

void SupernodalCholesky::solve_in_place(RowMajorBlock& rhs, RowMajorBlock& work) const {
  const int* perm = permutation();
  work.resize(size_, rhs.cols());
  for (Eigen::Index k = 0; k < size_; ++k) work.row(k) = rhs.row(perm[k]);
  Scratch scratch;
  solve_permuted_in_place(work, scratch);
  for (Eigen::Index k = 0; k < size_; ++k) rhs.row(perm[k]) = work.row(k);
}

}  // namespace spheremesh
