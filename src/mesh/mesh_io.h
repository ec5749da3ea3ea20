#pragma once
// Reading triangle meshes (STL ASCII/binary, OBJ, PLY, OFF… through assimp; legacy VTK by
// hand), the `scale` / `move` / `rotate` keywords of fix mesh/surface, and healing
// (duplicate and degenerate triangles) before a TriMesh is built.
//
// Typical use by fix mesh/surface:
//   TriangleSoup soup = read_mesh_file(path);
//   for each transform keyword in script order: scale_soup / move_soup / rotate_soup
//   MeshBuild built = build_mesh(std::move(soup), options);   // throws on bad triangles
//   for (auto& w : built.warnings) console.warning(w);

#include <string>
#include <vector>

#include "mesh/tri_mesh.h"
#include "util/vec3.h"

namespace servodem::mesh {

/// Triangles as read from a file, before healing and topology.
struct TriangleSoup {
  std::string source;                 ///< file name as given by the user, for messages
  std::vector<Vec3> corners;          ///< 3 per triangle, file order [m]
  std::vector<std::string> warnings;  ///< reader remarks (skipped cells…), passed on by build_mesh

  int size() const { return static_cast<int>(corners.size() / 3); }
};

/// Reads a mesh file, choosing the reader by extension (case-insensitive):
///  - `.stl` (ASCII if it starts with `solid` and parses as ASCII, else binary), `.obj`
///    and `.vtk` are read here in double precision, file order of facets kept;
///  - everything else (PLY, OFF, 3DS…) goes through assimp, triangulated, in mesh order.
///    Assimp in this build stores coordinates as float, which is why the common formats
///    are read by hand: a plane at z = 0.1 must stay at 0.1, not 0.100000001.
/// Normals in the file are ignored (they are recomputed from the vertex order). Throws
/// Error(ErrorKind::io) naming the file if it is missing, unreadable, or holds no triangles.
TriangleSoup read_mesh_file(const std::string& path);

/// STL, ASCII or binary, from memory. `source` names the file in messages.
TriangleSoup parse_stl(const std::string& bytes, const std::string& source);

/// Wavefront OBJ from memory (`v` and `f` records; `f` accepts `i`, `i/t`, `i//n`, `i/t/n`
/// and negative indices; polygons are fan triangulated).
TriangleSoup parse_obj(const std::string& text, const std::string& source);

/// Legacy VTK ASCII: DATASET POLYDATA with POLYGONS (polygons with more than 3 points are fan
/// triangulated), or DATASET UNSTRUCTURED_GRID with triangle cells (type 5; other cell types
/// are skipped). `source` names the file in messages. Throws Error(ErrorKind::io).
TriangleSoup parse_vtk(const std::string& text, const std::string& source);

/// Reads through assimp from memory (used by read_mesh_file and by tests); `hint` is the
/// format extension, e.g. "stl" or "obj".
TriangleSoup parse_with_assimp(const std::string& bytes, const std::string& hint,
                               const std::string& source);

/// `scale s`: multiplies every coordinate by s (about the origin).
void scale_soup(TriangleSoup& soup, double factor);
/// `move dx dy dz`: adds d [m] to every corner.
void move_soup(TriangleSoup& soup, const Vec3& displacement);
/// `rotate axis ax ay az angle deg`: rotates about the axis through the origin (right-hand
/// rule). The axis need not be unit; a length below 1e-5 throws Error(ErrorKind::setup)
/// "illegal magnitude of rotation axis". Degrees are converted with exact π (LIGGGHTS uses
/// 3.14159265, a relative difference of 1e-9 in the angle).
void rotate_soup(TriangleSoup& soup, const Vec3& axis, double angle_deg);

/// Options of fix mesh/surface that shape the built mesh.
struct MeshBuildOptions {
  double precision = default_precision;          ///< node merging distance [m]
  double curvature_cos = default_curvature_cos;  ///< coplanarity threshold, |cos|
  bool heal = false;  ///< `heal auto_remove_duplicates`: drop duplicate and degenerate
                      ///< triangles with a warning instead of failing
  bool curvature_tolerant = false;  ///< a triangle angle below acos(curvature_cos) is a
                                    ///< warning instead of an error
};

struct MeshBuild {
  TriMesh mesh;
  std::vector<std::string> warnings;  ///< for the caller to print, one message each
};

/// Checks and heals the soup, then builds the TriMesh. A degenerate triangle (an edge shorter
/// than `precision`, or zero area) or a duplicate triangle (same node set as an earlier one)
/// throws Error(ErrorKind::setup) naming the file and the 1-based triangle number, unless
/// `heal` is set, in which case it is removed and a warning is returned. A triangle with an
/// angle smaller than the curvature angle throws Error(ErrorKind::setup) unless
/// `curvature_tolerant` (then a warning).
MeshBuild build_mesh(TriangleSoup soup, const MeshBuildOptions& options = {});

}  // namespace servodem::mesh
