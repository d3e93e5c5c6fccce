// Body of the supernodal solve, included by supernodal_solve_baseline.cpp and
// supernodal_solve_avx2.cpp inside their own namespace (see supernodal_solve_kernel.h).
// Expects Eigen/Core included and SupernodalFactorView declared.

void solve_permuted(const SupernodalFactorView& factor, double* rhs_data, std::ptrdiff_t n,
                    std::ptrdiff_t m, double* below_data, unsigned char* live) {
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  using ConstBlock = Eigen::Map<const Eigen::MatrixXd>;
  Eigen::Map<RowMajor> rhs(rhs_data, n, m);
  Eigen::Map<RowMajor> below(below_data, factor.max_outside, m);
  for (int s = 0; s < factor.supernodes; ++s) live[s] = 0;
  for (std::ptrdiff_t k = 0; k < n; ++k)
    if (!rhs.row(k).isZero(0.0)) live[factor.row_supernode[k]] = 1;

  // Forward: L y = P b. A supernode all of whose rows are still zero has y = 0 there and
  // updates nothing. L is lower triangular, so a supernode only updates later ones: every
  // update, and the mark it leaves, arrives before the supernode is reached.
  for (int s = 0; s < factor.supernodes; ++s) {
    if (!live[s]) continue;
    const int first = factor.super[s], columns = factor.super[s + 1] - first;
    const int height = factor.pi[s + 1] - factor.pi[s], outside = height - columns;
    const ConstBlock block(factor.values + factor.px[s], height, columns);
    auto own = rhs.middleRows(first, columns);
    block.topRows(columns).triangularView<Eigen::Lower>().solveInPlace(own);
    if (outside == 0) continue;
    below.topRows(outside).noalias() = block.bottomRows(outside) * own;
    const int* outside_rows = factor.rows + factor.pi[s] + columns;
    for (int r = 0; r < outside; ++r) {
      rhs.row(outside_rows[r]) -= below.row(r);
      live[factor.row_supernode[outside_rows[r]]] = 1;
    }
  }
  // Backward: L^T x = y, dense (the solution is non-zero everywhere).
  for (int s = factor.supernodes - 1; s >= 0; --s) {
    const int first = factor.super[s], columns = factor.super[s + 1] - first;
    const int height = factor.pi[s + 1] - factor.pi[s], outside = height - columns;
    const ConstBlock block(factor.values + factor.px[s], height, columns);
    auto own = rhs.middleRows(first, columns);
    if (outside > 0) {
      const int* outside_rows = factor.rows + factor.pi[s] + columns;
      for (int r = 0; r < outside; ++r) below.row(r) = rhs.row(outside_rows[r]);
      own.noalias() -= block.bottomRows(outside).transpose() * below.topRows(outside);
    }
    block.topRows(columns).triangularView<Eigen::Lower>().transpose().solveInPlace(own);
  }
}
