// Uniform-grid bucket search. Cells are about the size of a segment box (at most ~4 cells per
// segment, so that a curved or sparse surface in a large bounding box does not blow the grid up);
// each segment is listed in every cell its inflated box overlaps, each node looks only in its own
// cell. Grid filling is serial (segment order, so lists are ordered); node queries run in parallel
// in two passes (count, then fill at prefix-summed offsets), so the result is thread-independent.
#include "solver/contact_search.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace valsalva::solver::contact {

namespace {
template <class T>
void grow(std::vector<T>& v, std::size_t n) {
  if (v.size() < n) v.resize(n + n / 4);
}
}  // namespace

template <class F>
void BucketSearch::cells_of_box(const double* b, F&& f) const {
  int lo[3], hi[3];
  for (int c = 0; c < 3; ++c) {
    lo[c] = std::clamp(static_cast<int>(std::floor((b[c] - lo_[c]) / h_)), 0, n_[c] - 1);
    hi[c] = std::clamp(static_cast<int>(std::floor((b[3 + c] - lo_[c]) / h_)), 0, n_[c] - 1);
  }
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i) f(static_cast<std::size_t>(i + n_[0] * (j + static_cast<long>(n_[1]) * k)));
}

long BucketSearch::cell_of(const double p[3]) const {
  int ix[3];
  for (int c = 0; c < 3; ++c) {
    const double u = (p[c] - lo_[c]) / h_;
    if (!(u >= 0) || u >= n_[c] + 1e-9) return -1;  // outside every box (or not finite)
    ix[c] = std::min(static_cast<int>(u), n_[c] - 1);
  }
  return ix[0] + n_[0] * (ix[1] + static_cast<long>(n_[1]) * ix[2]);
}

void BucketSearch::run(const Input& in, int threads) {
  ++searches_;
  const std::size_t ns = in.seg_count, nn = in.node_count;
  grow(box_, 6 * ns);
  grow(start_, nn + 1);
  double glo[3] = {1e300, 1e300, 1e300}, ghi[3] = {-1e300, -1e300, -1e300};
  double extent = 0;
  for (std::size_t j = 0; j < ns; ++j) {
    double* b = &box_[6 * j];
    for (int c = 0; c < 3; ++c) b[c] = 1e300, b[3 + c] = -1e300;
    for (int k = 0; k < 4; ++k) {
      const std::int32_t n = in.seg[j][k];
      const double p[3] = {in.x[n], in.y[n], in.z[n]};
      for (int c = 0; c < 3; ++c) b[c] = std::min(b[c], p[c]), b[3 + c] = std::max(b[3 + c], p[c]);
    }
    double e = 0;
    for (int c = 0; c < 3; ++c) {
      b[c] -= in.inflate[j];
      b[3 + c] += in.inflate[j];
      e = std::max(e, b[3 + c] - b[c]);
      glo[c] = std::min(glo[c], b[c]);
      ghi[c] = std::max(ghi[c], b[3 + c]);
    }
    extent += e;
  }
  // Cell size: the mean box extent, enlarged until the grid has at most ~4 cells per segment.
  h_ = ns ? std::max(extent / static_cast<double>(ns), 1e-300) : 1.0;
  const double max_cells = 4.0 * static_cast<double>(ns) + 64;
  for (;;) {
    double cells = 1;
    for (int c = 0; c < 3; ++c) cells *= std::max(1.0, std::ceil((ghi[c] - glo[c]) / h_));
    if (cells <= max_cells || !std::isfinite(cells)) break;
    h_ *= std::cbrt(cells / max_cells) * 1.01;
  }
  for (int c = 0; c < 3; ++c) {
    lo_[c] = ns ? glo[c] : 0;
    n_[c] = ns ? std::max(1, static_cast<int>(std::ceil((ghi[c] - glo[c]) / h_))) : 1;
  }
  const std::size_t ncell = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
  grow(cell_start_, ncell + 1);
  grow(fill_, ncell);
  std::fill(cell_start_.begin(), cell_start_.begin() + static_cast<long>(ncell + 1), 0u);
  for (std::size_t j = 0; j < ns; ++j) cells_of_box(&box_[6 * j], [&](std::size_t c) { ++cell_start_[c + 1]; });
  for (std::size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
  grow(cell_item_, cell_start_[ncell]);
  std::copy(cell_start_.begin(), cell_start_.begin() + static_cast<long>(ncell), fill_.begin());
  for (std::size_t j = 0; j < ns; ++j)
    cells_of_box(&box_[6 * j], [&](std::size_t c) { cell_item_[fill_[c]++] = static_cast<std::uint32_t>(j); });

  auto visit = [&](std::size_t i, auto&& take) {
    const std::int32_t n = in.nodes[i];
    const double p[3] = {in.x[n], in.y[n], in.z[n]};
    const long c = cell_of(p);
    if (c < 0) return;
    for (std::uint32_t q = cell_start_[c]; q < cell_start_[c + 1]; ++q) {
      const std::uint32_t j = cell_item_[q];
      const double* b = &box_[6 * j];
      if (p[0] < b[0] || p[0] > b[3] || p[1] < b[1] || p[1] > b[4] || p[2] < b[2] || p[2] > b[5]) continue;
      const auto& s = in.seg[j];
      if (s[0] == n || s[1] == n || s[2] == n || s[3] == n) continue;
      take(j);
    }
  };
  const int nt = threads > 0 ? threads : omp_get_max_threads();
  start_[0] = 0;
  nodes_ = nn;
#pragma omp parallel for schedule(static) num_threads(nt) if (nn > 4096)
  for (std::size_t i = 0; i < nn; ++i) {
    std::uint32_t cnt = 0;
    visit(i, [&](std::uint32_t) { ++cnt; });
    start_[i + 1] = cnt;
  }
  for (std::size_t i = 0; i < nn; ++i) start_[i + 1] += start_[i];
  grow(cand_, start_[nn]);
#pragma omp parallel for schedule(static) num_threads(nt) if (nn > 4096)
  for (std::size_t i = 0; i < nn; ++i) {
    std::uint32_t at = start_[i];
    visit(i, [&](std::uint32_t j) { cand_[at++] = j; });
  }
}

}  // namespace valsalva::solver::contact
