// Benchmark: a bed of 10 000 spheres on a floor mesh of 10 000 triangles versus the same bed on
// a primitive plane. Prints the cost per particle-step of both (from servodem's own "Cost ="
// line of the timed run) and their ratio; the mesh floor should cost less than twice the plane.
//
//   mesh_floor_bench [steps] [repeats]      (defaults 2000 and 3; the median is reported)
// SERVODEM_BENCH_KEEP=1 keeps the generated scripts and logs (for profiling).
#include <unistd.h>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

constexpr int nx = 50, ny = 50, layers = 4;  // 10 000 particles
constexpr double radius = 0.001, spacing = 0.00205, half = 0.5 * nx * spacing;

void write_data(const fs::path& file) {
  std::ofstream out(file);
  out << "mesh floor benchmark bed\n\n" << nx * ny * layers << " atoms\n1 atom types\n\n";
  out << num(-half) << " " << num(half) << " xlo xhi\n"
      << num(-half) << " " << num(half) << " ylo yhi\n";
  out << "-0.001 0.02 zlo zhi\n\nAtoms\n\n";
  int id = 0;
  unsigned state = 7u;
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        state = state * 1103515245u + 12345u;
        const double jitter = 0.00002 * (((state >> 8) % 1000) / 1000.0 - 0.5);
        out << ++id << " 1 " << num(2 * radius) << " 2500 "
            << num(-half + spacing * (i + 0.5) + jitter) << " " << num(-half + spacing * (j + 0.5))
            << " " << num(radius + 0.00001 + spacing * k) << " 0 0 0\n";
      }
}

// 50 x 100 cells of two triangles over the box floor.
void write_floor(const fs::path& file) {
  std::ofstream out(file);
  out << "solid floor\n";
  const int cx = 50, cy = 100;
  auto vx = [](int i) { return -half + 2 * half * i / cx; };
  auto vy = [](int j) { return -half + 2 * half * j / cy; };
  auto vertex = [&](double x, double y) {
    out << "   vertex " << num(x) << " " << num(y) << " 0\n";
  };
  for (int i = 0; i < cx; ++i)
    for (int j = 0; j < cy; ++j) {
      for (int t = 0; t < 2; ++t) {
        out << " facet normal 0 0 1\n  outer loop\n";
        vertex(vx(i), vy(j));
        if (t == 0) {
          vertex(vx(i + 1), vy(j));
          vertex(vx(i + 1), vy(j + 1));
        } else {
          vertex(vx(i + 1), vy(j + 1));
          vertex(vx(i), vy(j + 1));
        }
        out << "  endloop\n endfacet\n";
      }
    }
  out << "endsolid floor\n";
}

std::string script(bool mesh, int steps) {
  const std::string model = "model hertz tangential history";
  std::string s = R"(units si
atom_style granular
atom_modify map array
boundary f f f
newton off
read_data bed.data
fix m1 all property/global youngsModulus peratomtype 5.e6
fix m2 all property/global poissonsRatio peratomtype 0.45
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.4
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
)";
  s += "pair_style gran " + model +
       "\npair_coeff * *\ntimestep 1e-5\nneighbor 0.0005 bin\nneigh_modify delay 0\n";
  s += "fix grav all gravity 9.81 vector 0 0 -1\n";
  const char* sides[4] = {"xplane", "xplane", "yplane", "yplane"};
  for (int k = 0; k < 4; ++k)
    s += "fix side" + std::to_string(k) + " all wall/gran " + model + " primitive type 1 " +
         sides[k] + " " + num(k % 2 ? half : -half) + "\n";
  if (mesh) {
    s += "fix floor all mesh/surface file floor.stl type 1\n";
    s += "fix bottom all wall/gran " + model + " mesh n_meshes 1 meshes floor\n";
  } else {
    s += "fix bottom all wall/gran " + model + " primitive type 1 zplane 0.0\n";
  }
  s += "fix integ all nve/sphere\nthermo 1000\nrun 1000\n";  // settle: not timed
  s += "run " + std::to_string(steps) + "\n";
  return s;
}

// The cost per particle-step of the last run in a log [ns].
double last_cost(const fs::path& log) {
  std::ifstream in(log);
  std::string line;
  double cost = -1;
  while (std::getline(in, line)) {
    const auto at = line.find("Cost = ");
    if (at != std::string::npos) cost = std::atof(line.c_str() + at + 7);
  }
  return cost;
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 2000;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
  const fs::path dir =
      fs::temp_directory_path() / ("servodem_mesh_bench_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  write_data(dir / "bed.data");
  write_floor(dir / "floor.stl");
  double median[2] = {0, 0};
  for (int mesh = 0; mesh < 2; ++mesh) {
    const std::string name = mesh ? "in.mesh" : "in.plane";
    std::ofstream(dir / name) << script(mesh != 0, steps);
    std::vector<double> costs;
    for (int r = 0; r < repeats; ++r) {
      const std::string cmd = "cd '" + dir.string() + "' && '" SERVODEM_BINARY "' -in " + name +
                              " -log log." + name + " -screen none";
      if (std::system(cmd.c_str()) != 0) {
        std::fprintf(stderr, "servodem failed on %s (see %s)\n", name.c_str(), dir.c_str());
        return 1;
      }
      costs.push_back(last_cost(dir / ("log." + name)));
    }
    std::sort(costs.begin(), costs.end());
    median[mesh] = costs[costs.size() / 2];
    std::printf(
        "%-34s %8.1f ns per particle-step (median of %d, %d steps)\n",
        mesh ? "10k particles on a 10k-triangle mesh" : "10k particles on a primitive plane",
        median[mesh], repeats, steps);
  }
  std::printf("mesh / plane = %.2f (target < 2)\n", median[1] / median[0]);
  if (std::getenv("SERVODEM_BENCH_KEEP"))
    std::printf("scripts and logs kept in %s\n", dir.c_str());
  else
    fs::remove_all(dir);
  return 0;
}
