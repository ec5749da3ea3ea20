// VTK output read back by VTK itself: legacy POLYDATA and XML PolyData particle dumps, the
// bounding box grid, the mesh/vtk UNSTRUCTURED_GRID and its XML PolyData (.vtp), loaded with the
// readers ParaView uses (python3-vtk9). Skipped, with a message, where no Python has the vtk
// module.

#include <doctest/doctest.h>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "e2e_support.h"
#include "scenes.h"

namespace {

// Loads each FILE:CLASS:POINTS:CELLS:ARRAYS argument with VTK's readers and checks the dataset
// class, the counts and the array names with their component counts; prints the sums of the
// x coordinates and of the first array named "id", for a comparison with the text dump. The
// legacy reader reads every SCALARS/VECTORS section, as ParaView's does (mesh/vtk writes
// several, as LIGGGHTS does; VTK's default keeps only the first of each).
const char* checker = R"(import sys, vtk
for arg in sys.argv[1:]:
    path, kind, npts, ncells, arrays = arg.split(':')
    if path.endswith('.vtp'):
        r = vtk.vtkXMLPolyDataReader()
    else:
        r = vtk.vtkGenericDataObjectReader()
        r.ReadAllScalarsOn()
        r.ReadAllVectorsOn()
    r.SetFileName(path)
    r.Update()
    if r.GetErrorCode() != 0:
        sys.exit(f'{path}: reader error {r.GetErrorCode()}')
    d = r.GetOutput()
    if d is None or d.GetClassName() != kind:
        sys.exit(f'{path}: {d.GetClassName() if d else None}, expected {kind}')
    if d.GetNumberOfPoints() != int(npts) or d.GetNumberOfCells() != int(ncells):
        sys.exit(f'{path}: {d.GetNumberOfPoints()} points, {d.GetNumberOfCells()} cells')
    cells = kind == 'vtkUnstructuredGrid' or d.GetCellData().GetNumberOfArrays() > 0
    data = d.GetCellData() if cells else d.GetPointData()
    have = sorted(data.GetArrayName(k) + '/' + str(data.GetArray(k).GetNumberOfComponents())
                  for k in range(data.GetNumberOfArrays()))
    want = sorted(a for a in arrays.split(',') if a)
    if have != want:
        sys.exit(f'{path}: arrays {have}, expected {want}')
    xs = sum(d.GetPoint(k)[0] for k in range(d.GetNumberOfPoints()))
    ids = data.GetArray('id')
    idsum = sum(ids.GetValue(k) for k in range(ids.GetNumberOfTuples())) if ids else 0
    print(f'{path} {xs!r} {idsum}')
)";

const char* plate_stl = R"(solid plate
facet normal 0 0 1
outer loop
vertex -0.05 -0.05 0.001
vertex 0.05 -0.05 0.001
vertex 0.05 0.05 0.001
endloop
endfacet
facet normal 0 0 1
outer loop
vertex -0.05 -0.05 0.001
vertex 0.05 0.05 0.001
vertex -0.05 0.05 0.001
endloop
endfacet
endsolid plate
)";

const std::string scene = R"(atom_style granular
atom_modify map array
boundary f f f
units si
region box block -0.05 0.05 -0.05 0.05 0. 0.15 units box
create_box 1 box
neighbor 0.002 bin
neigh_modify delay 0
)" + scenes::contact_block({.restitution = "0.5"}) +
                          R"(timestep 0.00001
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix plate all mesh/surface file plate.stl type 1
fix floor all wall/gran model hertz tangential history mesh n_meshes 1 meshes plate
region fill block -0.04 0.04 -0.04 0.04 0.002 0.02 units box
fix t1 all particletemplate/sphere 15485863 atom_type 1 density constant 2500 radius constant 0.0025
fix d1 all particledistribution/discrete 15485867 1 t1 1.0
fix ins all insert/pack seed 32452843 distributiontemplate d1 vel constant 0. 0. -0.5 &
    insert_every once overlapcheck yes all_in yes particles_in_region 200 region fill
fix integr all nve/sphere
run 1
dump t all custom 400 post/t*.txt id x
dump l all custom/vtk 400 post/l_*.vtk id type type x y z ix iy iz vx vy vz fx fy fz omegax omegay omegaz radius
dump x all custom/vtk 400 post/x_*.vtp id type x y z vx vy vz radius
dump m all mesh/vtk 400 post/m_*.vtk stress vel area plate
dump mx all mesh/vtk 400 post/mx_*.vtp stress vel id area plate
run 800
)";

std::string python_with_vtk() {
  for (const char* py : {"/usr/bin/python3", "python3"}) {
    const std::string cmd = std::string(py) + " -c 'import vtk' > /dev/null 2>&1";
    if (std::system(cmd.c_str()) == 0) return py;
  }
  return "";
}

}  // namespace

TEST_CASE("VTK's own readers load the particle, box and mesh VTK files") {
  const std::string py = python_with_vtk();
  if (py.empty()) {
    MESSAGE("skipped: no python3 with the vtk module (Debian: apt-get install python3-vtk9)");
    return;
  }
  e2e::TempDir dir;
  dir.write("plate.stl", plate_stl);
  dir.write("in.vtk", scene);
  dir.write("check.py", checker);
  const auto r = e2e::run(dir, {"-in", "in.vtk", "-log", "none"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const std::string cmd =
      "cd '" + dir.path().string() + "' && " + py +
      " check.py post/l_800.vtk:vtkPolyData:200:200:id/1,type/1,i/3,v/3,f/3,omega/3,radius/1 "
      "post/l_boundingBox_800.vtk:vtkRectilinearGrid:8:1: "
      "post/x_800.vtp:vtkPolyData:200:200:id/1,type/1,v/3,radius/1 "
      "post/m_800.vtk:vtkUnstructuredGrid:6:2:normal_stress_average/1,shear_stress_average/1,area/"
      "1,v/3 "
      "post/mx_800.vtp:vtkPolyData:6:2:normal_stress_average/1,shear_stress_average/1,meshid/"
      "1,area/1,v/3 "
      "> vtk.txt 2> vtk.err";
  const int rc = std::system(cmd.c_str());
  REQUIRE_MESSAGE(rc == 0, dir.read("vtk.err"));
  // The sums VTK read equal those of the text dump of the same step (same particles).
  double xs = 0, ids = 0;
  std::istringstream dump(dir.read("post/t800.txt"));
  std::string line;
  for (int k = 0; k < 9; ++k) std::getline(dump, line);
  double id, x;
  while (dump >> id >> x) {
    ids += id;
    xs += x;
  }
  std::istringstream out(dir.read("vtk.txt"));
  std::string path;
  double vx, vid;
  int files = 0;
  while (out >> path >> vx >> vid) {
    ++files;
    if (path == "post/l_800.vtk" || path == "post/x_800.vtp") {
      CHECK(vid == ids);
      CHECK(vx == doctest::Approx(xs).epsilon(1e-5));  // the text dump has 6 digits
    }
  }
  CHECK(files == 5);
}

namespace {

// Parses each FILE:POINTS:POLYS:ARRAYS argument as XML (Python's standard library, no VTK
// needed): a VTKFile of type PolyData with one Piece of those counts, the named CellData
// arrays with their component counts, and every DataArray holding the number of values its
// counts imply. Prints each file's area and meshid values.
const char* xml_checker = R"(import sys, xml.etree.ElementTree as ET
for arg in sys.argv[1:]:
    path, npts, npolys, arrays = arg.split(':')
    root = ET.parse(path).getroot()
    assert root.tag == 'VTKFile' and root.get('type') == 'PolyData', (path, root.attrib)
    pieces = root.findall('PolyData/Piece')
    assert len(pieces) == 1, path
    p = pieces[0]
    n, m = int(p.get('NumberOfPoints')), int(p.get('NumberOfPolys'))
    assert (n, m) == (int(npts), int(npolys)), (path, n, m)
    def values(a):
        return a.text.split() if a.text else []
    have = []
    for a in p.findall('CellData/DataArray'):
        c = int(a.get('NumberOfComponents', '1'))
        assert len(values(a)) == m * c, (path, a.get('Name'), len(values(a)))
        have.append(a.get('Name') + '/' + str(c))
    assert sorted(have) == sorted(arrays.split(',')), (path, have)
    pts = p.find('Points/DataArray')
    assert pts.get('NumberOfComponents') == '3' and len(values(pts)) == 3 * n, path
    conn = p.find("Polys/DataArray[@Name='connectivity']")
    offs = p.find("Polys/DataArray[@Name='offsets']")
    assert [int(v) for v in values(offs)] == [3 * (k + 1) for k in range(m)], path
    assert sorted(int(v) for v in values(conn)) == list(range(n)), path
    cells = {a.get('Name'): values(a) for a in p.findall('CellData/DataArray')}
    print(path, ' '.join(cells.get('area', [])), ' '.join(cells.get('meshid', [])))
)";

}  // namespace

TEST_CASE("dump mesh/vtk to a .vtp name writes VTK XML PolyData, legacy VTK to .vtk") {
  e2e::TempDir dir;
  if (std::system("command -v python3 > /dev/null 2>&1") != 0) {
    MESSAGE("skipped: no python3");
    return;
  }
  dir.write("plate.stl", plate_stl);
  std::string script = scene;
  script.insert(script.rfind("run 800"),
                "dump mi all mesh/vtk 400 post/mi_*.vtp output interpolate stress plate\n");
  dir.write("in.vtk", script);
  dir.write("check.py", xml_checker);
  const auto r = e2e::run(dir, {"-in", "in.vtk", "-log", "none"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const std::string cmd =
      "cd '" + dir.path().string() +
      "' && python3 check.py "
      "post/mx_800.vtp:6:2:normal_stress_average/1,shear_stress_average/1,meshid/1,area/1,v/3 "
      "post/mx_400.vtp:6:2:normal_stress_average/1,shear_stress_average/1,meshid/1,area/1,v/3 "
      "> xml.txt 2> xml.err";
  REQUIRE_MESSAGE(std::system(cmd.c_str()) == 0, dir.read("xml.err"));
  // The plate's two triangles of 0.005 m² (printed with 17 digits, exact on read-back).
  CHECK(dir.read("xml.txt") ==
        "post/mx_800.vtp 0.005000000000000001 0.005000000000000001 0 1\n"
        "post/mx_400.vtp 0.005000000000000001 0.005000000000000001 0 1\n");
  // output interpolate: the same fields as PointData, one value per corner.
  const std::string mi = dir.read("post/mi_800.vtp");
  CHECK(
      mi.find("<PointData>\n        <DataArray type=\"Float64\" Name=\"normal_stress_average\"") !=
      std::string::npos);
  CHECK(mi.find("<CellData>") == std::string::npos);
  // A .vtk name stays legacy; the series index of .vtp files is ParaView's .pvd.
  CHECK(dir.read("post/m_800.vtk").rfind("# vtk DataFile Version", 0) == 0);
  CHECK(dir.exists("post/mx.pvd"));
}
