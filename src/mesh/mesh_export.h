#pragma once
// Writing meshes for post-processing: STL (ASCII in the LIGGGHTS layout, or binary through
// assimp) for dump mesh/stl, and legacy VTK ASCII unstructured grids with per-triangle data
// for dump mesh/vtk (ParaView opens both).

#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "mesh/tri_mesh.h"
#include "util/vec3.h"

namespace servodem::mesh {

/// Writes `solid LIGGGHTS_STL_EXPORT` … `endsolid LIGGGHTS_STL_EXPORT` with every triangle
/// of every mesh (current node positions [m], the stored facet normal), in mesh order then id
/// order. Coordinates are printed with 17 significant digits so a read-back is exact.
void write_stl_ascii(std::ostream& out, std::span<const TriMesh* const> meshes);

enum class StlFormat { ascii, binary };

/// Writes an STL file (ASCII by hand, binary through assimp's exporter). Throws
/// Error(ErrorKind::io) naming the file when it cannot be written.
void write_stl_file(const std::string& path, std::span<const TriMesh* const> meshes,
                    StlFormat format = StlFormat::ascii);

/// One value per triangle, over all meshes in order (size = total triangle count).
struct CellScalars {
  std::string name;  ///< VTK array name without spaces, e.g. "normal_stress_average"
  std::span<const double> values;
};
struct CellVectors {
  std::string name;  ///< e.g. "v"
  std::span<const Vec3> values;
};

/// Where the per-triangle fields go: CELL_DATA (one value per triangle, `dump mesh/vtk output
/// face`) or POINT_DATA (each triangle's value on its three corner points, `output
/// interpolate`: the corners are not shared, so this is what LIGGGHTS 3.8 writes for it).
enum class VtkData { cells, points };

/// Legacy VTK ASCII: `# vtk DataFile Version 2.0`, `title`, ASCII, DATASET UNSTRUCTURED_GRID,
/// POINTS (3 per triangle), CELLS (`3 i j k`), CELL_TYPES (5), then CELL_DATA (or POINT_DATA)
/// with the given SCALARS (LOOKUP_TABLE default) and VECTORS blocks. Throws
/// std::invalid_argument if a field size differs from the triangle count.
void write_vtk_ascii(std::ostream& out, std::span<const TriMesh* const> meshes,
                     std::span<const CellScalars> scalars = {},
                     std::span<const CellVectors> vectors = {},
                     const std::string& title = "servodem mesh/VTK export",
                     VtkData on = VtkData::cells);

/// The same to a file; throws Error(ErrorKind::io) naming the file when it cannot be written.
void write_vtk_file(const std::string& path, std::span<const TriMesh* const> meshes,
                    std::span<const CellScalars> scalars = {},
                    std::span<const CellVectors> vectors = {},
                    const std::string& title = "servodem mesh/VTK export",
                    VtkData on = VtkData::cells);

/// VTK XML PolyData (`.vtp`, what LIGGGHTS 3.8 writes for that name): one Piece with the
/// triangles as Polys (each with its own 3 points, as in the legacy file), the fields as
/// Float64 DataArrays under CellData (or PointData), ASCII. Throws std::invalid_argument as
/// write_vtk_ascii.
void write_vtp_ascii(std::ostream& out, std::span<const TriMesh* const> meshes,
                     std::span<const CellScalars> scalars = {},
                     std::span<const CellVectors> vectors = {}, VtkData on = VtkData::cells);

/// The same to a file; throws Error(ErrorKind::io) naming the file when it cannot be written.
void write_vtp_file(const std::string& path, std::span<const TriMesh* const> meshes,
                    std::span<const CellScalars> scalars = {},
                    std::span<const CellVectors> vectors = {}, VtkData on = VtkData::cells);

}  // namespace servodem::mesh
