#pragma once
// Sparse Cholesky for many right-hand sides: CHOLMOD's supernodal factorisation under a
// nested-dissection (METIS) ordering, with the triangular solves done here, supernode by
// supernode, through Eigen's dense kernels on row-major blocks of right-hand sides (AVX2 + FMA
// when the processor has them, supernodal_solve_kernel.h). Debian's
// CHOLMOD runs its own solve on the reference BLAS, several times slower than Eigen's GEMM on
// this kind of block (docs/skinning.md has the measured comparison). Private to the library.
#include <vector>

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

  /// The fill-reducing ordering, size() entries: row k of the factored system is row
  /// permutation()[k] of the matrix. Nested dissection numbers each compact patch of the mesh
  /// contiguously, which solve_permuted_in_place exploits.
  const int* permutation() const;

  /// Scratch of one solve; reuse it across solves to avoid allocations.
  struct Scratch {
    std::vector<double> below;                  // rows a supernode updates outside itself
    std::vector<unsigned char> live_supernode;  // forward pass: does it hold a non-zero?
  };

  /// Solves in the factor's ordering: on entry row k of the n x m `rhs` is row
  /// permutation()[k] of B, on exit the same row of X = matrix^-1 B. The forward pass skips
  /// the supernodes that neither hold nor receive a non-zero of B, so right-hand sides
  /// supported on one patch cost little more than the (dense) backward pass. Thread-safe (the
  /// factor is only read).
  void solve_permuted_in_place(RowMajorBlock& rhs, Scratch& scratch) const;

  /// The same in the matrix's own ordering: overwrites rhs (n x m) with matrix^-1 rhs. `work`
  /// is scratch of any shape, resized as needed. Thread-safe.
  void solve_in_place(RowMajorBlock& rhs, RowMajorBlock& work) const;

 private:
  Eigen::Index size_ = 0;
  cholmod_common_struct* common_ = nullptr;
  cholmod_factor_struct* factor_ = nullptr;
  std::vector<int> row_supernode_;  // per permuted row, the supernode whose columns hold it
};

}  // namespace spheremesh
