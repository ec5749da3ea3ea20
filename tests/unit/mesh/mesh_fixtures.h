#pragma once
// Small meshes and an independent closest-point reference for the mesh tests.

#include <algorithm>
#include <cmath>
#include <vector>

#include "mesh/tri_mesh.h"
#include "util/vec3.h"

namespace servodem::mesh::testing {

/// Square [0, nx·h] × [0, ny·h] at height z, each cell split along its diagonal into two
/// triangles (counter-clockwise seen from +z). Node coordinates are i·h exactly.
inline std::vector<Vec3> grid_corners(int nx, int ny, double h, double z) {
  std::vector<Vec3> c;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec3 a{i * h, j * h, z}, b{(i + 1) * h, j * h, z}, d{i * h, (j + 1) * h, z},
          e{(i + 1) * h, (j + 1) * h, z};
      c.insert(c.end(), {a, b, e, a, e, d});
    }
  return c;
}

/// Unit cube [0,1]³ with outward normals, 12 triangles.
inline std::vector<Vec3> cube_corners() {
  const Vec3 p[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                     {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                           {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  std::vector<Vec3> c;
  for (const auto& q : quads)
    c.insert(c.end(), {p[q[0]], p[q[1]], p[q[2]], p[q[0]], p[q[2]], p[q[3]]});
  return c;
}

/// Concave fold along the y axis: a floor (z = 0, 0 ≤ x ≤ 1) as triangles 0–1 and a wall
/// (x = 0, 0 ≤ z ≤ 1) as triangles 2–3, 0 ≤ y ≤ 1. The fold edge is edge 2 of 1 and of 3.
inline std::vector<Vec3> fold_corners() {
  return {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0},
          {0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 0, 0}, {0, 1, 1}, {0, 1, 0}};
}

/// Closest point on triangle abc to p, by Voronoi regions (Ericson, Real-Time Collision
/// Detection §5.1.5), written independently of the code under test.
inline Vec3 reference_closest(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + (vb * denom) * ab + (vc * denom) * ac;
}

/// Smallest true distance from p to the mesh surface [m].
inline double reference_distance(const TriMesh& m, const Vec3& p) {
  double best = 1e300;
  for (int t = 0; t < m.size(); ++t)
    best = std::min(best, norm(reference_closest(p, m.node(t, 0), m.node(t, 1), m.node(t, 2)) - p));
  return best;
}

/// Deterministic pseudo-random numbers in [0, 1) (no <random> seeding differences).
struct Lcg {
  unsigned long long s;
  double next() {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return double(s >> 11) * (1.0 / 9007199254740992.0);
  }
};

}  // namespace servodem::mesh::testing
