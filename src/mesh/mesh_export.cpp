#include "mesh/mesh_export.h"

#include <assimp/material.h>
#include <assimp/scene.h>
#include <fmt/format.h>
#include <assimp/Exporter.hpp>

#include <charconv>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "util/atomic_file.h"
#include "util/error.h"

namespace servodem::mesh {

namespace {

// Shortest text that reads back to the same double.
void put(std::string& out, double v) {
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v + 0.0);  // + 0.0: no "-0"
  out.append(buf, end);
}

void put3(std::string& out, const Vec3& v) {
  put(out, v.x);
  out += ' ';
  put(out, v.y);
  out += ' ';
  put(out, v.z);
}

std::size_t total_triangles(std::span<const TriMesh* const> meshes) {
  std::size_t n = 0;
  for (const TriMesh* m : meshes) n += static_cast<std::size_t>(m->size());
  return n;
}

// Written beside and renamed: a full disk never leaves a half-written snapshot.
template <class Write>
void write_file(const std::string& path, Write&& write) {
  std::ostringstream out;
  write(out);
  write_file_atomically(path, std::move(out).str(), "mesh file", Sync::rename_only);
}

}  // namespace

void write_stl_ascii(std::ostream& os, std::span<const TriMesh* const> meshes) {
  std::string out = "solid LIGGGHTS_STL_EXPORT\n";
  for (const TriMesh* m : meshes) {
    for (int t = 0; t < m->size(); ++t) {
      out += "  facet normal ";
      put3(out, m->normal(t));
      out += "\n    outer loop\n";
      for (int k = 0; k < 3; ++k) {
        out += "      vertex ";
        put3(out, m->node(t, k));
        out += '\n';
      }
      out += "    endloop\n  endfacet\n";
    }
    os << out;
    out.clear();
  }
  os << "endsolid LIGGGHTS_STL_EXPORT\n";
}

void write_stl_file(const std::string& path, std::span<const TriMesh* const> meshes,
                    StlFormat format) {
  if (format == StlFormat::ascii) {
    write_file(path, [&](std::ostream& os) { write_stl_ascii(os, meshes); });
    return;
  }
  // One aiMesh holding every triangle, 3 unshared vertices each (as STL stores them).
  const std::size_t n = total_triangles(meshes);
  auto scene = std::make_unique<aiScene>();
  scene->mRootNode = new aiNode();
  scene->mMaterials = new aiMaterial* [1] { new aiMaterial() };
  scene->mNumMaterials = 1;
  scene->mMeshes = new aiMesh* [1] { new aiMesh() };
  scene->mNumMeshes = 1;
  scene->mRootNode->mMeshes = new unsigned[1]{0};
  scene->mRootNode->mNumMeshes = 1;
  aiMesh* mesh = scene->mMeshes[0];
  mesh->mMaterialIndex = 0;
  mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  mesh->mNumVertices = static_cast<unsigned>(3 * n);
  mesh->mVertices = new aiVector3D[3 * n];
  mesh->mNormals = new aiVector3D[3 * n];
  mesh->mNumFaces = static_cast<unsigned>(n);
  mesh->mFaces = new aiFace[n];
  unsigned v = 0, f = 0;
  for (const TriMesh* m : meshes)
    for (int t = 0; t < m->size(); ++t, ++f) {
      aiFace& face = mesh->mFaces[f];
      face.mNumIndices = 3;
      face.mIndices = new unsigned[3];
      const Vec3& nn = m->normal(t);
      for (int k = 0; k < 3; ++k, ++v) {
        const Vec3& p = m->node(t, k);
        mesh->mVertices[v] = aiVector3D(float(p.x), float(p.y), float(p.z));
        mesh->mNormals[v] = aiVector3D(float(nn.x), float(nn.y), float(nn.z));
        face.mIndices[k] = v;
      }
    }
  Assimp::Exporter exporter;
  if (exporter.Export(scene.get(), "stlb", path) != aiReturn_SUCCESS)
    io_error(fmt::format("cannot write mesh file '{}': {}", path, exporter.GetErrorString()));
}

namespace {

// The triangle count, after checking that every field has one value per triangle.
std::size_t checked_triangles(std::span<const TriMesh* const> meshes,
                              std::span<const CellScalars> scalars,
                              std::span<const CellVectors> vectors) {
  const std::size_t n = total_triangles(meshes);
  for (const auto& s : scalars)
    if (s.values.size() != n)
      throw std::invalid_argument(fmt::format("VTK scalars '{}' has {} values for {} triangles",
                                              s.name, s.values.size(), n));
  for (const auto& s : vectors)
    if (s.values.size() != n)
      throw std::invalid_argument(fmt::format("VTK vectors '{}' has {} values for {} triangles",
                                              s.name, s.values.size(), n));
  return n;
}

}  // namespace

void write_vtk_ascii(std::ostream& os, std::span<const TriMesh* const> meshes,
                     std::span<const CellScalars> scalars, std::span<const CellVectors> vectors,
                     const std::string& title, VtkData on) {
  const std::size_t n = checked_triangles(meshes, scalars, vectors);
  std::string out = fmt::format(
      "# vtk DataFile Version 2.0\n{}\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS {} double\n", title,
      3 * n);
  for (const TriMesh* m : meshes)
    for (int t = 0; t < m->size(); ++t)
      for (int k = 0; k < 3; ++k) {
        put3(out, m->node(t, k));
        out += '\n';
      }
  out += fmt::format("CELLS {} {}\n", n, 4 * n);
  for (std::size_t c = 0; c < n; ++c)
    out += fmt::format("3 {} {} {}\n", 3 * c, 3 * c + 1, 3 * c + 2);
  out += fmt::format("CELL_TYPES {}\n", n);
  for (std::size_t c = 0; c < n; ++c) out += "5\n";
  const bool points = on == VtkData::points;
  const int repeat = points ? 3 : 1;  // a triangle's value on each of its corners
  if (!scalars.empty() || !vectors.empty())
    out += fmt::format("{} {}\n", points ? "POINT_DATA" : "CELL_DATA", repeat * n);
  for (const auto& s : scalars) {
    out += fmt::format("SCALARS {} double 1\nLOOKUP_TABLE default\n", s.name);
    for (double x : s.values)
      for (int r = 0; r < repeat; ++r) {
        put(out, x);
        out += '\n';
      }
  }
  for (const auto& s : vectors) {
    out += fmt::format("VECTORS {} double\n", s.name);
    for (const Vec3& x : s.values)
      for (int r = 0; r < repeat; ++r) {
        put3(out, x);
        out += '\n';
      }
  }
  os << out;
}

void write_vtk_file(const std::string& path, std::span<const TriMesh* const> meshes,
                    std::span<const CellScalars> scalars, std::span<const CellVectors> vectors,
                    const std::string& title, VtkData on) {
  write_file(path,
             [&](std::ostream& os) { write_vtk_ascii(os, meshes, scalars, vectors, title, on); });
}

void write_vtp_ascii(std::ostream& os, std::span<const TriMesh* const> meshes,
                     std::span<const CellScalars> scalars, std::span<const CellVectors> vectors,
                     VtkData on) {
  const std::size_t n = checked_triangles(meshes, scalars, vectors);
  const bool points = on == VtkData::points;
  const int repeat = points ? 3 : 1;  // a triangle's value on each of its corners
  std::string out = fmt::format(
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
      "byte_order=\"LittleEndian\">\n  <PolyData>\n    <Piece NumberOfPoints=\"{}\" "
      "NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"{}\">\n"
      "      <{}>\n",
      3 * n, n, points ? "PointData" : "CellData");
  for (const auto& s : scalars) {
    out += fmt::format(
        "        <DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"1\" "
        "format=\"ascii\">\n",
        s.name);
    for (double x : s.values)
      for (int r = 0; r < repeat; ++r) {
        put(out, x);
        out += '\n';
      }
    out += "        </DataArray>\n";
  }
  for (const auto& s : vectors) {
    out += fmt::format(
        "        <DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"3\" "
        "format=\"ascii\">\n",
        s.name);
    for (const Vec3& x : s.values)
      for (int r = 0; r < repeat; ++r) {
        put3(out, x);
        out += '\n';
      }
    out += "        </DataArray>\n";
  }
  out += fmt::format(
      "      </{}>\n      <Points>\n        <DataArray type=\"Float64\" "
      "NumberOfComponents=\"3\" format=\"ascii\">\n",
      points ? "PointData" : "CellData");
  for (const TriMesh* m : meshes)
    for (int t = 0; t < m->size(); ++t)
      for (int k = 0; k < 3; ++k) {
        put3(out, m->node(t, k));
        out += '\n';
      }
  // Each triangle has its own three points, as in the legacy file.
  out +=
      "        </DataArray>\n      </Points>\n      <Polys>\n"
      "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < n; ++c) out += fmt::format("{} {} {}\n", 3 * c, 3 * c + 1, 3 * c + 2);
  out +=
      "        </DataArray>\n"
      "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t c = 0; c < n; ++c) out += fmt::format("{}\n", 3 * c + 3);
  out += "        </DataArray>\n      </Polys>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
  os << out;
}

void write_vtp_file(const std::string& path, std::span<const TriMesh* const> meshes,
                    std::span<const CellScalars> scalars, std::span<const CellVectors> vectors,
                    VtkData on) {
  write_file(path, [&](std::ostream& os) { write_vtp_ascii(os, meshes, scalars, vectors, on); });
}

}  // namespace servodem::mesh
