#include "mesh/mesh_io.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string_view>
#include <unordered_map>

#include "util/error.h"
#include "util/strings.h"

namespace servodem::mesh {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string extension_of(const std::string& path) {
  return lower(std::filesystem::path(path).extension().string());
}

[[noreturn]] void bad_file(const std::string& source, int line, const std::string& what) {
  if (line > 0) io_error(fmt::format("mesh file '{}', line {}: {}", source, line, what));
  io_error(fmt::format("mesh file '{}': {}", source, what));
}

// Whitespace-separated words of one line.
std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

// Calls f(line_number, line) for each physical line ('\n', '\r\n' or '\r' terminated).
template <class F>
void for_each_line(std::string_view text, F&& f) {
  int number = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find_first_of("\r\n", pos);
    if (end == std::string_view::npos) end = text.size();
    if (!f(++number, text.substr(pos, end - pos))) return;
    pos = end;
    if (pos < text.size() && text[pos] == '\r') ++pos;
    if (pos < text.size() && text[pos] == '\n') ++pos;
  }
}

double number_or_fail(std::string_view word, const std::string& source, int line,
                      const char* what) {
  if (auto v = parse_double(word)) return *v;
  bad_file(source, line, fmt::format("expected a number for {}, found '{}'", what, word));
}

// ---- STL ----

// Whether the size is what a binary STL with the triangle count of its header would have.
bool fits_binary_stl(const std::string& bytes) {
  if (bytes.size() < 84) return false;
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  return 84 + 50 * static_cast<std::uint64_t>(n) == bytes.size();
}

// Whether the file starts as ASCII STL: `solid` after blank lines and `#` comment lines (CAD
// exports put a comment block first; LIGGGHTS 3.8 reads such files).
bool starts_as_ascii_stl(const std::string& bytes) {
  std::size_t i = 0;
  for (;;) {
    while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
    if (i >= bytes.size() || bytes[i] != '#') break;
    i = bytes.find_first_of("\r\n", i);
    if (i == std::string::npos) return false;
  }
  return bytes.size() - i >= 5 && lower(bytes.substr(i, 5)) == "solid";
}

TriangleSoup parse_stl_binary(const std::string& bytes, const std::string& source) {
  TriangleSoup soup;
  soup.source = source;
  if (bytes.size() < 84) bad_file(source, 0, "binary STL shorter than its 84-byte header");
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  if (84 + 50 * static_cast<std::uint64_t>(n) > bytes.size())
    bad_file(
        source, 0,
        fmt::format("binary STL announces {} triangles but holds only {} bytes", n, bytes.size()));
  soup.corners.reserve(3 * static_cast<std::size_t>(n));
  for (std::uint32_t t = 0; t < n; ++t) {
    const char* rec = bytes.data() + 84 + 50 * static_cast<std::size_t>(t) + 12;  // skip normal
    for (int k = 0; k < 3; ++k) {
      float v[3];
      std::memcpy(v, rec + 12 * k, 12);
      soup.corners.push_back({double(v[0]), double(v[1]), double(v[2])});
    }
  }
  return soup;
}

TriangleSoup parse_stl_ascii(const std::string& text, const std::string& source) {
  TriangleSoup soup;
  soup.source = source;
  std::vector<Vec3> loop;
  bool in_facet = false, in_solid = false;
  int facet_line = 0;
  for_each_line(text, [&](int line, std::string_view s) {
    const auto w = split_words(s);
    if (w.empty()) return true;
    if (!in_solid && w[0][0] == '#') return true;  // comment lines before `solid`
    const std::string key = lower(std::string(w[0]));
    if (key == "solid") in_solid = true;
    if (key == "solid" || key == "endsolid" || key == "outer") return true;
    if (key == "facet") {
      if (in_facet) bad_file(source, line, "'facet' before the previous 'endfacet'");
      in_facet = true;
      facet_line = line;
      loop.clear();
    } else if (key == "vertex") {
      if (!in_facet) bad_file(source, line, "'vertex' outside a facet");
      if (w.size() != 4)
        bad_file(source, line, fmt::format("'vertex' needs 3 coordinates, found {}", w.size() - 1));
      loop.push_back({number_or_fail(w[1], source, line, "x"),
                      number_or_fail(w[2], source, line, "y"),
                      number_or_fail(w[3], source, line, "z")});
    } else if (key == "endloop") {
      // nothing: the facet ends at endfacet
    } else if (key == "endfacet") {
      if (!in_facet) bad_file(source, line, "'endfacet' without 'facet'");
      if (loop.size() != 3)
        bad_file(source, facet_line, fmt::format("facet has {} vertices, 3 expected", loop.size()));
      soup.corners.insert(soup.corners.end(), loop.begin(), loop.end());
      in_facet = false;
    } else {
      bad_file(source, line, fmt::format("unexpected '{}' in ASCII STL", w[0]));
    }
    return true;
  });
  if (in_facet) bad_file(source, facet_line, "facet not closed by 'endfacet'");
  return soup;
}

// ---- VTK ----

struct Tokens {
  struct Tok {
    std::string_view text;
    int line;
  };
  std::vector<Tok> toks;
  std::size_t pos = 0;
  std::string source;

  bool done() const { return pos >= toks.size(); }
  std::size_t left() const { return toks.size() - pos; }
  // A count from the file, checked against the words that are left: a header that claims
  // 4e9 points in a small file is a bad file, not an allocation of 100 GB.
  std::size_t count(long long n, std::size_t words_each, int line, const char* what) const {
    if (n < 0) bad_file(source, line, fmt::format("negative {} {}", what, n));
    if (static_cast<unsigned long long>(n) > left() / std::max<std::size_t>(words_each, 1))
      bad_file(
          source, line,
          fmt::format("{} {} is more than the file holds ({} numbers follow)", what, n, left()));
    return static_cast<std::size_t>(n);
  }
  int line_here() const { return toks.empty() ? 0 : toks[std::min(pos, toks.size() - 1)].line; }
  const Tok& next(const char* expected) {
    if (done())
      bad_file(source, toks.empty() ? 0 : toks.back().line,
               fmt::format("file ends where {} was expected", expected));
    return toks[pos++];
  }
  std::string_view peek() const { return done() ? std::string_view{} : toks[pos].text; }
  long long integer(const char* what) {
    const Tok& t = next(what);
    if (auto v = parse_integer(t.text)) return *v;
    bad_file(source, t.line, fmt::format("expected an integer for {}, found '{}'", what, t.text));
  }
  double real(const char* what) {
    const Tok& t = next(what);
    return number_or_fail(t.text, source, t.line, what);
  }
};

// Cell lists in either layout: legacy `n size` followed by records `k i1 … ik`, or VTK 5.1
// `nOffsets nConn` followed by `OFFSETS type …` and `CONNECTIVITY type …`.
std::vector<std::vector<long long>> read_cells(Tokens& tk) {
  const int line = tk.line_here();
  const long long a = tk.integer("the cell count");
  const long long b = tk.integer("the cell list size");
  std::vector<std::vector<long long>> cells;
  if (lower(std::string(tk.peek())) == "offsets") {
    tk.next("OFFSETS");
    tk.next("the offsets type");
    std::vector<long long> off(tk.count(a, 1, line, "offset count"));
    for (auto& o : off) o = tk.integer("an offset");
    if (lower(std::string(tk.next("CONNECTIVITY").text)) != "connectivity")
      bad_file(tk.source, tk.toks[tk.pos - 1].line, "expected CONNECTIVITY after the offsets");
    tk.next("the connectivity type");
    std::vector<long long> conn(tk.count(b, 1, line, "connectivity size"));
    for (auto& c : conn) c = tk.integer("a point index");
    for (long long i = 0; i + 1 < a; ++i) {
      const long long lo = off[i], hi = off[i + 1];
      if (lo < 0 || hi < lo || hi > b) bad_file(tk.source, 0, "cell offsets out of range");
      cells.emplace_back(conn.begin() + lo, conn.begin() + hi);
    }
    return cells;
  }
  cells.reserve(tk.count(a, 1, line, "cell count"));
  for (long long i = 0; i < a; ++i) {
    const int cell_line = tk.line_here();
    const long long k = tk.integer("a cell size");
    std::vector<long long> c(tk.count(k, 1, cell_line, "cell size"));
    for (auto& v : c) v = tk.integer("a point index");
    cells.push_back(std::move(c));
  }
  return cells;
}

void skip_numbers(Tokens& tk) {
  while (!tk.done() && parse_double(tk.peek())) ++tk.pos;
}

}  // namespace

TriangleSoup parse_stl(const std::string& bytes, const std::string& source) {
  // Binary only when the file cannot be ASCII: some binary headers start with "solid", so a
  // file that starts as ASCII but does not parse as ASCII is binary if its size fits.
  if (!starts_as_ascii_stl(bytes)) return parse_stl_binary(bytes, source);
  if (!fits_binary_stl(bytes)) return parse_stl_ascii(bytes, source);
  try {
    TriangleSoup ascii = parse_stl_ascii(bytes, source);
    // The whole binary file on one "solid" line parses as ASCII without a facet.
    if (ascii.size() > 0) return ascii;
  } catch (const Error&) {
  }
  return parse_stl_binary(bytes, source);
}

TriangleSoup parse_obj(const std::string& text, const std::string& source) {
  TriangleSoup soup;
  soup.source = source;
  std::vector<Vec3> vertices;
  std::vector<int> face;
  for_each_line(text, [&](int line, std::string_view s) {
    const auto w = split_words(s);
    if (w.empty() || w[0][0] == '#') return true;
    if (w[0] == "v") {
      if (w.size() < 4) bad_file(source, line, "'v' needs 3 coordinates");
      vertices.push_back({number_or_fail(w[1], source, line, "x"),
                          number_or_fail(w[2], source, line, "y"),
                          number_or_fail(w[3], source, line, "z")});
    } else if (w[0] == "f") {
      face.clear();
      for (std::size_t i = 1; i < w.size(); ++i) {
        const std::string_view ref = w[i].substr(0, w[i].find('/'));
        const auto idx = parse_integer(ref);
        if (!idx || *idx == 0)
          bad_file(source, line, fmt::format("bad vertex reference '{}'", w[i]));
        const long long n = static_cast<long long>(vertices.size());
        const long long v = *idx > 0 ? *idx - 1 : n + *idx;
        if (v < 0 || v >= n)
          bad_file(source, line,
                   fmt::format("vertex {} does not exist ({} defined so far)", *idx, n));
        face.push_back(static_cast<int>(v));
      }
      if (face.size() < 3) bad_file(source, line, "a face needs at least 3 vertices");
      for (std::size_t i = 1; i + 1 < face.size(); ++i) {
        soup.corners.push_back(vertices[face[0]]);
        soup.corners.push_back(vertices[face[i]]);
        soup.corners.push_back(vertices[face[i + 1]]);
      }
    }
    return true;  // vn, vt, g, o, s, usemtl, mtllib, l, p: not geometry we use
  });
  return soup;
}

TriangleSoup parse_vtk(const std::string& text, const std::string& source) {
  TriangleSoup soup;
  soup.source = source;
  Tokens tk;
  tk.source = source;
  // Header: version line, title line, then ASCII|BINARY. The title is free text.
  int header_lines = 0;
  bool ascii = false;
  for_each_line(text, [&](int line, std::string_view s) {
    if (header_lines < 3) {
      ++header_lines;
      if (header_lines == 1 && s.find("vtk") == std::string_view::npos)
        bad_file(source, line, "not a legacy VTK file (first line must be '# vtk DataFile …')");
      if (header_lines == 3) {
        const auto w = split_words(s);
        const std::string fmt_word = w.empty() ? "" : lower(std::string(w[0]));
        if (fmt_word == "binary") bad_file(source, line, "binary VTK is not supported; use ASCII");
        if (fmt_word != "ascii")
          bad_file(source, line, "expected 'ASCII' on the third line of a VTK file");
        ascii = true;
      }
      return true;
    }
    for (auto w : split_words(s)) tk.toks.push_back({w, line});
    return true;
  });
  if (!ascii) bad_file(source, 0, "incomplete VTK header");

  std::vector<Vec3> points;
  std::vector<std::vector<long long>> cells;
  std::vector<long long> types;
  std::string dataset;
  bool have_polys = false;
  while (!tk.done()) {
    const auto& t = tk.next("a section");
    const std::string key = lower(std::string(t.text));
    if (key == "dataset") {
      if (!dataset.empty()) bad_file(source, t.line, "a second DATASET line");
      dataset = lower(std::string(tk.next("the dataset type").text));
      if (dataset != "polydata" && dataset != "unstructured_grid")
        bad_file(
            source, t.line,
            fmt::format("DATASET {} is not supported (POLYDATA or UNSTRUCTURED_GRID)", dataset));
    } else if (key == "points") {
      const long long n = tk.integer("the point count");
      tk.next("the point data type");
      points.resize(tk.count(n, 3, t.line, "point count"));
      for (auto& p : points) p = {tk.real("x"), tk.real("y"), tk.real("z")};
    } else if (key == "polygons" || (key == "cells" && dataset == "unstructured_grid")) {
      cells = read_cells(tk);
      have_polys = key == "polygons";
    } else if (key == "vertices" || key == "lines" || key == "triangle_strips") {
      read_cells(tk);
      soup.warnings.push_back(fmt::format("mesh file '{}': {} ignored", source, t.text));
    } else if (key == "cell_types") {
      const long long n = tk.integer("the cell type count");
      types.resize(tk.count(n, 1, t.line, "cell type count"));
      for (auto& c : types) c = tk.integer("a cell type");
    } else if (key == "point_data" || key == "cell_data" || key == "field" || key == "metadata") {
      break;  // attributes follow; the geometry is complete
    } else {
      skip_numbers(tk);  // unknown section: skip its numbers
    }
  }
  if (dataset.empty()) bad_file(source, 0, "no DATASET line");
  // Cell types index the cells unless they came as POLYGONS (found by fuzzing: a second
  // DATASET line once skipped this check).
  if (!have_polys && types.size() != cells.size())
    bad_file(source, 0, fmt::format("{} cells but {} cell types", cells.size(), types.size()));
  int skipped = 0;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const auto& cell = cells[c];
    const bool polygon = have_polys || types[c] == 7;
    if (!(polygon ? cell.size() >= 3 : types[c] == 5 && cell.size() == 3)) {
      ++skipped;
      continue;
    }
    for (long long v : cell)
      if (v < 0 || v >= static_cast<long long>(points.size()))
        bad_file(source, 0,
                 fmt::format("cell {} refers to point {}, but there are {} points", c + 1, v,
                             points.size()));
    for (std::size_t i = 1; i + 1 < cell.size(); ++i) {
      soup.corners.push_back(points[cell[0]]);
      soup.corners.push_back(points[cell[i]]);
      soup.corners.push_back(points[cell[i + 1]]);
    }
  }
  if (skipped > 0)
    soup.warnings.push_back(
        fmt::format("mesh file '{}': {} cell(s) that are not triangles or polygons were ignored",
                    source, skipped));
  return soup;
}

TriangleSoup parse_with_assimp(const std::string& bytes, const std::string& hint,
                               const std::string& source) {
  Assimp::Importer importer;
  // Triangulate only: no vertex joining, no degenerate removal, no sorting, so the file's
  // facets come out in file order (per mesh) and healing stays ours.
  const aiScene* scene =
      importer.ReadFileFromMemory(bytes.data(), bytes.size(), aiProcess_Triangulate, hint.c_str());
  if (!scene || !scene->mRootNode)
    bad_file(source, 0, fmt::format("cannot read it: {}", importer.GetErrorString()));
  TriangleSoup soup;
  soup.source = source;
  // Walk the node tree so that node transforms apply; meshes in node order.
  struct Item {
    const aiNode* node;
    aiMatrix4x4 m;
  };
  std::vector<Item> stack{{scene->mRootNode, scene->mRootNode->mTransformation}};
  int skipped = 0;
  while (!stack.empty()) {
    const Item it = stack.back();
    stack.pop_back();
    for (unsigned i = 0; i < it.node->mNumMeshes; ++i) {
      const aiMesh* mesh = scene->mMeshes[it.node->mMeshes[i]];
      for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
        const aiFace& face = mesh->mFaces[f];
        if (face.mNumIndices != 3) {
          ++skipped;
          continue;
        }
        for (int k = 0; k < 3; ++k) {
          const aiVector3D v = it.m * mesh->mVertices[face.mIndices[k]];
          soup.corners.push_back({double(v.x), double(v.y), double(v.z)});
        }
      }
    }
    for (unsigned c = it.node->mNumChildren; c-- > 0;)  // reversed: first child popped first
      stack.push_back({it.node->mChildren[c], it.m * it.node->mChildren[c]->mTransformation});
  }
  if (skipped > 0)
    soup.warnings.push_back(
        fmt::format("mesh file '{}': {} point or line primitive(s) ignored", source, skipped));
  return soup;
}

TriangleSoup read_mesh_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) io_error(fmt::format("mesh file '{}' not found", path));
  if (std::filesystem::is_directory(path, ec))
    io_error(fmt::format("mesh file '{}' is a directory", path));
  // A device or pipe (/dev/zero) could be read for ever.
  if (!std::filesystem::is_regular_file(path, ec))
    io_error(fmt::format("mesh file '{}' is not a regular file", path));
  std::ifstream in(path, std::ios::binary);
  if (!in) io_error(fmt::format("cannot open mesh file '{}'", path));
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) io_error(fmt::format("cannot read mesh file '{}'", path));
  const std::string bytes = std::move(buf).str();
  const std::string ext = extension_of(path);
  TriangleSoup soup;
  try {
    if (ext == ".stl")
      soup = parse_stl(bytes, path);
    else if (ext == ".obj")
      soup = parse_obj(bytes, path);
    else if (ext == ".vtk")
      soup = parse_vtk(bytes, path);
    else
      soup = parse_with_assimp(bytes, ext.empty() ? "" : ext.substr(1), path);
  } catch (const std::bad_alloc&) {
    io_error(fmt::format("mesh file '{}': out of memory while reading it ({} bytes)", path,
                         bytes.size()));
  }
  if (soup.corners.empty()) io_error(fmt::format("mesh file '{}' contains no triangles", path));
  return soup;
}

void scale_soup(TriangleSoup& soup, double factor) {
  for (Vec3& p : soup.corners) p *= factor;
}

void move_soup(TriangleSoup& soup, const Vec3& d) {
  for (Vec3& p : soup.corners) p += d;
}

void rotate_soup(TriangleSoup& soup, const Vec3& axis, double angle_deg) {
  const double len = norm(axis);
  if (len < 1e-5) setup_error("illegal magnitude of rotation axis");
  // Exact π here; LIGGGHTS converts degrees with 3.14159265.
  const double angle = angle_deg * std::numbers::pi / 180.0;
  const Vec3 a = axis / len;
  for (Vec3& p : soup.corners) p = rotate_point(p, a, Vec3{}, angle);
}

MeshBuild build_mesh(TriangleSoup soup, const MeshBuildOptions& options) {
  const std::string& src = soup.source;
  MeshBuild out;
  out.warnings = std::move(soup.warnings);
  const int n = soup.size();
  if (n == 0) io_error(fmt::format("mesh file '{}' contains no triangles", src));
  const double prec = options.precision;
  int n_nodes = 0;
  const std::vector<int> idx = deduplicate_nodes(soup.corners, prec, n_nodes);
  const char* heal_hint = "; use 'heal auto_remove_duplicates' to remove it";

  std::vector<Vec3> kept;
  std::vector<int> file_index;
  kept.reserve(soup.corners.size());
  file_index.reserve(n);
  // node set of each kept triangle → its file number (for duplicate detection)
  struct Key {
    int a, b, c;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      return (static_cast<std::size_t>(k.a) * 73856093u) ^
             (static_cast<std::size_t>(k.b) * 19349663u) ^
             (static_cast<std::size_t>(k.c) * 83492791u);
    }
  };
  std::unordered_map<Key, int, KeyHash> seen;
  seen.reserve(static_cast<std::size_t>(n));
  const double min_angle_deg = std::acos(options.curvature_cos) * 180.0 / std::numbers::pi;

  for (int t = 0; t < n; ++t) {
    const int number = t + 1;
    const Vec3* p = &soup.corners[3 * static_cast<std::size_t>(t)];
    // degenerate: a short edge, or a height below precision (zero area)
    std::string why;
    double longest = 0.0;
    for (int k = 0; k < 3 && why.empty(); ++k) {
      const double len = norm(p[(k + 1) % 3] - p[k]);
      longest = std::max(longest, len);
      if (len < prec || idx[3 * t + k] == idx[3 * t + (k + 1) % 3])
        why = fmt::format("edge {} is {:g} m long, shorter than the precision {:g} m", k + 1, len,
                          prec);
    }
    if (why.empty()) {
      const double twice_area = norm(cross(p[1] - p[0], p[2] - p[0]));
      if (!(twice_area > prec * longest))
        why = fmt::format("its area is zero (height below the precision {:g} m)", prec);
    }
    if (!why.empty()) {
      if (!options.heal)
        setup_error(fmt::format("mesh file '{}': triangle {} is degenerate: {}{}", src, number, why,
                                heal_hint));
      out.warnings.push_back(
          fmt::format("mesh file '{}': removed degenerate triangle {} ({})", src, number, why));
      continue;
    }
    int a = idx[3 * t], b = idx[3 * t + 1], c = idx[3 * t + 2];
    if (a > b) std::swap(a, b);
    if (b > c) std::swap(b, c);
    if (a > b) std::swap(a, b);
    auto [it, fresh] = seen.try_emplace(Key{a, b, c}, number);
    if (!fresh) {
      if (!options.heal)
        setup_error(fmt::format("mesh file '{}': triangle {} is a duplicate of triangle {}{}", src,
                                number, it->second, heal_hint));
      out.warnings.push_back(
          fmt::format("mesh file '{}': removed triangle {}, a duplicate of triangle {}", src,
                      number, it->second));
      continue;
    }
    // smallest angle against the curvature angle (LIGGGHTS' mesh quality check)
    for (int k = 0; k < 3; ++k) {
      const Vec3 e_out = p[(k + 1) % 3] - p[k], e_in = p[k] - p[(k + 2) % 3];
      const double cos_angle = -dot(e_out, e_in) / (norm(e_out) * norm(e_in));
      if (cos_angle > options.curvature_cos) {
        const std::string msg = fmt::format(
            "mesh file '{}': triangle {} has an angle of {:g}° at corner {}, below the "
            "curvature angle {:g}°",
            src, number, std::acos(std::min(1.0, cos_angle)) * 180.0 / std::numbers::pi, k + 1,
            min_angle_deg);
        if (!options.curvature_tolerant)
          setup_error(msg +
                      "; improve the mesh, lower 'curvature' or use 'curvature_tolerant yes'");
        out.warnings.push_back(msg);
        break;
      }
    }
    kept.insert(kept.end(), p, p + 3);
    file_index.push_back(number);
  }
  if (kept.empty())
    io_error(fmt::format("mesh file '{}' contains no usable triangles after healing", src));
  out.mesh = TriMesh(std::move(kept), prec, options.curvature_cos, std::move(file_index));
  out.mesh.source = src;
  if (out.mesh.overlapping_pairs() > 0)
    out.warnings.push_back(fmt::format(
        "mesh file '{}': {} pair(s) of coplanar triangles share an edge and overlap (but are "
        "not duplicates)",
        src, out.mesh.overlapping_pairs()));
  return out;
}

}  // namespace servodem::mesh
