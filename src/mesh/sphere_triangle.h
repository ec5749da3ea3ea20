#pragma once
// Sphere–triangle contact geometry (spec §7.1) and the mesh neighbour-list candidate test
// (§7.2). Header-only so the wall kernel inlines it: no allocation, no virtual calls, one
// square root only for edge and corner contacts that are within reach.

#include <cmath>

#include "mesh/tri_mesh.h"
#include "util/vec3.h"

namespace servodem::mesh {

/// Distance reported for "no contact" (inactive feature), as LIGGGHTS' LARGE_TRIMESH [m].
inline constexpr double no_contact_distance = 1e6;

/// Tolerance [m] for an edge projection falling beyond the edge's end node.
inline constexpr double edge_end_tolerance = 1e-10;

enum TriangleFeature : int { feature_face = 0, feature_edge = 1, feature_corner = 2 };

struct TriangleContact {
  double distance;    ///< |closest − centre| − R, negative = overlap [m]
  Vec3 delta;         ///< closest point − centre [m]
  double bary[3];     ///< barycentric weights of the closest point (for the wall velocity)
  int feature;        ///< feature_face, feature_edge or feature_corner
  int feature_index;  ///< edge k (corner k → k+1) or corner k; -1 for the face
};

namespace detail {

inline bool finish_point(const Vec3& closest, const Vec3& centre, double radius, double reach,
                         TriangleContact& out) {
  out.delta = closest - centre;
  const double d2 = norm2(out.delta);
  out.distance = std::sqrt(d2) - radius;
  return d2 <= reach * reach;
}

// The helpers read corners with placed_node(): their callers read face(t) first, which places
// the triangle's packed corner 0 (see TriMesh's deferred translation).
inline bool corner_contact(const TriMesh& m, int t, int k, const Vec3& centre, double radius,
                           double reach, TriangleContact& out) {
  out.feature = feature_corner;
  out.feature_index = k;
  if (!m.corner_active(t, k)) {
    out.distance = no_contact_distance;
    return false;
  }
  out.bary[0] = out.bary[1] = out.bary[2] = 0.0;
  out.bary[k] = 1.0;
  return finish_point(m.placed_node(t, k), centre, radius, reach, out);
}

// Point on edge k (unit vector `unit`, length `len` [m]) at distance u [m] from its start
// node (0 ≤ u ≤ length).
inline bool edge_point_contact(const TriMesh& m, int t, int k, const Vec3& unit, double len,
                               double u, const Vec3& centre, double radius, double reach,
                               TriangleContact& out) {
  out.feature = feature_edge;
  out.feature_index = k;
  if (!m.edge_active(t, k)) {
    out.distance = no_contact_distance;
    return false;
  }
  u = u < 0.0 ? 0.0 : (u > len ? len : u);
  const double f = u / len;
  const int k1 = k == 2 ? 0 : k + 1;
  out.bary[k] = 1.0 - f;
  out.bary[k1] = f;
  out.bary[3 - k - k1] = 0.0;
  return finish_point(m.placed_node(t, k) + u * unit, centre, radius, reach, out);
}

// The projection falls outside edge k only: project onto edge k, clamping to its end nodes.
inline bool edge_contact(const TriMesh& m, int t, int k, const Vec3& centre, double radius,
                         double reach, TriangleContact& out) {
  const int k1 = k == 2 ? 0 : k + 1;
  // Inside a flat patch the edge and both its corners are inactive: nothing to find there.
  const unsigned used = (1u << k) | (1u << (3 + k)) | (1u << (3 + k1));
  if ((m.active_bits(t) & used) == 0) {
    out.feature = feature_edge;
    out.feature_index = k;
    out.distance = no_contact_distance;
    return false;
  }
  Vec3 unit;
  double len;
  m.edge(t, k, unit, len);
  const double u = dot(centre - m.placed_node(t, k), unit);
  if (u < -edge_end_tolerance) return corner_contact(m, t, k, centre, radius, reach, out);
  if (u > len + edge_end_tolerance) return corner_contact(m, t, k1, centre, radius, reach, out);
  return edge_point_contact(m, t, k, unit, len, u, centre, radius, reach, out);
}

// The projection is behind corner k. If the corner is obtuse the closest point may lie on
// one of its two edges; the true closest feature decides which active flag applies.
inline bool corner_region(const TriMesh& m, int t, int k, const Vec3& centre, double radius,
                          double reach, TriangleContact& out) {
  const int kprev = k == 0 ? 2 : k - 1;
  if ((m.active_bits(t) & ((1u << k) | (1u << kprev) | (1u << (3 + k)))) == 0) {
    out.feature = feature_corner;
    out.feature_index = k;
    out.distance = no_contact_distance;
    return false;
  }
  if (m.obtuse_corner(t) == k) {
    const Vec3 r = centre - m.placed_node(t, k);
    Vec3 unit_k, unit_prev;
    double len_k, len_prev;
    m.edge(t, k, unit_k, len_k);
    m.edge(t, kprev, unit_prev, len_prev);
    const double u = dot(r, unit_k);      // along edge k, away from corner k
    const double w = -dot(r, unit_prev);  // along edge kprev, away from corner k
    if (u > edge_end_tolerance || w > edge_end_tolerance) {
      if (u >= w) return edge_point_contact(m, t, k, unit_k, len_k, u, centre, radius, reach, out);
      return edge_point_contact(m, t, kprev, unit_prev, len_prev, len_prev - w, centre, radius,
                                reach, out);
    }
  }
  return corner_contact(m, t, k, centre, radius, reach, out);
}

}  // namespace detail

/// Closest point of triangle `tri` to a sphere (centre [m], radius [m]), two-sided.
/// Returns true when the closest feature (face, edge or corner) is active and
/// `out.distance` ≤ `cutoff` [m] (0: touching or overlapping). On false, `out.distance` is
/// either no_contact_distance (inactive feature) or a value > cutoff (possibly only a lower
/// bound: the plane distance), and the other fields are unspecified.
inline bool closest_point(const TriMesh& m, int tri, const Vec3& centre, double radius,
                          TriangleContact& out, double cutoff = 0.0) {
  const TriFace& f = m.face(tri);
  const Vec3 r = centre - f.n0;
  const Vec3& n = f.normal;
  const double s = dot(r, n);  // signed distance from the plane
  const double reach = radius + cutoff;
  if (std::abs(s) > reach) {
    out.distance = std::abs(s) - radius;
    return false;
  }
  const double b1 = dot(r, f.g1);
  const double b2 = dot(r, f.g2);
  const double b0 = 1.0 - b1 - b2;
  const double eps = f.eps;
  const int mask = int(b0 > -eps) | (int(b1 > -eps) << 1) | (int(b2 > -eps) << 2);
  switch (mask) {
    case 3:
      return detail::edge_contact(m, tri, 0, centre, radius, reach, out);
    case 6:
      return detail::edge_contact(m, tri, 1, centre, radius, reach, out);
    case 5:
      return detail::edge_contact(m, tri, 2, centre, radius, reach, out);
    case 1:
      return detail::corner_region(m, tri, 0, centre, radius, reach, out);
    case 2:
      return detail::corner_region(m, tri, 1, centre, radius, reach, out);
    case 4:
      return detail::corner_region(m, tri, 2, centre, radius, reach, out);
    default:
      break;  // 7: face (0 cannot happen: the weights sum to 1)
  }
  out.feature = feature_face;
  out.feature_index = -1;
  out.bary[0] = b0;
  out.bary[1] = b1;
  out.bary[2] = b2;
  out.delta = -s * n;
  out.distance = std::abs(s) - radius;
  return out.distance <= cutoff;
}

/// Edge data of one triangle formed once for many tests (TriMesh forms it when asked).
struct TriangleEdges {
  Vec3 unit[3];    ///< unit vector along edge k
  double len[3];   ///< length of edge k [m]
  Vec3 normal[3];  ///< unit in-plane normal of edge k, out of the triangle
  TriangleEdges(const TriMesh& m, int tri) {
    for (int k = 0; k < 3; ++k) {
      m.edge(tri, k, unit[k], len[k]);
      const Vec3 en = cross(unit[k], m.normal(tri));
      normal[k] = en / norm(en);  // as TriMesh::edge_normal
    }
  }
};

/// Squared distance [m²] from point p [m] to triangle `tri` (face, edges and corners alike,
/// whatever their active flags); `e` its edges.
inline double distance2_to_triangle(const TriMesh& m, int tri, const TriangleEdges& e,
                                    const Vec3& p) {
  const TriFace& f = m.face(tri);
  const Vec3 r = p - f.n0;
  const double s = dot(r, f.normal);
  const double b1 = dot(r, f.g1), b2 = dot(r, f.g2);
  if (b1 >= 0.0 && b2 >= 0.0 && b1 + b2 <= 1.0) return s * s;
  // The closest point lies on the boundary: the nearest of the three edges.
  double best = HUGE_VAL;
  for (int k = 0; k < 3; ++k) {
    const Vec3 q = p - m.placed_node(tri, k);
    const double len = e.len[k];
    double u = dot(q, e.unit[k]);
    u = u < 0.0 ? 0.0 : (u > len ? len : u);
    const double d2 = norm2(q - u * e.unit[k]);
    best = d2 < best ? d2 : best;
  }
  return best;
}

inline double distance2_to_triangle(const TriMesh& m, int tri, const Vec3& p) {
  return distance2_to_triangle(m, tri, TriangleEdges(m, tri), p);
}

/// Mesh neighbour-list candidate test (§7.2): the centre [m] is within `reach` [m] of the
/// triangle (true distance to its face, edges or corners), so closest_point() can find it
/// touching before the centre or the mesh moved `reach` − radius. Cheap plane and in-plane
/// edge rejections come first. The distance is widened by the mesh precision (a face contact
/// accepts a projection that far outside the triangle) and a relative 1e-12 (rounding).
/// reach = r·contact_distance_factor + skin (full skin for a moving mesh, half for a static).
/// `e`: the triangle's edges, formed once for all the particles tested against it.
inline bool near_triangle(const TriMesh& m, int tri, const TriangleEdges& e, const Vec3& centre,
                          double reach) {
  const TriFace& f = m.face(tri);
  if (std::abs(dot(centre - f.n0, f.normal)) > reach) return false;
  for (int k = 0; k < 3; ++k)
    if (dot(centre - m.placed_node(tri, k), e.normal[k]) > reach) return false;
  const double wide = reach * (1.0 + 1e-12) + 2.0 * m.precision();
  return distance2_to_triangle(m, tri, e, centre) <= wide * wide;
}

inline bool near_triangle(const TriMesh& m, int tri, const Vec3& centre, double reach) {
  return near_triangle(m, tri, TriangleEdges(m, tri), centre, reach);
}

}  // namespace servodem::mesh
