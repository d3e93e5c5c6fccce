#include "rig/supernodal_cholesky.h"

#include <algorithm>

#include <Eigen/CholmodSupport>

#include "simd/cpu_features.h"
#include "simd/supernodal_solve_kernel.h"
#include "spheremesh/errors.h"

namespace spheremesh {

SupernodalCholesky::SupernodalCholesky(const Eigen::SparseMatrix<double>& matrix)
    : size_(matrix.rows()), common_(new cholmod_common) {
  if (matrix.rows() != matrix.cols()) throw InputError("Cholesky: the matrix is not square");
  cholmod_start(common_);
  common_->supernodal = CHOLMOD_SUPERNODAL;  // the solve below walks supernodes
  // CHOLMOD's default tries METIS only when AMD's fill looks bad; on mesh Laplacians AMD's
  // counts as good, yet nested dissection, which suits large planar-like graphs, gives less
  // fill and fewer flops. Try both and keep the sparser factor, so tiny or odd meshes keep AMD.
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

namespace {

// AVX2 + FMA when both the build and the processor have them, else the baseline kernel.
SupernodalSolveKernel pick_solve_kernel() {
#if defined(__x86_64__) || defined(__i386__)
  if (avx2_kernel::built && cpu_features().avx2 && cpu_features().fma)
    return &avx2_kernel::solve_permuted;
#endif
  return &baseline_kernel::solve_permuted;
}

}  // namespace

void SupernodalCholesky::solve_permuted_in_place(RowMajorBlock& rhs, Scratch& scratch) const {
  static const SupernodalSolveKernel kernel = pick_solve_kernel();
  const SupernodalFactorView view{static_cast<const int*>(factor_->super),
                                  static_cast<const int*>(factor_->pi),
                                  static_cast<const int*>(factor_->px),
                                  static_cast<const int*>(factor_->s),
                                  static_cast<const double*>(factor_->x),
                                  row_supernode_.data(),
                                  static_cast<int>(factor_->nsuper),
                                  static_cast<int>(factor_->maxesize)};
  scratch.below.resize(factor_->maxesize * rhs.cols());
  scratch.live_supernode.resize(factor_->nsuper);
  kernel(view, rhs.data(), rhs.rows(), rhs.cols(), scratch.below.data(), scratch.live_supernode.data());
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
