// ANSYS -> LS-DYNA node orderings of degenerate and quadratic elements, and solid faces.
#include "parser/cdb/shapes.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace valsalva::cdb {

std::string_view shape_name(SolidShape s) {
  switch (s) {
    case SolidShape::Hex: return "hexahedron";
    case SolidShape::Wedge: return "wedge";
    case SolidShape::Pyramid: return "pyramid";
    case SolidShape::Tet: return "tetrahedron";
    case SolidShape::Irregular: return "irregular degenerate solid";
  }
  return "?";
}

namespace {

bool distinct(std::initializer_list<Id> ids) {
  std::vector<Id> v(ids);
  std::sort(v.begin(), v.end());
  return std::adjacent_find(v.begin(), v.end()) == v.end();
}

/// Corners as ANSYS numbers them (I..P), from the first `count` nodes.
bool corners(const std::vector<Id>& nodes, std::size_t count, std::vector<Id>& out,
             std::string* why) {
  static constexpr char kNames[] = "IJKLMNOP";
  if (nodes.size() < count) {
    if (why) *why = fmt::format("has {} nodes; expected at least {} corner nodes", nodes.size(), count);
    return false;
  }
  out.assign(nodes.begin(), nodes.begin() + static_cast<long>(count));
  for (std::size_t k = 0; k < count; ++k)
    if (out[k] <= 0) {
      if (why) *why = fmt::format("has no corner node {} (0); expected a node number", kNames[k]);
      return false;
    }
  return true;
}

}  // namespace

SolidShape dyna_shape(const std::array<Id, 8>& n) {
  const auto& [a, b, c, d, e, f, g, h] = n;
  if (distinct({a, b, c, d, e, f, g, h})) return SolidShape::Hex;
  if (d == e && e == f && f == g && g == h && distinct({a, b, c, d})) return SolidShape::Tet;
  if (e == f && f == g && g == h && distinct({a, b, c, d, e})) return SolidShape::Pyramid;
  if (e == f && g == h && distinct({a, b, c, d, e, g})) return SolidShape::Wedge;
  return SolidShape::Irregular;
}

std::optional<DynaSolid> dyna_solid(Topology t, const std::vector<Id>& nodes, std::string* why) {
  std::vector<Id> c;
  DynaSolid s;
  if (t == Topology::Tet4 || t == Topology::Tet10) {
    if (!corners(nodes, 4, c, why)) return std::nullopt;
    s.n = {c[0], c[1], c[2], c[3], c[3], c[3], c[3], c[3]};
    s.shape = distinct({c[0], c[1], c[2], c[3]}) ? SolidShape::Tet : SolidShape::Irregular;
    return s;
  }
  if (t != Topology::Hex8 && t != Topology::Hex20) {
    if (why) *why = "is not a solid";
    return std::nullopt;
  }
  if (!corners(nodes, 8, c, why)) return std::nullopt;
  const Id I = c[0], J = c[1], K = c[2], L = c[3], M = c[4], N = c[5], O = c[6], P = c[7];
  if (distinct({I, J, K, L, M, N, O, P})) {
    s.n = {I, J, K, L, M, N, O, P};
    s.shape = SolidShape::Hex;
  } else if (K == L && M == N && N == O && O == P && distinct({I, J, K, M})) {
    s.n = {I, J, K, M, M, M, M, M};  // tet I J K M
    s.shape = SolidShape::Tet;
  } else if (M == N && N == O && O == P && distinct({I, J, K, L, M})) {
    s.n = {I, J, K, L, M, M, M, M};  // pyramid: base I J K L, apex M
    s.shape = SolidShape::Pyramid;
  } else if (K == L && O == P && distinct({I, J, K, M, N, O})) {
    // Prism with triangles I J K (bottom) and M N O (top). LS-DYNA's wedge has the triangles
    // (n1, n2, n5) and (n4, n3, n6) with edges n1-n4, n2-n3, n5-n6; taking the bottom triangle as
    // (J, I, K) keeps the sign of the volume (a positive ANSYS prism stays positive).
    s.n = {J, I, M, N, K, K, O, O};
    s.shape = SolidShape::Wedge;
  } else {
    s.n = {I, J, K, L, M, N, O, P};
    s.shape = dyna_shape(s.n);  // already an LS-DYNA form, or irregular
  }
  return s;
}

std::optional<std::array<Id, 4>> dyna_shell(Topology t, const std::vector<Id>& nodes,
                                            std::string* why) {
  if (t != Topology::Quad4 && t != Topology::Quad8) {
    if (why) *why = "is not a shell";
    return std::nullopt;
  }
  std::vector<Id> c;
  // A 3-node record (a triangle written without its repeated K) is read as I J K K.
  if (nodes.size() == 3) {
    if (!corners(nodes, 3, c, why)) return std::nullopt;
    return std::array<Id, 4>{c[0], c[1], c[2], c[2]};
  }
  if (!corners(nodes, 4, c, why)) return std::nullopt;
  return std::array<Id, 4>{c[0], c[1], c[2], c[3]};
}

std::vector<std::array<Id, 4>> dyna_faces(const DynaSolid& s) {
  const auto& n = s.n;
  std::vector<std::array<Id, 4>> faces;
  if (s.shape == SolidShape::Tet) {
    // n1 n2 n3 counter-clockwise seen from n4 is the positive orientation.
    static constexpr int kTet[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
    for (const auto& f : kTet) faces.push_back({n[f[0]], n[f[1]], n[f[2]], n[f[2]]});
    return faces;
  }
  // Hexahedron faces, outward; faces of wedges and pyramids follow by dropping repeated nodes.
  static constexpr int kHex[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                     {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  for (const auto& f : kHex) {
    std::vector<Id> v;
    for (int k : f)
      if (v.empty() || v.back() != n[k]) v.push_back(n[k]);
    while (v.size() > 1 && v.front() == v.back()) v.pop_back();
    std::vector<Id> sorted = v;
    std::sort(sorted.begin(), sorted.end());
    if (std::unique(sorted.begin(), sorted.end()) - sorted.begin() < 3) continue;  // an edge
    if (v.size() == 3) faces.push_back({v[0], v[1], v[2], v[2]});
    else if (v.size() == 4) faces.push_back({v[0], v[1], v[2], v[3]});
  }
  return faces;
}

}  // namespace valsalva::cdb
