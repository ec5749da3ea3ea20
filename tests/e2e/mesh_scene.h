#pragma once
// Helpers for the mesh end-to-end tests: small ASCII STL files generated in the test, the
// material block of the scripts, and number formatting that round-trips doubles.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "e2e_support.h"

namespace mesh_scene {

struct P {
  double x = 0, y = 0, z = 0;
};
using Tri = std::array<P, 3>;

/// A double with 17 significant digits, so the script reads back the same bits.
inline std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

inline std::string stl(const std::vector<Tri>& tris) {
  std::string s = "solid generated\n";
  for (const Tri& t : tris) {
    s += " facet normal 0 0 0\n  outer loop\n";
    for (const P& p : t) s += "   vertex " + num(p.x) + " " + num(p.y) + " " + num(p.z) + "\n";
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid generated\n";
}

/// Grid vertex (i, j) of a flat nx × ny grid over [x0, x1] × [y0, y1] at height z [m].
struct Grid {
  int nx = 1, ny = 1;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1, z = 0;
  P vertex(int i, int j) const { return {x0 + (x1 - x0) * i / nx, y0 + (y1 - y0) * j / ny, z}; }
  /// Two triangles per cell, diagonals alternating like a chessboard so that vertices with
  /// four and with eight triangles both occur. Normals point along +z.
  std::vector<Tri> triangles() const {
    std::vector<Tri> out;
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j) {
        const P a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i + 1, j + 1),
                d = vertex(i, j + 1);
        if ((i + j) % 2 == 0) {
          out.push_back({a, b, c});
          out.push_back({a, c, d});
        } else {
          out.push_back({a, b, d});
          out.push_back({b, c, d});
        }
      }
    return out;
  }
};

/// Material block for `ntypes` types: E 5 MPa, ν 0.45, e 0.4; friction `mu[i][j]` given as
/// the full row-major matrix text.
inline std::string materials(int ntypes, const std::string& mu_matrix) {
  std::string e =
      "fix m3 all property/global coefficientRestitution peratomtypepair " + std::to_string(ntypes);
  std::string y = "fix m1 all property/global youngsModulus peratomtype";
  std::string p = "fix m2 all property/global poissonsRatio peratomtype";
  for (int k = 0; k < ntypes; ++k) {
    y += " 5.e6";
    p += " 0.45";
  }
  for (int k = 0; k < ntypes * ntypes; ++k) e += " 0.4";
  return y + "\n" + p + "\n" + e +
         "\nfix m4 all property/global coefficientFriction peratomtypepair " +
         std::to_string(ntypes) + " " + mu_matrix + "\n";
}

/// The one thermo block of a run that must have succeeded.
inline e2e::ThermoBlock single_block(const e2e::RunResult& r) {
  const auto blocks = e2e::thermo_blocks(r.log);
  return blocks.empty() ? e2e::ThermoBlock{} : blocks.back();
}

/// Column values of one thermo column (empty if the column is missing).
inline std::vector<double> column(const e2e::ThermoBlock& b, const std::string& name) {
  std::vector<double> out;
  const int c = b.column(name);
  if (c < 0) return out;
  for (const auto& row : b.rows) out.push_back(row[static_cast<std::size_t>(c)]);
  return out;
}

/// Largest |a_k − b_k| over two equally long series (infinity if the lengths differ).
inline double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size() || a.empty()) return INFINITY;
  double m = 0;
  for (std::size_t k = 0; k < a.size(); ++k) m = std::max(m, std::abs(a[k] - b[k]));
  return m;
}

inline double max_abs(const std::vector<double>& a) {
  double m = 0;
  for (double v : a) m = std::max(m, std::abs(v));
  return m;
}

}  // namespace mesh_scene
