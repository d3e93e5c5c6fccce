#pragma once
// Sparse Cholesky for many right-hand sides: CHOLMOD's supernodal factorisation (AMD/METIS
// ordering), with the triangular solves done here, supernode by supernode, through Eigen's
// dense kernels on row-major blocks of right-hand sides. Debian's CHOLMOD runs its own solve
// on the reference BLAS, which is 10x slower than Eigen's GEMM on this kind of block
// (benchmarks/skinning_benchmark.cpp measures both). Private to the library.
#include <Eigen/Core>
#include <Eigen/SparseCore>

// Forward declarations of CHOLMOD's C structs (cholmod.h stays out of the header).
struct cholmod_common_struct;
struct cholmod_factor_struct;

namespace spheremesh {

using RowMajorBlock = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

class SupernodalCholesky {
 public:
  /// Factors the symmetric positive definite `matrix` (n x n; only its lower triangle is read).
  /// Throws InputError when it is not square or not numerically positive definite.
  explicit SupernodalCholesky(const Eigen::SparseMatrix<double>& matrix);
  ~SupernodalCholesky();
  SupernodalCholesky(const SupernodalCholesky&) = delete;
  SupernodalCholesky& operator=(const SupernodalCholesky&) = delete;

  Eigen::Index size() const { return size_; }
  /// Overwrites the n x m right-hand sides with the solutions of matrix * X = B. Thread-safe
  /// (the factor is only read); `work` is scratch of any shape, resized as needed.
  void solve_in_place(RowMajorBlock& rhs, RowMajorBlock& work) const;

 private:
  Eigen::Index size_ = 0;
  cholmod_common_struct* common_ = nullptr;
  cholmod_factor_struct* factor_ = nullptr;
};

}  // namespace spheremesh
