// dem_bench: runs servodem on benchmark scenes and prints a table of medians.
//
//   build/release/tests/bench/dem_bench                 # servo_plate + settling beds 1k..64k
//   build/release/tests/bench/dem_bench --sizes 10000,100000,1000000 --steps-budget 2e8
//   build/release/tests/bench/dem_bench --repeat 5 --scene servo_plate
//   build/release/tests/bench/dem_bench --scene beds --sizes 10000,100000,1000000 --steps 200
//   build/release/tests/bench/dem_bench --vs-liggghts --repeat 5 --scene servo_plate
//
// Scenes:
//  - servo_plate: tests/data/scenes/servo_plate (2500 spheres, hertz + history, five primitive
//    walls, the servo mesh plate), 20000 steps as LIGGGHTS 3.8 ran it (213 ns per particle-step).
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
  std::printf("%-12s %9lld %8lld %12.3f %12.3f %12.1f %12.1f %8.2f\n", name.c_str(), atoms, steps,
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
  std::vector<long long> sizes{1000, 4000, 16000, 64000};
  std::string only;
  bool vs_liggghts = false;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--repeat" && k + 1 < argc)
      repeat = std::max(1, std::atoi(argv[++k]));
    else if (a == "--steps-budget" && k + 1 < argc)
      budget = std::atof(argv[++k]);
    else if (a == "--steps" && k + 1 < argc)
      fixed_steps = std::max(1LL, std::atoll(argv[++k]));
    else if (a == "--scene" && k + 1 < argc)
      only = argv[++k];
    else if (a == "--vs-liggghts")
      vs_liggghts = true;
    else if (a == "--sizes" && k + 1 < argc) {
      sizes.clear();
      std::stringstream s(argv[++k]);
      for (std::string t; std::getline(s, t, ',');) sizes.push_back(std::atoll(t.c_str()));
    } else {
      std::fprintf(
          stderr,
          "usage: dem_bench [--repeat N] [--sizes a,b,c] [--steps-budget PS | --steps S] [--scene "
          "servo_plate|beds] [--vs-liggghts]\n");
      return 1;
    }
  }
  const fs::path work = fs::temp_directory_path() / ("servodem-bench-" + std::to_string(getpid()));
  fs::create_directories(work);
  if (vs_liggghts)
    std::printf("%-12s %9s %8s %12s %12s %12s %12s %8s\n", "scene", "N", "steps", "servodem [s]",
                "LIGGGHTS [s]", "servodem ns", "LIGGGHTS ns", "ratio");
  else
    std::printf("%-12s %9s %8s %10s %12s %9s %10s %10s %10s\n", "scene", "N", "steps", "wall [s]",
                "ns/(p*step)", "rebuilds", "contacts", "peak [MB]", "B/particle");
  const auto row = [](const std::string& name, const Figures& f) {
    std::printf("%-12s %9lld %8lld %10.3f %12.1f %9lld %10.2f %10.1f %10.0f\n", name.c_str(),
                f.atoms, f.steps, f.wall_s, f.ns_per_ps, f.builds, f.contacts, f.peak_mb,
                f.bytes_per_particle);
    std::fflush(stdout);
  };
  const fs::path shared =
      fs::path(SERVODEM_SOURCE_DIR) / "tests" / "data" / "scenes" / "servo_plate";
  if ((only.empty() || only == "servo_plate") && fs::exists(shared)) {
    const fs::path dir = work / "servo_plate";
    fs::create_directories(dir);
    for (const char* f : {"in.servo_plate", "bed.data", "plate.stl"})
      fs::copy_file(shared / f, dir / f, fs::copy_options::overwrite_existing);
    if (vs_liggghts) {
      if (!versus_liggghts("servo_plate", dir, "in.servo_plate", repeat)) {
        std::fprintf(stderr,
                     "servo_plate failed in servodem or liggghts (is liggghts installed?)\n");
        return 2;
      }
    }
    std::vector<Figures> runs;
    for (int k = 0; k < (vs_liggghts ? 0 : repeat); ++k) {
      if (run_servodem(dir, "in.servo_plate") != 0) {
        std::fprintf(stderr, "servo_plate failed\n");
        return 2;
      }
      runs.push_back(parse(slurp(dir / "log.bench")));
    }
    if (!vs_liggghts) row("servo_plate", median(runs));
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
      if (vs_liggghts) {
        if (!versus_liggghts("bed", dir, "in.bench", repeat)) {
          std::fprintf(stderr, "bed %lld failed in servodem or liggghts\n", n);
          return 2;
        }
        continue;
      }
      std::vector<Figures> runs;
      for (int k = 0; k < repeat; ++k) {
        if (run_servodem(dir, "in.bench") != 0) {
          std::fprintf(stderr, "bed %lld failed\n", n);
          return 2;
        }
        runs.push_back(parse(slurp(dir / "log.bench")));
      }
      row("bed", median(runs));
    }
  }
  fs::remove_all(work);
  return 0;
}
