// dem_bench: runs servodem on benchmark scenes and prints a table of medians.
//
//   build/release/tests/bench/dem_bench                 # servo_plate + settling beds 1k..64k
//   build/release/tests/bench/dem_bench --sizes 10000,100000,1000000 --steps-budget 2e8
//   build/release/tests/bench/dem_bench --repeat 5 --scene servo_plate
//   build/release/tests/bench/dem_bench --scene beds --sizes 10000,100000,1000000 --steps 200
//   build/release/tests/bench/dem_bench --vs-liggghts --repeat 5 --scene servo_plate
//   build/release/tests/bench/dem_bench --repeat 5 --scene servo_plate_400
//   build/release/tests/bench/dem_bench --scene servo_fine --triangles 2000000 --repeat 1
//
// Scenes:
//  - servo_plate: tests/data/scenes/servo_plate (2500 spheres, hertz + history, five primitive
//    walls, the servo mesh plate), 20000 steps as LIGGGHTS 3.8 ran it (213 ns per particle-step).
//  - servo_plate_400: the same script and plate on the bed cut to its 400 lowest spheres (by
//    centre height, ties by id; the data file is filtered, velocities kept): the scene of the
//    per-step fixed cost (issue 22), whose cost per particle-step should stay within 1.3× of
//    servo_plate's.
//  - servo_fine: the servo_plate bed under a finely triangulated plate (--triangles, default
//    2 000 000, a binary STL of the same 0.098 m square written here), started 0.23 mm above the
//    bed top (0.03287 m) so it touches within the run; 200 steps (--steps overrides). The scene of
//    the moving mesh cost and of the mesh memory per triangle ("Mesh memory" line of the run
//    summary).
//  - bed_N: N spheres (r 2.5 mm, E 5 MPa, hertz + history, μ 0.5, e 0.4) in a simple cubic
//    packing at 0.999 of the diameter (six contacts each) in a box with five walls, settling
//    under gravity. Steps per size = steps-budget / N (at least 100), or --steps for every size
//    (the same physical state at every N: compare sizes with this).
// Each row is the median of --repeat runs (default 3) of the run's own "Cost" line. With
// --vs-liggghts each scene runs alternately in servodem and in Debian's liggghts (LIGGGHTS 3.8
// serial, on PATH): the rows give both loop times' medians, per particle-step, and the ratio.

#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Figures {
  double wall_s = 0, ns_per_ps = 0, contacts = 0, peak_mb = 0, bytes_per_particle = 0;
  long long builds = 0, atoms = 0, steps = 0;
  double mesh_mb = 0, bytes_per_triangle = 0;  // "Mesh memory" line, scenes with meshes
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `program` (a path, or a name looked up on PATH) on `script` in `dir`, log to log.bench.
int run_program(const fs::path& dir, const char* program, const std::string& script) {
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(127);
    if (!freopen("/dev/null", "w", stdout)) _exit(127);
    if (!freopen("/dev/null", "w", stderr)) _exit(127);
    execlp(program, program, "-in", script.c_str(), "-log", "log.bench",
           static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

int run_servodem(const fs::path& dir, const std::string& script) {
  return run_program(dir, SERVODEM_BINARY, script);
}

Figures parse(const std::string& log);

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// --vs-liggghts: the same scene in servodem and in Debian's liggghts (LIGGGHTS 3.8, serial),
// alternating, `repeat` pairs; prints both loop times' medians and their ratio. Returns false
// if a run failed.
bool versus_liggghts(const std::string& name, const fs::path& dir, const std::string& script,
                     int repeat) {
  std::vector<double> ours, theirs;
  long long atoms = 0, steps = 0;
  for (int k = 0; k < repeat; ++k) {
    if (run_servodem(dir, script) != 0) return false;
    const Figures a = parse(slurp(dir / "log.bench"));
    if (run_program(dir, "liggghts", script) != 0) return false;
    const Figures b = parse(slurp(dir / "log.bench"));
    if (a.steps != b.steps || a.atoms != b.atoms || a.steps == 0) return false;
    ours.push_back(a.wall_s);
    theirs.push_back(b.wall_s);
    atoms = a.atoms;
    steps = a.steps;
  }
  const double s = median_of(ours), l = median_of(theirs);
  const double ps = static_cast<double>(atoms) * static_cast<double>(steps);
  std::printf("%-15s %9lld %8lld %12.3f %12.3f %12.1f %12.1f %8.2f\n", name.c_str(), atoms, steps,
              s, l, 1e9 * s / ps, 1e9 * l / ps, l / s);
  std::fflush(stdout);
  return true;
}

// The last run summary of a log.
Figures parse(const std::string& log) {
  Figures f;
  std::istringstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    double a = 0, b = 0;
    long long n = 0, m = 0;
    char name[64];
    if (std::sscanf(line.c_str(), "Loop time of %lf on 1 procs for %lld steps with %lld atoms", &a,
                    &n, &m) == 3) {
      f.wall_s = a;
      f.steps = n;
      f.atoms = m;
    } else if (std::sscanf(line.c_str(), "Neighbor list builds = %lld", &n) == 1) {
      f.builds = n;
    } else if (std::sscanf(line.c_str(),
                           "Pair list entries = %lld (%lf per particle), touching = %lf", &n, &a,
                           &b) == 3) {
      f.contacts = b;
    } else if (std::sscanf(line.c_str(), "Cost = %lf ns per particle-step", &a) == 1) {
      f.ns_per_ps = a;
    } else if (std::sscanf(line.c_str(), "Mesh memory = %lf MB (%lf bytes per triangle)", &a, &b) ==
               2) {
      f.mesh_mb = a;
      f.bytes_per_triangle = b;
    } else if (std::sscanf(line.c_str(), "Peak memory = %lf MB (%lf bytes per particle)", &a, &b) ==
               2) {
      f.peak_mb = a;
      f.bytes_per_particle = b;
    }
    (void)name;
  }
  return f;
}

void write_bed(const fs::path& dir, long long n, long long steps) {
  const double r = 0.0025, d = 2 * r, spacing = 0.999 * d;
  const long long side = static_cast<long long>(std::ceil(std::cbrt(static_cast<double>(n) / 2.0)));
  const long long nx = side, ny = side, nz = (n + nx * ny - 1) / (nx * ny);
  const double lx = nx * spacing + 0.5 * r, ly = ny * spacing + 0.5 * r, lz = 2.0 * nz * spacing;
  std::ofstream data(dir / "bed.data");
  data << "bench bed\n\n" << n << " atoms\n1 atom types\n\n";
  data << 0.0 << " " << lx << " xlo xhi\n"
       << 0.0 << " " << ly << " ylo yhi\n"
       << 0.0 << " " << lz << " zlo zhi\n\nAtoms\n\n";
  data.precision(17);
  long long id = 0;
  for (long long k = 0; k < nz && id < n; ++k)
    for (long long j = 0; j < ny && id < n; ++j)
      for (long long i = 0; i < nx && id < n; ++i) {
        ++id;
        data << id << " 1 " << d << " 2500 " << r + i * spacing << " " << r + j * spacing << " "
             << r + k * spacing << "\n";
      }
  std::ofstream in(dir / "in.bench");
  in << "atom_style granular\natom_modify map array\nboundary f f f\nnewton off\ncommunicate "
        "single vel yes\nunits si\n"
     << "read_data bed.data\nneighbor 0.001 bin\nneigh_modify delay 0\n"
     << "fix m1 all property/global youngsModulus peratomtype 5.e6\n"
     << "fix m2 all property/global poissonsRatio peratomtype 0.45\n"
     << "fix m3 all property/global coefficientRestitution peratomtypepair 1 0.4\n"
     << "fix m4 all property/global coefficientFriction peratomtypepair 1 0.5\n"
     << "pair_style gran model hertz tangential history\npair_coeff * *\ntimestep 2.e-5\n"
     << "fix grav all gravity 9.81 vector 0.0 0.0 -1.0\n"
     << "fix xw1 all wall/gran model hertz tangential history primitive type 1 xplane 0\n"
     << "fix xw2 all wall/gran model hertz tangential history primitive type 1 xplane " << lx
     << "\n"
     << "fix yw1 all wall/gran model hertz tangential history primitive type 1 yplane 0\n"
     << "fix yw2 all wall/gran model hertz tangential history primitive type 1 yplane " << ly
     << "\n"
     << "fix zw1 all wall/gran model hertz tangential history primitive type 1 zplane 0\n"
     << "fix integr all nve/sphere\nthermo_style custom step atoms ke\nthermo_modify lost ignore "
        "norm no\nthermo 1000\n"
     << "run 10\nrun " << steps << "\n";
}

// The servo_plate data file cut to its `keep` lowest spheres (centre z, ties by id), atoms and
// velocities in the file's order; the header's atom count follows.
bool write_servo_cut(const fs::path& from, const fs::path& to, std::size_t keep) {
  std::ifstream in(from);
  std::vector<std::string> head, atoms, velocities;
  std::string line;
  int section = 0;  // 0 header, 1 Atoms, 2 Velocities
  while (std::getline(in, line)) {
    if (line == "Atoms") {
      section = 1;
      continue;
    }
    if (line == "Velocities") {
      section = 2;
      continue;
    }
    if (section == 0)
      head.push_back(line);
    else if (line.find_first_not_of(" \t") != std::string::npos)
      (section == 1 ? atoms : velocities).push_back(line);
  }
  if (atoms.size() < keep) return false;
  struct Atom {
    double z;
    long long id;
    std::size_t row;
  };
  std::vector<Atom> order;
  for (std::size_t k = 0; k < atoms.size(); ++k) {
    std::istringstream w(atoms[k]);
    long long id = 0;
    int type = 0;
    double d = 0, rho = 0, x = 0, y = 0, z = 0;
    w >> id >> type >> d >> rho >> x >> y >> z;
    order.push_back({z, id, k});
  }
  std::sort(order.begin(), order.end(),
            [](const Atom& a, const Atom& b) { return a.z != b.z ? a.z < b.z : a.id < b.id; });
  std::vector<bool> kept(atoms.size(), false);
  std::vector<long long> ids;
  for (std::size_t k = 0; k < keep; ++k) {
    kept[order[k].row] = true;
    ids.push_back(order[k].id);
  }
  std::sort(ids.begin(), ids.end());
  std::ofstream out(to);
  for (const std::string& h : head) {
    if (h.find(" atoms") != std::string::npos && h.find("data file") == std::string::npos)
      out << keep << " atoms\n";
    else
      out << h << "\n";
  }
  out << "Atoms\n\n";
  for (std::size_t k = 0; k < atoms.size(); ++k)
    if (kept[k]) out << atoms[k] << "\n";
  out << "\nVelocities\n\n";
  for (const std::string& v : velocities) {
    const long long id = std::atoll(v.c_str());
    if (std::binary_search(ids.begin(), ids.end(), id)) out << v << "\n";
  }
  return static_cast<bool>(out);
}

// A binary STL of the servo_plate square (side 0.098 m, centred on the z axis) at height z
// [m], split into n × n squares of two triangles each, facing +z.
void write_fine_plate(const fs::path& to, long long n, double z) {
  std::ofstream out(to, std::ios::binary);
  char header[80] = "servodem dem_bench fine plate";
  out.write(header, 80);
  const auto count = static_cast<std::uint32_t>(2 * n * n);
  out.write(reinterpret_cast<const char*>(&count), 4);
  const double side = 0.098, h = side / static_cast<double>(n);
  std::vector<char> buf;
  buf.reserve(static_cast<std::size_t>(n) * 100);
  auto put = [&buf](float v) {
    const char* c = reinterpret_cast<const char*>(&v);
    buf.insert(buf.end(), c, c + 4);
  };
  for (long long j = 0; j < n; ++j) {
    buf.clear();
    for (long long i = 0; i < n; ++i) {
      const double x0 = -0.5 * side + i * h, y0 = -0.5 * side + j * h;
      const double x1 = i + 1 == n ? 0.5 * side : x0 + h, y1 = j + 1 == n ? 0.5 * side : y0 + h;
      const double tri[2][3][2] = {{{x0, y0}, {x1, y0}, {x1, y1}}, {{x0, y0}, {x1, y1}, {x0, y1}}};
      for (const auto& t : tri) {
        put(0.0f);
        put(0.0f);
        put(1.0f);
        for (const auto& v : t) {
          put(static_cast<float>(v[0]));
          put(static_cast<float>(v[1]));
          put(static_cast<float>(z));
        }
        buf.push_back(0);
        buf.push_back(0);
      }
    }
    out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
  }
}

Figures median(std::vector<Figures> runs) {
  std::sort(runs.begin(), runs.end(),
            [](const Figures& a, const Figures& b) { return a.ns_per_ps < b.ns_per_ps; });
  return runs[runs.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 3;
  double budget = 5e7;  // particle-steps per bed size
  long long fixed_steps = 0;
  long long triangles = 2000000;
  std::vector<long long> sizes{1000, 4000, 16000, 64000};
  std::string only;
  bool vs_liggghts = false, keep = false;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--repeat" && k + 1 < argc)
      repeat = std::max(1, std::atoi(argv[++k]));
    else if (a == "--steps-budget" && k + 1 < argc)
      budget = std::atof(argv[++k]);
    else if (a == "--steps" && k + 1 < argc)
      fixed_steps = std::max(1LL, std::atoll(argv[++k]));
    else if (a == "--triangles" && k + 1 < argc)
      triangles = std::max(2LL, std::atoll(argv[++k]));
    else if (a == "--scene" && k + 1 < argc)
      only = argv[++k];
    else if (a == "--vs-liggghts")
      vs_liggghts = true;
    else if (a == "--keep")
      keep = true;
    else if (a == "--sizes" && k + 1 < argc) {
      sizes.clear();
      std::stringstream s(argv[++k]);
      for (std::string t; std::getline(s, t, ',');) sizes.push_back(std::atoll(t.c_str()));
    } else {
      std::fprintf(stderr,
                   "usage: dem_bench [--repeat N] [--sizes a,b,c] [--steps-budget PS | --steps S] "
                   "[--scene servo_plate|servo_plate_400|servo_fine|beds] [--triangles N] "
                   "[--vs-liggghts] [--keep]\n");
      return 1;
    }
  }
  const fs::path work = fs::temp_directory_path() / ("servodem-bench-" + std::to_string(getpid()));
  fs::create_directories(work);
  if (vs_liggghts)
    std::printf("%-15s %9s %8s %12s %12s %12s %12s %8s\n", "scene", "N", "steps", "servodem [s]",
                "LIGGGHTS [s]", "servodem ns", "LIGGGHTS ns", "ratio");
  else
    std::printf("%-15s %9s %8s %10s %12s %9s %10s %10s %10s %10s\n", "scene", "N", "steps",
                "wall [s]", "ns/(p*step)", "rebuilds", "contacts", "peak [MB]", "B/particle",
                "B/triangle");
  const auto row = [](const std::string& name, const Figures& f) {
    std::printf("%-15s %9lld %8lld %10.3f %12.1f %9lld %10.2f %10.1f %10.0f %10.0f\n", name.c_str(),
                f.atoms, f.steps, f.wall_s, f.ns_per_ps, f.builds, f.contacts, f.peak_mb,
                f.bytes_per_particle, f.bytes_per_triangle);
    std::fflush(stdout);
  };
  // One scene: `repeat` runs (median row), or `repeat` pairs against liggghts.
  const auto bench = [&](const std::string& name, const fs::path& dir, const std::string& script) {
    if (vs_liggghts) return versus_liggghts(name, dir, script, repeat);
    std::vector<Figures> runs;
    for (int k = 0; k < repeat; ++k) {
      if (run_servodem(dir, script) != 0) return false;
      runs.push_back(parse(slurp(dir / "log.bench")));
    }
    row(name, median(runs));
    return true;
  };
  const auto failed = [&](const std::string& name) {
    std::fprintf(stderr, "%s failed%s (its files: %s)\n", name.c_str(),
                 vs_liggghts ? " in servodem or liggghts (is liggghts installed?)" : "",
                 (work / name).c_str());
    return 2;
  };
  const fs::path shared =
      fs::path(SERVODEM_SOURCE_DIR) / "tests" / "data" / "scenes" / "servo_plate";
  const auto servo_dir = [&](const std::string& name) {
    const fs::path dir = work / name;
    fs::create_directories(dir);
    for (const char* f : {"in.servo_plate", "bed.data", "plate.stl"})
      fs::copy_file(shared / f, dir / f, fs::copy_options::overwrite_existing);
    return dir;
  };
  if ((only.empty() || only == "servo_plate") && fs::exists(shared)) {
    if (!bench("servo_plate", servo_dir("servo_plate"), "in.servo_plate"))
      return failed("servo_plate");
  }
  if ((only.empty() || only == "servo_plate_400") && fs::exists(shared)) {
    const fs::path dir = servo_dir("servo_plate_400");
    if (!write_servo_cut(shared / "bed.data", dir / "bed.data", 400) ||
        !bench("servo_plate_400", dir, "in.servo_plate"))
      return failed("servo_plate_400");
  }
  if (only == "servo_fine" && fs::exists(shared)) {
    // Not in the default set: 2 M triangles take ~100 MB of STL and seconds to load.
    const fs::path dir = servo_dir("servo_fine");
    const long long n =
        std::max(1LL, std::llround(std::sqrt(0.5 * static_cast<double>(triangles))));
    const double z = static_cast<double>(static_cast<float>(0.0331));  // 0.23 mm above the bed
    write_fine_plate(dir / "fine_plate.stl", n, z);
    std::ifstream in(dir / "in.servo_plate");
    std::ofstream out(dir / "in.servo_fine");
    char com[64];
    std::snprintf(com, sizeof com, "com 0. 0. %.17g", z);
    for (std::string line; std::getline(in, line);) {
      std::size_t at = line.find("plate.stl");
      if (at != std::string::npos) line.replace(at, 9, "fine_plate.stl");
      at = line.find("com 0. 0. 0.040");
      if (at != std::string::npos) line.replace(at, 15, com);
      out << line << "\n";
    }
    out.close();
    const std::string steps = std::to_string(fixed_steps > 0 ? fixed_steps : 200);
    std::ofstream(dir / "in.bench")
        << "variable nservo index " << steps << "\ninclude in.servo_fine\n";
    if (!bench("servo_fine", dir, "in.bench")) return failed("servo_fine");
  }
  if (only.empty() || only == "beds") {
    for (long long n : sizes) {
      const fs::path dir = work / ("bed_" + std::to_string(n));
      fs::create_directories(dir);
      const long long steps =
          fixed_steps > 0
              ? fixed_steps
              : std::max(100LL, static_cast<long long>(budget / static_cast<double>(n)));
      write_bed(dir, n, steps);
      if (!bench("bed", dir, "in.bench")) return failed("bed_" + std::to_string(n));
    }
  }
  if (keep)
    std::printf("scenes kept in %s\n", work.c_str());
  else
    fs::remove_all(work);
  return 0;
}
