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
}

SupernodalCholesky::~SupernodalCholesky() {
  cholmod_free_factor(&factor_, common_);
  cholmod_finish(common_);
  delete common_;
}

void SupernodalCholesky::solve_in_place(RowMajorBlock& rhs, RowMajorBlock& work) const {
  const Eigen::Index n = size_;
  const Eigen::Index m = rhs.cols();
  const auto* perm = static_cast<const int*>(factor_->Perm);
  const auto* super = static_cast<const int*>(factor_->super);
  const auto* pi = static_cast<const int*>(factor_->pi);
  const auto* px = static_cast<const int*>(factor_->px);
  const auto* rows = static_cast<const int*>(factor_->s);
  const auto* values = static_cast<const double*>(factor_->x);
  const int supernodes = static_cast<int>(factor_->nsuper);

  // The factor is of P A P^T: permute in, solve L L^T y = P b, permute out. `work` holds P b
  // and then the solution; `below` gathers the rows a supernode touches outside itself.
  work.resize(n, m);
  for (Eigen::Index k = 0; k < n; ++k) work.row(k) = rhs.row(perm[k]);
  RowMajorBlock below(static_cast<Eigen::Index>(factor_->maxesize), m);

  using ConstBlock = Eigen::Map<const Eigen::MatrixXd>;
  for (int s = 0; s < supernodes; ++s) {  // forward: L y = P b
    const int first = super[s], columns = super[s + 1] - first;
    const int height = pi[s + 1] - pi[s], outside = height - columns;
    const ConstBlock block(values + px[s], height, columns);
    auto own = work.middleRows(first, columns);
    block.topRows(columns).triangularView<Eigen::Lower>().solveInPlace(own);
    if (outside == 0) continue;
    below.topRows(outside).noalias() = block.bottomRows(outside) * own;
    const int* outside_rows = rows + pi[s] + columns;
    for (int r = 0; r < outside; ++r) work.row(outside_rows[r]) -= below.row(r);
  }
  for (int s = supernodes - 1; s >= 0; --s) {  // backward: L^T x = y
    const int first = super[s], columns = super[s + 1] - first;
    const int height = pi[s + 1] - pi[s], outside = height - columns;
    const ConstBlock block(values + px[s], height, columns);
    auto own = work.middleRows(first, columns);
    if (outside > 0) {
      const int* outside_rows = rows + pi[s] + columns;
      for (int r = 0; r < outside; ++r) below.row(r) = work.row(outside_rows[r]);
      own.noalias() -= block.bottomRows(outside).transpose() * below.topRows(outside);
    }
    block.topRows(columns).triangularView<Eigen::Lower>().transpose().solveInPlace(own);
  }
  for (Eigen::Index k = 0; k < n; ++k) rhs.row(perm[k]) = work.row(k);
}

}  // namespace spheremesh
