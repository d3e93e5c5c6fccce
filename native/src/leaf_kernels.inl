// Included by leaf_kernels_baseline.cpp and leaf_kernels_avx2.cpp inside their namespace (see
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
void cell_intervals(const LeafMeshView& mesh, const float* projections, int i, float* low_out,
                    float* high_out) {
  using Head = Eigen::Array<float, kLanes - 1, 1>;
  constexpr int kLast = kLanes - 1;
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
    const int* corner = mesh.triangles + 3 * (mesh.vertex_corners[k] / 3);
    const Head centroid = (head(corner[0]) + head(corner[1]) + head(corner[2])) * (1.0f / 3.0f);
    low = low.min(centroid);
    high = high.max(centroid);
    const float centroid_last = (last(corner[0]) + last(corner[1]) + last(corner[2])) * (1.0f / 3.0f);
    low_last = lesser(low_last, centroid_last);
    high_last = greater(high_last, centroid_last);
  }
  Eigen::Map<Head> low_lanes(low_out), high_lanes(high_out);
  low_lanes = low;
  high_lanes = high;
  low_out[kLast] = low_last;
  high_out[kLast] = high_last;
}

double merge_intervals(float* low, float* high, const float* other_low, const float* other_high) {
  using Head = Eigen::Array<float, kLanes - 1, 1>;
  constexpr int kLast = kLanes - 1;
  Eigen::Map<Head> low_head(low), high_head(high);
  low_head = low_head.min(Eigen::Map<const Head>(other_low));
  high_head = high_head.max(Eigen::Map<const Head>(other_high));
  low[kLast] = other_low[kLast] < low[kLast] ? other_low[kLast] : low[kLast];
  high[kLast] = other_high[kLast] > high[kLast] ? other_high[kLast] : high[kLast];
  const float smallest = std::min((high_head - low_head).minCoeff(), high[kLast] - low[kLast]);
  return smallest > 0.0f ? smallest : 0.0;
}

// Q_i = sum over its triangles t (in increasing index) of w_{i,t} Q_t, Q_t the plane's SQEM
// (sphere_quadric.h: a_k = 2 nb_i nb_j, b = 2 o nb, c = o^2, nb = (n, 1)), then the point pull.
// Lane by lane, these are the products and sums SphereQuadric::from_plane and operator+= make.
void cell_quadric(const LeafMeshView& mesh, const double* planes, double point_pull, int i,
                  double* quadric) {
  using Eigen::Array2d;
  using Eigen::Array4d;
  Array4d a0 = Array4d::Zero(), b = Array4d::Zero();  // a00..a03, b0..b3
  Eigen::Array3d a1 = Eigen::Array3d::Zero();         // a11 a12 a13
  Array2d a2 = Array2d::Zero();                       // a22 a23
  double a33 = 0.0, c = 0.0, cell_weight = 0.0;
  for (int k = mesh.triangle_offsets[i]; k < mesh.triangle_offsets[i + 1]; ++k) {
    const int corner = mesh.vertex_corners[k];
    const double* plane = planes + kPlaneDoubles * (corner / 3);
    const double w = plane[5 + corner % 3];
    if (!(w > 0.0)) continue;  // a triangle of zero area
    const Eigen::Map<const Array4d> nb(plane);
    const double offset = plane[4];
    a0 += w * ((2.0 * nb[0]) * nb);
    a1 += w * ((2.0 * nb[1]) * nb.tail<3>());
    a2 += w * ((2.0 * nb[2]) * nb.tail<2>());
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

}  // namespace

const LeafKernels leaf_kernels = {&projections, &cell_intervals, &merge_intervals, &cell_quadric};
