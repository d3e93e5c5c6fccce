// Included by leaf_kernels_baseline.cpp and leaf_kernels_isa.inl inside their namespace (see
// leaf_kernels.h); `Eigen` may be renamed by the includer.

namespace {

constexpr int kLanes = 33;  // kWidthDirectionCount
using Lanes = Eigen::Array<float, kLanes, 1>;
using DoubleLanes = Eigen::Array<double, kLanes, 1>;

// The directions by coordinate (directional_width.cpp's, copied in by the includer through
// width_direction_table), so that one vertex's projections are SIMD lanes.
struct DirectionLanes {
  DoubleLanes x, y, z;
};

const DirectionLanes& direction_lanes() {
  static const DirectionLanes lanes = [] {
    DirectionLanes d;
    const double* table = width_direction_table();
    for (int j = 0; j < kLanes; ++j) {
      d.x[j] = table[3 * j];
      d.y[j] = table[3 * j + 1];
      d.z[j] = table[3 * j + 2];
    }
    return d;
  }();
  return lanes;
}

// One triangle's plane, as planes() below computes four of them at a time.
void plane_of(const double* vertices, const int* corner, const double* corner_importance,
              double* plane) {
  using Eigen::Vector3d;
  const Eigen::Map<const Vector3d> x0(vertices + 3 * corner[0]), x1(vertices + 3 * corner[1]),
      x2(vertices + 3 * corner[2]);
  const Vector3d cross = (x1 - x0).cross(x2 - x0);
  const double double_area = cross.norm();
  if (!(double_area > 0.0)) {  // also every triangle with a repeated corner
    const double degenerate[kPlaneDoubles] = {0, 0, 0, 1, 0, 0, 0, 0};
    std::copy(degenerate, degenerate + kPlaneDoubles, plane);
    return;
  }
  const Vector3d normal = cross / double_area;
  plane[0] = normal.x();
  plane[1] = normal.y();
  plane[2] = normal.z();
  plane[3] = 1.0;
  plane[4] = normal.dot((x0 + x1 + x2) / 3.0);
  const double sixth_area = double_area / 6.0;
  for (int k = 0; k < 3; ++k) plane[5 + k] = sixth_area * corner_importance[k];
}

// Four triangles per step, lane by lane the arithmetic of plane_of (Eigen's cross product,
// norm and dot product orders), so that the square root and the seven divisions of each go
// four to an instruction.
void planes(const double* vertices, const int* triangles, const double* corner_importance,
            int begin, int end, double* out) {
  using Quad = Eigen::Array4d;
  int t = begin;
  for (; t + 4 <= end; t += 4) {
    Quad x[3][3];  // corner, coordinate
    Quad importance[3];
    for (int lane = 0; lane < 4; ++lane) {
      const int* corner = triangles + 3 * (t + lane);
      for (int c = 0; c < 3; ++c) {
        for (int d = 0; d < 3; ++d) x[c][d][lane] = vertices[3 * corner[c] + d];
        importance[c][lane] = corner_importance[3 * (t + lane) + c];
      }
    }
    Quad e1[3], e2[3];
    for (int d = 0; d < 3; ++d) {
      e1[d] = x[1][d] - x[0][d];
      e2[d] = x[2][d] - x[0][d];
    }
    const Quad cross[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                           e1[0] * e2[1] - e1[1] * e2[0]};
    const Quad double_area = (cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]).sqrt();
    Quad normal[3], centroid[3];
    for (int d = 0; d < 3; ++d) {
      normal[d] = cross[d] / double_area;
      centroid[d] = (x[0][d] + x[1][d] + x[2][d]) / 3.0;
    }
    const Quad offset = normal[0] * centroid[0] + normal[1] * centroid[1] + normal[2] * centroid[2];
    const Quad sixth_area = double_area / 6.0;
    Quad corner_weight[3];
    for (int k = 0; k < 3; ++k) corner_weight[k] = sixth_area * importance[k];
    for (int lane = 0; lane < 4; ++lane) {
      double* plane = out + kPlaneDoubles * (t + lane);
      if (!(double_area[lane] > 0.0)) {
        plane_of(vertices, triangles + 3 * (t + lane), corner_importance + 3 * (t + lane), plane);
        continue;
      }
      plane[0] = normal[0][lane];
      plane[1] = normal[1][lane];
      plane[2] = normal[2][lane];
      plane[3] = 1.0;
      plane[4] = offset[lane];
      for (int k = 0; k < 3; ++k) plane[5 + k] = corner_weight[k][lane];
    }
  }
  for (; t < end; ++t) {
    plane_of(vertices, triangles + 3 * t, corner_importance + 3 * t, out + kPlaneDoubles * t);
  }
}

// Each projection is (x dx + y dy) + z dz in double (Eigen's order for a 3-vector dot
// product), then rounded to float.
void projections(const double* vertices, int begin, int end, float* out) {
  const DirectionLanes& d = direction_lanes();
  for (int i = begin; i < end; ++i) {
    const double* x = vertices + 3 * i;
    Eigen::Map<Lanes> lanes(out + kLanes * i);
    lanes = (x[0] * d.x + x[1] * d.y + x[2] * d.z).cast<float>();
  }
}

// Projection is linear: the cell corners' projections are averages of the vertices' ones.
// Vertex i's cell has corners i, the midpoints of its edges and the centroids of its triangles.
// A midpoint's projection (p_i + p_j) / 2 grows with p_j, in floating point too, so the
// extreme midpoints are those of the extreme neighbours. The lanes go as 32 (a whole number of
// packets, which Eigen then keeps in registers) plus the last one.
using Head = Eigen::Array<float, kLanes - 1, 1>;
constexpr int kLast = kLanes - 1;

// A triangle's centroid projections, (p_0 + p_1 + p_2) / 3 in corner order, as the head lanes
// and the last one.
struct CentroidLanes {
  Head head;
  float last;
};
CentroidLanes centroid_of(const float* projections, const int* corner) {
  auto head = [&](int vertex) { return Eigen::Map<const Head>(projections + kLanes * vertex); };
  auto last = [&](int vertex) { return projections[kLanes * vertex + kLast]; };
  return {(head(corner[0]) + head(corner[1]) + head(corner[2])) * (1.0f / 3.0f),
          (last(corner[0]) + last(corner[1]) + last(corner[2])) * (1.0f / 3.0f)};
}

// The intervals of vertex i's cell with its triangles' centroids from centroid(t).
template <typename Centroid>
void cell_intervals_with(const LeafMeshView& mesh, const float* projections, int i, float* low_out,
                         float* high_out, const Centroid& centroid) {
  auto head = [&](int vertex) { return Eigen::Map<const Head>(projections + kLanes * vertex); };
  auto last = [&](int vertex) { return projections[kLanes * vertex + kLast]; };
  auto lesser = [](float a, float b) { return a < b ? a : b; };  // as Eigen's min and max
  auto greater = [](float a, float b) { return a > b ? a : b; };
  const Head own = head(i);
  const float own_last = last(i);
  Head low = own, high = own;
  float low_last = own_last, high_last = own_last;
  for (int k = mesh.neighbour_offsets[i]; k < mesh.neighbour_offsets[i + 1]; ++k) {
    const int j = mesh.neighbours[k];
    const auto next = head(j);
    low = low.min(next);
    high = high.max(next);
    low_last = lesser(low_last, last(j));
    high_last = greater(high_last, last(j));
  }
  low = own.min(0.5f * (own + low));
  high = own.max(0.5f * (own + high));
  low_last = lesser(own_last, 0.5f * (own_last + low_last));
  high_last = greater(own_last, 0.5f * (own_last + high_last));
  for (int k = mesh.triangle_offsets[i]; k < mesh.triangle_offsets[i + 1]; ++k) {
    const int t = mesh.vertex_corners[k] / 3;
    centroid(t, [&](const auto& centroid_head, float centroid_last) {
      low = low.min(centroid_head);
      high = high.max(centroid_head);
      low_last = lesser(low_last, centroid_last);
      high_last = greater(high_last, centroid_last);
    });
  }
  Eigen::Map<Head> low_lanes(low_out), high_lanes(high_out);
  low_lanes = low;
  high_lanes = high;
  low_out[kLast] = low_last;
  high_out[kLast] = high_last;
}

void cell_intervals(const LeafMeshView& mesh, const float* projections, int i, float* low_out,
                    float* high_out) {
  cell_intervals_with(mesh, projections, i, low_out, high_out, [&](int t, const auto& use) {
    const CentroidLanes c = centroid_of(projections, mesh.triangles + 3 * t);
    use(c.head, c.last);
  });
}

void centroid_projections(const float* projections, const int* triangles, int begin, int end,
                          float* centroids) {
  for (int t = begin; t < end; ++t) {
    const CentroidLanes c = centroid_of(projections, triangles + 3 * t);
    Eigen::Map<Head>(centroids + kLanes * t) = c.head;
    centroids[kLanes * t + kLast] = c.last;
  }
}

void cell_intervals_from_centroids(const LeafMeshView& mesh, const float* projections,
                                   const float* centroids, int i, float* low_out, float* high_out) {
  cell_intervals_with(mesh, projections, i, low_out, high_out, [&](int t, const auto& use) {
    use(Eigen::Map<const Head>(centroids + kLanes * t), centroids[kLanes * t + kLast]);
  });
}

// The merge of (low, high) with (other_low, other_high) and its width; with kStore, the merge is
// written to (merged_low, merged_high), which may be (low, high).
template <bool kStore>
double merge_and_width(const float* low, const float* high, const float* other_low,
                       const float* other_high, float* merged_low, float* merged_high) {
  const Head head_low = Eigen::Map<const Head>(low).min(Eigen::Map<const Head>(other_low));
  const Head head_high = Eigen::Map<const Head>(high).max(Eigen::Map<const Head>(other_high));
  const float last_low = other_low[kLast] < low[kLast] ? other_low[kLast] : low[kLast];
  const float last_high = other_high[kLast] > high[kLast] ? other_high[kLast] : high[kLast];
  if constexpr (kStore) {
    Eigen::Map<Head> out_low(merged_low), out_high(merged_high);
    out_low = head_low;
    out_high = head_high;
    merged_low[kLast] = last_low;
    merged_high[kLast] = last_high;
  }
  const float smallest = std::min((head_high - head_low).minCoeff(), last_high - last_low);
  return smallest > 0.0f ? smallest : 0.0;
}

double merge_intervals(float* low, float* high, const float* other_low, const float* other_high) {
  return merge_and_width<true>(low, high, other_low, other_high, low, high);
}

double merged_width(const float* low, const float* high, const float* other_low, const float* other_high) {
  return merge_and_width<false>(low, high, other_low, other_high, nullptr, nullptr);
}

// Q_i = sum over its triangles t (in increasing index) of w_{i,t} Q_t, Q_t the plane's SQEM
// (sphere_quadric.h: a_k = 2 nb_i nb_j, b = 2 o nb, c = o^2, nb = (n, 1)), then the point pull.
// Lane by lane, these are the products and sums SphereQuadric::from_plane and operator+= make.
void cell_quadric(const LeafMeshView& mesh, const double* planes, double point_pull, int i,
                  double* quadric) {
  using Eigen::Array4d;
  // Rows of the upper triangle of A as whole packets: a0 = a00..a03; the lanes of a1 and a2
  // past a11..a13 and a22..a23 read the plane's next numbers and are dropped at the end.
  Array4d a0 = Array4d::Zero(), a1 = Array4d::Zero(), a2 = Array4d::Zero(), b = Array4d::Zero();
  double a33 = 0.0, c = 0.0, cell_weight = 0.0;
  for (int k = mesh.triangle_offsets[i]; k < mesh.triangle_offsets[i + 1]; ++k) {
    const int corner = mesh.vertex_corners[k];
    const double* plane = planes + kPlaneDoubles * (corner / 3);
    const double w = plane[5 + corner % 3];
    if (!(w > 0.0)) continue;  // a triangle of zero area
    const Eigen::Map<const Array4d> nb(plane), from_n1(plane + 1), from_n2(plane + 2);
    const double offset = plane[4];
    a0 += w * ((2.0 * nb[0]) * nb);
    a1 += w * ((2.0 * nb[1]) * from_n1);
    a2 += w * ((2.0 * nb[2]) * from_n2);
    a33 += w * 2.0;
    b += w * ((2.0 * offset) * nb);
    c += w * (offset * offset);
    cell_weight += w;
  }
  if (point_pull > 0.0) {
    // SphereQuadric::from_point(x_i, point_pull * cell_weight), added as operator+= does.
    const double weight = point_pull * cell_weight;
    const double* x = mesh.vertices + 3 * i;
    a0[0] += 2.0 * weight;
    a1[0] += 2.0 * weight;
    a2[0] += 2.0 * weight;
    for (int m = 0; m < 3; ++m) b[m] += 2.0 * weight * x[m];
    c += weight * ((x[0] * x[0] + x[1] * x[1]) + x[2] * x[2]);
  }
  for (int m = 0; m < 4; ++m) quadric[m] = a0[m];
  for (int m = 0; m < 3; ++m) quadric[4 + m] = a1[m];
  for (int m = 0; m < 2; ++m) quadric[7 + m] = a2[m];
  quadric[9] = a33;
  for (int m = 0; m < 4; ++m) quadric[10 + m] = b[m];
  quadric[14] = c;
}

// Four doubles, and per lane a mask of all ones or zeros: GCC's vector extensions, which
// compile to one register op per step on AVX (two SSE2 ops on the baseline) and, unlike Eigen's
// bool arrays, to masks without branches.
typedef double FitLane __attribute__((vector_size(32)));
typedef long long FitMask __attribute__((vector_size(32)));

FitLane splat(double x) { return FitLane{x, x, x, x}; }
FitLane lanes_at(const double* lanes) { return FitLane{lanes[0], lanes[1], lanes[2], lanes[3]}; }
FitLane square_root(FitLane x) { return FitLane{std::sqrt(x[0]), std::sqrt(x[1]), std::sqrt(x[2]), std::sqrt(x[3])}; }
int lane_bits(FitMask m) { return int(m[0] & 1) | int(m[1] & 2) | int(m[2] & 4) | int(m[3] & 8); }

// fit_sphere() (sphere_fit.cpp) four lanes at a time on its two common paths, with its
// operations in its order: LDL^T of A, the free solve, the plausibility test, and with r
// clamped to the violated bound the solve with A's leading 3 x 3 factor. A lane whose pivot or
// test fails is left to fit_sphere(): `free_found` and `clamped_found` say which succeeded.
struct LaneFits {
  FitLane free[4];        // the free optimum, x y z r
  FitLane clamped[3];     // the centre with r = bound
  FitLane bound;          // 0 if the free radius is negative, else max_radius
  FitMask free_found;     // A factored and the free optimum plausible
  FitMask inside;         // the free radius within [0, max_radius]
  FitMask clamped_found;  // free_found, not inside, and the clamped centre plausible
};

// `a` is A's upper triangle in SphereQuadric's order (10 lanes), b is b (4).
LaneFits fit_lanes(const FitLane* a, const FitLane* b, FitLane given_radius,
                   const FitLane (&u)[3], const FitLane (&v)[3]) {
  const FitLane zero = splat(0.0);
  const FitLane max_radius = given_radius > zero ? given_radius : zero;  // std::max(0, r)
  FitLane m[4][4];
  for (int i = 0, k = 0; i < 4; ++i)
    for (int j = i; j < 4; ++j, ++k) m[i][j] = m[j][i] = a[k];
  FitLane l[4][4], d[4], inverse_d[4];
  FitMask factored = ~FitMask{};
  for (int j = 0; j < 4; ++j) {
    FitLane pivot = m[j][j];
    for (int k = 0; k < j; ++k) pivot -= l[j][k] * l[j][k] * d[k];
    factored &= pivot > kFitRelativePivot * m[j][j];
    d[j] = pivot;
    inverse_d[j] = 1.0 / pivot;
    for (int i = j + 1; i < 4; ++i) {
      FitLane s = m[i][j];
      for (int k = 0; k < j; ++k) s -= l[i][k] * l[j][k] * d[k];
      l[i][j] = s * inverse_d[j];
    }
  }
  auto solve = [&](int size, const FitLane* rhs, FitLane* x) {
    FitLane y[4];
    for (int i = 0; i < size; ++i) {
      FitLane s = rhs[i];
      for (int k = 0; k < i; ++k) s -= l[i][k] * y[k];
      y[i] = s;
    }
    for (int i = size - 1; i >= 0; --i) {
      FitLane s = y[i] * inverse_d[i];
      for (int k = i + 1; k < size; ++k) s -= l[k][i] * x[k];
      x[i] = s;
    }
  };

  FitLane middle[3], offset[3];
  for (int e = 0; e < 3; ++e) {
    middle[e] = 0.5 * (u[e] + v[e]);
    offset[e] = v[e] - u[e];
  }
  const FitLane span = square_root(offset[0] * offset[0] + offset[1] * offset[1] + offset[2] * offset[2]);
  const FitLane reach = kFitMaxRelativeReach * (span + max_radius) + 1e-300;
  auto plausible = [&](const FitLane* centre) -> FitMask {
    const FitLane dx = centre[0] - middle[0], dy = centre[1] - middle[1], dz = centre[2] - middle[2];
    return dx * dx + dy * dy + dz * dz <= reach * reach;
  };

  LaneFits fits;
  solve(4, b, fits.free);
  fits.free_found = factored & plausible(fits.free);
  fits.inside = (fits.free[3] >= zero) & (fits.free[3] <= max_radius);
  fits.bound = fits.free[3] < zero ? zero : max_radius;
  const FitLane rhs[3] = {b[0] - m[0][3] * fits.bound, b[1] - m[1][3] * fits.bound,
                          b[2] - m[2][3] * fits.bound};
  solve(3, rhs, fits.clamped);
  fits.clamped_found = fits.free_found & ~fits.inside & plausible(fits.clamped);
  return fits;
}

int fit_spheres(const FitLanes& in, double* spheres) {
  FitLane a[10], b[4], u[3], v[3];
  for (int k = 0; k < 10; ++k) a[k] = lanes_at(in.a[k]);
  for (int k = 0; k < 4; ++k) b[k] = lanes_at(in.b[k]);
  for (int e = 0; e < 3; ++e) {
    u[e] = lanes_at(in.u[e]);
    v[e] = lanes_at(in.v[e]);
  }
  const LaneFits fits = fit_lanes(a, b, lanes_at(in.max_radius), u, v);
  const FitMask free_settled = fits.free_found & fits.inside;
  FitLane sphere[4];
  for (int e = 0; e < 3; ++e) sphere[e] = free_settled ? fits.free[e] : fits.clamped[e];
  sphere[3] = free_settled ? fits.free[3] : fits.bound;
  for (int lane = 0; lane < 4; ++lane)
    for (int e = 0; e < 4; ++e) spheres[4 * lane + e] = sphere[e][lane];
  return lane_bits(free_settled | fits.clamped_found);
}

int fit_pairs(const PairFitLanes& in, double* spheres, double* costs) {
  // Lane k's coefficient i of the sum of its two quadrics (the same bits in either order).
  FitLane q[15];
  for (int i = 0; i < 15; ++i) {
    q[i] = FitLane{in.first_quadric[0][i], in.first_quadric[1][i], in.first_quadric[2][i], in.first_quadric[3][i]} +
           FitLane{in.second_quadric[0][i], in.second_quadric[1][i], in.second_quadric[2][i], in.second_quadric[3][i]};
  }
  const FitLane* a = q;  // SphereQuadric's order: a, b, c
  const FitLane* b = q + 10;
  const FitLane c = q[14];
  FitLane u[3], v[3];
  for (int e = 0; e < 3; ++e) {
    u[e] = FitLane{in.first_centre[0][e], in.first_centre[1][e], in.first_centre[2][e], in.first_centre[3][e]};
    v[e] = FitLane{in.second_centre[0][e], in.second_centre[1][e], in.second_centre[2][e], in.second_centre[3][e]};
  }
  const LaneFits fits = fit_lanes(a, b, lanes_at(in.radius_floor), u, v);

  // With the floor as the bound, only answers that a larger bound leaves alone are settled: a
  // free radius within the floor, or a negative one clamped to 0.
  const FitMask free_settled = fits.free_found & fits.inside;
  const FitMask clamped_settled = fits.clamped_found & (fits.free[3] < splat(0.0));
  // At the free optimum A s = b: the cost is c - 1/2 b.s (fit_sphere's expression); with r
  // clamped, SphereQuadric::evaluate's, term by term.
  const FitLane* f = fits.free;
  const FitLane free_cost = c - 0.5 * (b[0] * f[0] + b[1] * f[1] + b[2] * f[2] + b[3] * f[3]);
  const FitLane s[4] = {fits.clamped[0], fits.clamped[1], fits.clamped[2], fits.bound};
  const FitLane quadratic = 0.5 * (a[0] * s[0] * s[0] + a[4] * s[1] * s[1] + a[7] * s[2] * s[2] +
                                   a[9] * s[3] * s[3]) +
                            a[1] * s[0] * s[1] + a[2] * s[0] * s[2] + a[3] * s[0] * s[3] +
                            a[5] * s[1] * s[2] + a[6] * s[1] * s[3] + a[8] * s[2] * s[3];
  const FitLane clamped_cost = quadratic - (b[0] * s[0] + b[1] * s[1] + b[2] * s[2] + b[3] * s[3]) + c;
  const FitLane cost = free_settled ? free_cost : clamped_cost;
  const FitLane zero = splat(0.0);
  const FitLane kept_cost = cost > zero ? cost : zero;  // also NaN to 0, as fit_sphere does
  FitLane sphere[4];
  for (int e = 0; e < 4; ++e) sphere[e] = free_settled ? f[e] : s[e];
  for (int lane = 0; lane < 4; ++lane) {
    for (int e = 0; e < 4; ++e) spheres[4 * lane + e] = sphere[e][lane];
    costs[lane] = kept_cost[lane];
  }
  return lane_bits(free_settled | clamped_settled);
}

}  // namespace

const LeafKernels leaf_kernels = {&planes,
                                  &projections,
                                  &cell_intervals,
                                  &centroid_projections,
                                  &cell_intervals_from_centroids,
                                  &merge_intervals,
                                  &merged_width,
                                  &cell_quadric,
                                  &fit_spheres,
                                  &fit_pairs};
