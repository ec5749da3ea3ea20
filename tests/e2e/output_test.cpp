// Output users look at (issue 7): dumps parse back to the state in memory, headers as
// LIGGGHTS writes them, VTK files with a valid structure, the thermo-only file, fix print, the
// progress line only on a terminal and never in the log, unwritable paths as errors at the line.

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "e2e_support.h"

namespace {

namespace fs = std::filesystem;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

std::vector<double> numbers(const std::string& line) {
  std::vector<double> out;
  std::istringstream in(line);
  double v;
  while (in >> v) out.push_back(v);
  return out;
}

// The servo_plate scene, 200 steps, with the outputs under test.
const char* scene_tail = R"(
dump d1 all custom 100 post/dump*.txt id type x y z vx vy vz radius mass ix
dump_modify d1 sort id
dump d2 all custom/vtk 100 post/x_*.vtk id type type x y z ix iy iz vx vy vz fx fy fz omegax omegay omegaz radius
dump_modify d2 sort id
dump d3 all custom/vtk 200 post/p_*.vtp id x y z vx vy vz
dump d4 all mesh/vtk 100 post/mesh_*.vtk stress vel area servo
dump d5 all mesh/stl 200 post/plate*.stl
variable fz equal f_servo[3]
fix tr all print 50 "$(step) ${fz}" file trace.txt screen no title "# step fz"
thermo_log thermo.txt
run 200
write_data after.data
)";

bool setup_scene(const e2e::TempDir& dir) {
  const std::string shared = e2e::shared_root();
  if (shared.empty()) return false;
  const fs::path scene = fs::path(shared) / "scenes" / "servo_plate";
  std::string script;
  {
    std::ifstream in(scene / "in.servo_plate");
    std::stringstream ss;
    ss << in.rdbuf();
    script = ss.str();
  }
  script = script.substr(0, script.find("run\t\t${nservo}"));
  fs::copy_file(scene / "bed.data", dir.path() / "bed.data");
  fs::copy_file(scene / "plate.stl", dir.path() / "plate.stl");
  dir.write("in.out", script + scene_tail);
  return true;
}

// Atoms of a data file by id: type diameter density x y z (and velocities when present).
struct DataAtom {
  double type, diameter, density, x, y, z, vx = 0, vy = 0, vz = 0;
};
std::map<long, DataAtom> read_data_atoms(const std::string& text) {
  std::map<long, DataAtom> out;
  const auto lines = lines_of(text);
  std::string section;
  for (const auto& l : lines) {
    if (l == "Atoms" || l.rfind("Atoms ", 0) == 0) {
      section = "Atoms";
      continue;
    }
    if (l == "Velocities") {
      section = "Velocities";
      continue;
    }
    const auto v = numbers(l);
    if (section == "Atoms" && v.size() >= 7)
      out[static_cast<long>(v[0])] = {v[1], v[2], v[3], v[4], v[5], v[6]};
    if (section == "Velocities" && v.size() >= 4) {
      auto& a = out[static_cast<long>(v[0])];
      a.vx = v[1], a.vy = v[2], a.vz = v[3];
    }
  }
  return out;
}

// A small reader for legacy VTK POLYDATA as dump custom/vtk writes it; fails the test on any
// structural error (counts, keywords, value counts per array).
struct LegacyVtk {
  std::vector<std::array<double, 3>> points;
  std::map<std::string, std::vector<std::vector<double>>> arrays;
};
LegacyVtk read_legacy_vtk(const std::string& text) {
  LegacyVtk out;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  REQUIRE(line.rfind("# vtk DataFile Version ", 0) == 0);
  std::getline(in, line);  // title
  REQUIRE(line.size() < 256);
  std::getline(in, line);
  REQUIRE(line == "ASCII");
  std::getline(in, line);
  REQUIRE(line == "DATASET POLYDATA");
  std::string kw, type;
  std::size_t n = 0, size = 0;
  in >> kw >> n >> type;
  REQUIRE(kw == "POINTS");
  REQUIRE((type == "double" || type == "float"));
  out.points.resize(n);
  for (auto& p : out.points) REQUIRE(static_cast<bool>(in >> p[0] >> p[1] >> p[2]));
  in >> kw >> n >> size;
  REQUIRE(kw == "VERTICES");
  REQUIRE(n == out.points.size());
  REQUIRE(size == 2 * n);
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t one = 0, index = 0;
    REQUIRE(static_cast<bool>(in >> one >> index));
    REQUIRE(one == 1);
    REQUIRE(index == k);
  }
  in >> kw >> n;
  REQUIRE(kw == "POINT_DATA");
  REQUIRE(n == out.points.size());
  std::size_t narrays = 0;
  in >> kw >> type >> narrays;
  REQUIRE(kw == "FIELD");
  for (std::size_t a = 0; a < narrays; ++a) {
    std::string name;
    std::size_t ncomp = 0, ntuples = 0;
    REQUIRE(static_cast<bool>(in >> name >> ncomp >> ntuples >> type));
    REQUIRE(ntuples == out.points.size());
    REQUIRE((type == "int" || type == "double"));
    auto& values = out.arrays[name];
    values.assign(ncomp, std::vector<double>(ntuples));
    for (std::size_t t = 0; t < ntuples; ++t)
      for (std::size_t c = 0; c < ncomp; ++c) REQUIRE(static_cast<bool>(in >> values[c][t]));
  }
  REQUIRE_FALSE(static_cast<bool>(in >> kw));  // nothing after the last array
  return out;
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("dumps, VTK, thermo_log and fix print on the servo_plate scene") {
  e2e::TempDir dir;
  if (!setup_scene(dir)) return;
  const auto r = e2e::run(dir, {"-in", "in.out"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);

  SUBCASE("dump custom: LIGGGHTS' header and values that parse back to the state") {
    const std::string d0 = dir.read("post/dump0.txt");
    const std::string header =
        "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2500\nITEM: BOX BOUNDS ff ff ff\n-0.05 "
        "0.05\n-0.05 0.05\n0 0.12\n"
        "ITEM: ATOMS id type x y z vx vy vz radius mass ix \n";
    CHECK(d0.substr(0, header.size()) == header);
    CHECK(dir.exists("post/dump100.txt"));
    const auto initial = read_data_atoms(dir.read("bed.data"));
    const auto final_state = read_data_atoms(dir.read("after.data"));
    for (const auto& [file, state] :
         {std::pair{"post/dump0.txt", &initial}, std::pair{"post/dump200.txt", &final_state}}) {
      const auto lines = lines_of(dir.read(file));
      REQUIRE(lines.size() == 9 + 2500);
      long previous = 0;
      for (std::size_t k = 9; k < lines.size(); ++k) {
        REQUIRE(lines[k].back() == ' ');  // LIGGGHTS ends every value with a space
        const auto v = numbers(lines[k]);
        REQUIRE(v.size() == 11);
        const long id = static_cast<long>(v[0]);
        REQUIRE(id > previous);  // dump_modify sort id
        previous = id;
        const DataAtom& a = state->at(id);
        const double tol = 1e-5;  // %g keeps 6 significant digits
        CHECK(v[1] == a.type);
        CHECK(v[2] == doctest::Approx(a.x).epsilon(tol));
        CHECK(v[3] == doctest::Approx(a.y).epsilon(tol));
        CHECK(v[4] == doctest::Approx(a.z).epsilon(tol));
        CHECK(v[8] == doctest::Approx(a.diameter / 2).epsilon(tol));
        CHECK(v[9] == doctest::Approx(a.density * 4.18879020478639 * std::pow(a.diameter / 2, 3))
                          .epsilon(tol));
        CHECK(v[10] == 0);
        if (state == &final_state) CHECK(v[7] == doctest::Approx(a.vz).epsilon(tol).scale(1e-12));
      }
    }
  }

  SUBCASE("dump custom/vtk: a valid legacy POLYDATA with exact positions and LIGGGHTS' arrays") {
    const LegacyVtk vtk = read_legacy_vtk(dir.read("post/x_200.vtk"));
    REQUIRE(vtk.points.size() == 2500);
    std::vector<std::string> names;
    for (const auto& [name, v] : vtk.arrays) names.push_back(name);
    CHECK(names == std::vector<std::string>{"f", "i", "id", "omega", "radius", "type", "v"});
    CHECK(vtk.arrays.at("v").size() == 3);
    const auto state = read_data_atoms(dir.read("after.data"));
    for (std::size_t k = 0; k < vtk.points.size(); ++k) {
      const DataAtom& a = state.at(static_cast<long>(vtk.arrays.at("id")[0][k]));
      CHECK(vtk.points[k][0] == doctest::Approx(a.x).epsilon(1e-15));
      CHECK(vtk.points[k][2] == doctest::Approx(a.z).epsilon(1e-15));
    }
    const std::string box = dir.read("post/x_boundingBox_200.vtk");
    CHECK(box.find(
              "DATASET RECTILINEAR_GRID\nDIMENSIONS 2 2 2\nX_COORDINATES 2 double\n-0.05 0.05\n") !=
          std::string::npos);
    const std::string series = dir.read("post/x.vtk.series");
    CHECK(series.find("{ \"name\" : \"x_100.vtk\", \"time\" : 0.002 }") != std::string::npos);
  }

  SUBCASE("dump custom/vtk .vtp and the .pvd collection") {
    const std::string vtp = dir.read("post/p_200.vtp");
    CHECK(vtp.find("<Piece NumberOfPoints=\"2500\" NumberOfVerts=\"2500\"") != std::string::npos);
    CHECK(count_of(vtp, "<DataArray") == count_of(vtp, "</DataArray>"));
    CHECK(count_of(vtp, "<DataArray") == 5);  // id, v, points, connectivity, offsets
    CHECK(vtp.find("Name=\"v\" NumberOfComponents=\"3\"") != std::string::npos);
    const std::string pvd = dir.read("post/p.pvd");
    CHECK(count_of(pvd, "<DataSet ") == 2);
    CHECK(pvd.find("file=\"p_200.vtp\"") != std::string::npos);
  }

  SUBCASE("dump mesh/vtk and mesh/stl") {
    const std::string m = dir.read("post/mesh_200.vtk");
    CHECK(m.find("DATASET UNSTRUCTURED_GRID") != std::string::npos);
    CHECK(m.find("SCALARS normal_stress_average double 1") != std::string::npos);
    CHECK(m.find("VECTORS v double") != std::string::npos);
    CHECK(dir.exists("post/mesh.vtk.series"));
    const std::string stl = dir.read("post/plate200.stl");
    CHECK(stl.rfind("solid LIGGGHTS_STL_EXPORT", 0) == 0);
  }

  SUBCASE("thermo_log rows are the log's rows") {
    const auto rows = e2e::thermo_row_lines(r.log);
    const auto file = lines_of(dir.read("thermo.txt"));
    REQUIRE(file.size() == rows.size() + 1);
    CHECK(file[0].find("Step") != std::string::npos);
    for (std::size_t k = 0; k < rows.size(); ++k) CHECK(file[k + 1] == rows[k]);
  }

  SUBCASE("fix print: title, then the text substituted every N steps") {
    const auto lines = lines_of(dir.read("trace.txt"));
    REQUIRE(lines.size() == 5);
    CHECK(lines[0] == "# step fz");
    CHECK(lines[1] == "50 0");
    CHECK(lines[4].rfind("200 ", 0) == 0);
    CHECK(r.log.find("50 0\n") == std::string::npos);  // kept out of the log
  }
}

TEST_CASE("an unwritable dump path is an error at the dump line") {
  e2e::TempDir dir;
  dir.write(
      "in.bad",
      "region b block 0 1 0 1 0 1\ncreate_box 1 b\ndump d all custom 1 /proc/nope/x.txt id\n");
  const auto r = e2e::run(dir, {"-in", "in.bad"});
  CHECK(r.exit_code == 5);
  CHECK(r.err ==
        "in.bad:3:21: error: cannot write dump file '/proc/nope/x.txt': cannot create folder "
        "'/proc/nope': No such "
        "file or directory\ndump d all custom 1 /proc/nope/x.txt id\n                    "
        "^~~~~~~~~~~~~~~~\n");
  dir.write("in.bad2",
            "region b block 0 1 0 1 0 1\ncreate_box 1 b\ndump d all custom 1 x.txt id tq\n");
  const auto r2 = e2e::run(dir, {"-in", "in.bad2"});
  CHECK(r2.exit_code == 2);
  CHECK(r2.err ==
        "in.bad2:3:30: error: unknown dump custom field 'tq', did you mean 'tqx'?\n"
        "dump d all custom 1 x.txt id tq\n                             ^~\n");
}

TEST_CASE("the progress line shows on a terminal only, never in the log") {
  e2e::TempDir dir;
  if (!setup_scene(dir)) return;
  if (std::system("command -v script > /dev/null 2>&1") != 0) return;
  const std::string cmd = "cd '" + dir.path().string() +
                          "' && SERVODEM_PROGRESS_DELAY=0 script -q -e -c '" + e2e::binary() +
                          " -in in.out -log log.tty' /dev/null > tty.txt 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  const std::string tty = dir.read("tty.txt");
  CHECK(tty.find("particle-steps/s") != std::string::npos);
  CHECK(tty.find("step 1/200") != std::string::npos);
  CHECK(dir.read("log.tty").find("particle-steps/s") == std::string::npos);
  // Not a terminal: no progress line at all.
  const auto plain = e2e::run(dir, {"-in", "in.out"});
  CHECK(plain.err.find("particle-steps/s") == std::string::npos);
  CHECK(plain.out.find("particle-steps/s") == std::string::npos);
}
