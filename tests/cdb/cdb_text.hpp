// Builders for small CDB files in the tests, written the way CDWRITE writes them (fixed-width
// Fortran fields, three-digit exponents in the long format), so that each block form can be tried
// without a corpus file.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace valsalva::cdbtest {

/// v in Fortran Ew.dEe form, right-aligned in `width` characters ("-5.0000000000000E-001").
inline std::string fortran_e(double v, int width, int decimals, int exp_digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*E", decimals, v);
  std::string s(buf);
  std::size_t e = s.find('E');
  std::string mant = s.substr(0, e);
  char sign = s[e + 1];
  int ex = std::stoi(s.substr(e + 2));
  std::string out = fmt::format("{}E{}{:0{}d}", mant, sign, ex, exp_digits);
  return fmt::format("{:>{}}", out, width);
}

struct N {
  long id;
  double x, y, z;
};

/// NBLOCK in the long (3i9,6e21.13e3) or short (3i8,6e16.9) form; the last zero coordinates are
/// left off as MAPDL does when `trim_zeros`.
inline std::string nblock(const std::vector<N>& nodes, bool long_format = true,
                          bool trim_zeros = false, bool n_terminator = true) {
  const int iw = long_format ? 9 : 8, rw = long_format ? 21 : 16, dec = long_format ? 13 : 9;
  const int ed = long_format ? 3 : 2;
  std::string s = fmt::format("NBLOCK,6,SOLID,{:>{}},{:>{}}\n", nodes.size(), iw, nodes.size(), iw);
  s += long_format ? "(3i9,6e21.13e3)\n" : "(3i8,6e16.9)\n";
  for (const N& n : nodes) {
    s += fmt::format("{:>{}}{:>{}}{:>{}}", n.id, iw, 0, iw, 0, iw);
    double c[3] = {n.x, n.y, n.z};
    int last = 3;
    if (trim_zeros)
      while (last > 0 && c[last - 1] == 0) --last;
    for (int k = 0; k < last; ++k) s += fortran_e(c[k], rw, dec, ed);
    s += "\n";
  }
  s += n_terminator ? "N,R5.3,LOC,       -1,\n" : "       -1\n";
  return s;
}

/// Nodes 1..8 of a unit cube (1 2 3 4 the bottom, counter-clockwise seen from above, 5..8 on top)
/// and 9..20 at its centre, stand-ins for mid-side nodes.
inline std::vector<N> unit_cube_nodes() {
  std::vector<N> n = {{1, 0, 0, 0}, {2, 1, 0, 0}, {3, 1, 1, 0}, {4, 0, 1, 0},
                      {5, 0, 0, 1}, {6, 1, 0, 1}, {7, 1, 1, 1}, {8, 0, 1, 1}};
  for (long k = 9; k <= 20; ++k) n.push_back({k, 0.5, 0.5, 0.5});
  return n;
}

/// Corner nodes followed by the first `count` stand-in mid-side nodes 9, 10, ...
inline std::vector<long> with_midside(std::vector<long> corners, long count) {
  for (long k = 0; k < count; ++k) corners.push_back(9 + k);
  return corners;
}

struct E {
  long id;
  int type;
  std::vector<long> nodes;
  int mat = 1, real = 1, sec = 1;
};

/// EBLOCK in the SOLID form with (19i<w>), nodes past the eighth on continuation lines.
inline std::string eblock(const std::vector<E>& elems, int w = 9) {
  std::string s = fmt::format("EBLOCK,19,SOLID,{:>{}},{:>{}}\n({}i{})\n", elems.size(), w,
                              elems.size(), w, 19, w);
  for (const E& e : elems) {
    s += fmt::format("{:>{}}{:>{}}{:>{}}{:>{}}{:>{}}{:>{}}{:>{}}{:>{}}{:>{}}{:>{}}{:>{}}", e.mat, w,
                     e.type, w, e.real, w, e.sec, w, 0, w, 0, w, 0, w, 0, w, e.nodes.size(), w, 0,
                     w, e.id, w);
    for (std::size_t k = 0; k < e.nodes.size(); ++k) {
      if (k >= 8 && (k - 8) % 19 == 0) s += "\n";
      s += fmt::format("{:>{}}", e.nodes[k], w);
    }
    s += "\n";
  }
  s += fmt::format("{:>{}}\n", -1, w);
  return s;
}

/// CMBLOCK with (8i10) rows; `items` as written (negative = range end).
inline std::string cmblock(const std::string& name, const std::string& entity,
                           const std::vector<long>& items) {
  std::string s = fmt::format("CMBLOCK,{:<8},{},{:>8}  ! users component definition\n(8i10)\n",
                              name, entity, items.size());
  for (std::size_t k = 0; k < items.size(); ++k) {
    s += fmt::format("{:>10}", items[k]);
    if (k % 8 == 7 || k + 1 == items.size()) s += "\n";
  }
  return s;
}

}  // namespace valsalva::cdbtest
