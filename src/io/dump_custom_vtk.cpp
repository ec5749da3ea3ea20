#include "io/dump_custom_vtk.h"

#include <fmt/format.h>
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <stdexcept>
#include <string_view>

#include "compute/particle_fields.h"
#include "script/reference.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace servodem::io {

char* put_exact(char* p, double v) { return std::to_chars(p, p + 32, v + 0.0).ptr; }

void append_exact(std::string& out, double v) {
  char buf[32];
  out.append(buf, put_exact(buf, v));
}

namespace {

// LIGGGHTS' order of per-particle fields in custom/vtk output; triples start a vector.
struct Known {
  const char* name;
  const char* vector;  // name of the 3-component array this field starts, or nullptr
};
const Known known_order[] = {
    {"id", nullptr},       {"type", nullptr},   {"mass", nullptr},   {"xu", "xu"},
    {"yu", nullptr},       {"zu", nullptr},     {"ix", "i"},         {"iy", nullptr},
    {"iz", nullptr},       {"vx", "v"},         {"vy", nullptr},     {"vz", nullptr},
    {"fx", "f"},           {"fy", nullptr},     {"fz", nullptr},     {"radius", nullptr},
    {"diameter", nullptr}, {"omegax", "omega"}, {"omegay", nullptr}, {"omegaz", nullptr},
    {"tqx", "tq"},         {"tqy", nullptr},    {"tqz", nullptr},    {"density", nullptr},
};

std::ptrdiff_t find_column(const std::vector<DumpColumn>& columns, const std::string& name) {
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (columns[c].name == name) return static_cast<std::ptrdiff_t>(c);
  return -1;
}

// Written beside and renamed: a full disk never leaves a half-written snapshot.
void write_text_file(const std::string& path, const char* text, std::size_t size) {
  check_writable(path, "dump file");
  write_file_atomically(path, std::string_view(text, size), "dump file", Sync::rename_only);
}

void append(fmt::memory_buffer& b, std::string_view s) { b.append(s.data(), s.data() + s.size()); }

// Rows are written straight into the buffer: room for the longest row, then the real end.
char* room(fmt::memory_buffer& b, std::size_t n) {
  const std::size_t at = b.size();
  b.resize(at + n);
  return b.data() + at;
}
void end_at(fmt::memory_buffer& b, const char* p) {
  b.resize(static_cast<std::size_t>(p - b.data()));
}

// One point-data tuple of array `a` for particle `i`, each value led by `lead` if non-zero.
char* put_tuple(char* p, const VtkArray& a, const std::vector<std::vector<double>>& values,
                std::uint32_t i, char lead) {
  for (std::size_t k = 0; k < a.columns.size(); ++k) {
    if (lead)
      *p++ = lead;
    else if (k)
      *p++ = ' ';
    const double v = values[a.columns[k]][i];
    p = a.integer ? put_int(p, v) : put_exact(p, v);
  }
  *p++ = '\n';
  return p;
}

}  // namespace

std::vector<VtkArray> vtk_arrays_for(const std::vector<DumpColumn>& columns) {
  std::vector<VtkArray> out;
  const std::size_t nknown = std::size(known_order);
  for (std::size_t k = 0; k < nknown; ++k) {
    const std::ptrdiff_t c = find_column(columns, known_order[k].name);
    if (c < 0) continue;
    if (known_order[k].vector && k + 2 < nknown) {
      const std::ptrdiff_t c1 = find_column(columns, known_order[k + 1].name);
      const std::ptrdiff_t c2 = find_column(columns, known_order[k + 2].name);
      if (c1 >= 0 && c2 >= 0) {
        out.push_back({known_order[k].vector,
                       columns[static_cast<std::size_t>(c)].integer,
                       {static_cast<std::size_t>(c), static_cast<std::size_t>(c1),
                        static_cast<std::size_t>(c2)}});
        k += 2;
        continue;
      }
    }
    out.push_back({known_order[k].name,
                   columns[static_cast<std::size_t>(c)].integer,
                   {static_cast<std::size_t>(c)}});
  }
  // c_ and v_ columns in the order written (LIGGGHTS names a variable array without "v_").
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const std::string& n = columns[c].name;
    const auto ref = script::parse_reference(n);
    if (!ref) continue;
    bool seen = false;
    for (const VtkArray& a : out)
      seen = seen || (a.columns.size() == 1 && columns[a.columns[0]].name == n);
    if (seen) continue;
    out.push_back({ref->prefix == 'v' ? n.substr(2) : n, columns[c].integer, {c}});
  }
  return out;
}

DumpCustomVtk::DumpCustomVtk(DumpSettings settings, std::vector<DumpColumn> columns)
    : ParticleDump(std::move(settings), std::move(columns)), index_(settings_.pattern) {
  const auto x = find_column(columns_, "x"), y = find_column(columns_, "y"),
             z = find_column(columns_, "z");
  if (x < 0 || y < 0 || z < 0)
    throw std::invalid_argument("dump custom/vtk needs the x, y and z columns");
  xcol_ = static_cast<std::size_t>(x);
  ycol_ = static_cast<std::size_t>(y);
  zcol_ = static_cast<std::size_t>(z);
  arrays_ = vtk_arrays_for(columns_);
  xml_ = std::filesystem::path(settings_.pattern).extension() == ".vtp";
}

void DumpCustomVtk::write_snapshot(core::Simulation& sim, const std::string& path) {
  gather(sim);
  if (xml_)
    write_xml(path);
  else
    write_legacy(sim, path);
  index_.add(path, sim.time());
}

void DumpCustomVtk::write_legacy(core::Simulation& sim, const std::string& path) {
  const std::size_t n = selected_.size();
  const auto& X = values_[xcol_];
  const auto& Y = values_[ycol_];
  const auto& Z = values_[zcol_];
  text_.clear();
  fmt::format_to(std::back_inserter(text_),
                 "# vtk DataFile Version 3.0\nGenerated by servodem (LIGGGHTS custom/vtk "
                 "layout)\nASCII\nDATASET POLYDATA\n"
                 "POINTS {} double\n",
                 n);
  for (std::uint32_t i : selected_) {
    char* p = room(text_, 3 * 25 + 1);
    p = put_exact(p, X[i]);
    *p++ = ' ';
    p = put_exact(p, Y[i]);
    *p++ = ' ';
    p = put_exact(p, Z[i]);
    *p++ = '\n';
    end_at(text_, p);
  }
  fmt::format_to(std::back_inserter(text_), "VERTICES {} {}\n", n, 2 * n);
  for (std::size_t k = 0; k < n; ++k) {
    char* p = room(text_, 24);
    *p++ = '1';
    *p++ = ' ';
    p = std::to_chars(p, p + 21, k).ptr;
    *p++ = '\n';
    end_at(text_, p);
  }
  fmt::format_to(std::back_inserter(text_), "POINT_DATA {}\n", n);
  if (!arrays_.empty())
    fmt::format_to(std::back_inserter(text_), "FIELD FieldData {}\n", arrays_.size());
  for (const VtkArray& a : arrays_) {
    fmt::format_to(std::back_inserter(text_), "{} {} {} {}\n", a.name, a.columns.size(), n,
                   a.integer ? "int" : "double");
    const std::size_t row_max = 26 * a.columns.size() + 1;
    for (std::uint32_t i : selected_)
      end_at(text_, put_tuple(room(text_, row_max), a, values_, i, 0));
  }
  write_text_file(path, text_.data(), text_.size());
  // The box beside each snapshot, named as LIGGGHTS names it: the '*' of post/x_*.vtk becomes
  // boundingBox_STEP (post/x_boundingBox_800.vtk); a single-file dump gets FILE_boundingBox.vtk.
  std::string box_path;
  if (settings_.pattern.find('*') != std::string::npos) {
    box_path = snapshot_path(settings_.pattern, sim.step, settings_.pad);
    const std::size_t star = settings_.pattern.find('*');
    box_path.insert(star, "boundingBox_");
  } else {
    const std::filesystem::path p(path);
    box_path = (p.parent_path() / (p.stem().string() + "_boundingBox.vtk")).string();
  }
  std::string box =
      "# vtk DataFile Version 3.0\nGenerated by servodem (LIGGGHTS custom/vtk layout)\nASCII\n"
      "DATASET RECTILINEAR_GRID\nDIMENSIONS 2 2 2\n";
  const char* axis[3] = {"X", "Y", "Z"};
  for (int d = 0; d < 3; ++d) {
    box += fmt::format("{}_COORDINATES 2 double\n", axis[d]);
    append_exact(box, sim.box.lo[d]);
    box += ' ';
    append_exact(box, sim.box.hi[d]);
    box += '\n';
  }
  write_text_file(box_path, box.data(), box.size());
}

void DumpCustomVtk::write_xml(const std::string& path) {
  const std::size_t n = selected_.size();
  text_.clear();
  fmt::format_to(
      std::back_inserter(text_),
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" "
      "byte_order=\"LittleEndian\">\n"
      "  <PolyData>\n    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"0\" "
      "NumberOfStrips=\"0\" "
      "NumberOfPolys=\"0\">\n      <PointData>\n",
      n, n);
  for (const VtkArray& a : arrays_) {
    fmt::format_to(
        std::back_inserter(text_),
        "        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"ascii\">\n",
        a.integer ? "Int32" : "Float64", a.name, a.columns.size());
    const std::size_t row_max = 26 * a.columns.size() + 1;
    for (std::uint32_t i : selected_)
      end_at(text_, put_tuple(room(text_, row_max), a, values_, i, ' '));
    append(text_, "        </DataArray>\n");
  }
  append(text_,
         "      </PointData>\n      <Points>\n        <DataArray type=\"Float64\" "
         "NumberOfComponents=\"3\" "
         "format=\"ascii\">\n");
  for (std::uint32_t i : selected_) {
    char* p = room(text_, 3 * 26 + 1);
    *p++ = ' ';
    p = put_exact(p, values_[xcol_][i]);
    *p++ = ' ';
    p = put_exact(p, values_[ycol_][i]);
    *p++ = ' ';
    p = put_exact(p, values_[zcol_][i]);
    *p++ = '\n';
    end_at(text_, p);
  }
  append(text_, "        </DataArray>\n      </Points>\n      <Verts>\n");
  append(text_, "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
  for (std::size_t k = 0; k < n; ++k) {
    char* p = room(text_, 22);
    *p++ = ' ';
    end_at(text_, std::to_chars(p, p + 21, k).ptr);
  }
  append(text_,
         "\n        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" "
         "format=\"ascii\">\n");
  for (std::size_t k = 0; k < n; ++k) {
    char* p = room(text_, 22);
    *p++ = ' ';
    end_at(text_, std::to_chars(p, p + 21, k + 1).ptr);
  }
  append(text_,
         "\n        </DataArray>\n      </Verts>\n    </Piece>\n  </PolyData>\n</VTKFile>\n");
  write_text_file(path, text_.data(), text_.size());
}

std::unique_ptr<Dump> make_dump_custom_vtk(DumpArgs& a) {
  std::vector<std::string> seen;
  std::vector<DumpColumn> columns = read_dump_columns(a, true, seen);
  for (const char* axis : {"x", "y", "z"})
    if (std::find(seen.begin(), seen.end(), axis) == seen.end())
      columns.push_back({axis, false, compute::field_source(axis)});
  const std::string& file = a.file.text;
  const std::string ext = file.size() >= 4 ? file.substr(file.size() - 4) : "";
  if (ext != ".vtk" && ext != ".vtp")
    a.args.fail(
        a.file,
        "dump custom/vtk writes legacy '.vtk' or XML '.vtp' files; name the file accordingly");
  return std::make_unique<DumpCustomVtk>(a.settings, std::move(columns));
}

}  // namespace servodem::io
