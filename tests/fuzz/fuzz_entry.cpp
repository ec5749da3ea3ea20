#include "fuzz_entry.h"

#include <unistd.h>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "core/simulation.h"
#include "interp/interpreter.h"
#include "interp/sim_session.h"
#include "io/liggghts_restart.h"
#include "io/restart.h"
#include "mesh/mesh_io.h"
#include "script/lexer.h"
#include "util/console.h"
#include "util/error.h"
#include "util/stop_request.h"

namespace servodem::fuzz {

namespace {

namespace fs = std::filesystem;

// ---- the sandbox folder -----------------------------------------------------------------------

// A square plate of side 0.098 m at z = 0.040 m (the servo_plate scene's plate.stl).
const char* plate_stl = R"(solid plate
  facet normal 0 0 1
    outer loop
      vertex -0.049 -0.049 0.04
      vertex 0.049 -0.049 0.04
      vertex 0.049 0.049 0.04
    endloop
  endfacet
  facet normal 0 0 1
    outer loop
      vertex -0.049 -0.049 0.04
      vertex 0.049 0.049 0.04
      vertex -0.049 0.049 0.04
    endloop
  endfacet
endsolid plate
)";

// An insertion face at z = 0.08 m.
const char* face_stl = R"(solid face
  facet normal 0 0 1
    outer loop
      vertex -0.04 -0.04 0.08
      vertex 0.04 -0.04 0.08
      vertex 0.04 0.04 0.08
    endloop
  endfacet
  facet normal 0 0 1
    outer loop
      vertex -0.04 -0.04 0.08
      vertex 0.04 0.04 0.08
      vertex -0.04 0.04 0.08
    endloop
  endfacet
endsolid face
)";

// Twelve spheres of the servo_plate bed.
const char* bed_data = R"(LAMMPS data file (twelve spheres of the servo_plate bed)

12 atoms
1 atom types

-0.05 0.05 xlo xhi
-0.05 0.05 ylo yhi
0.0 0.12 zlo zhi

Atoms

316 1 5.6e-03 2500 -4.2852317443468277e-02 -4.7202742348356065e-02 2.7899343313996599e-03 0 0 0
1235 1 4.4e-03 2500 -3.7917242282143035e-02 -4.7807299008638261e-02 2.1898980344215073e-03 0 0 0
2486 1 4.4e-03 2500 -3.3517364638523027e-02 -4.7809038965304279e-02 2.1793304520836489e-03 0 0 0
553 1 5.6e-03 2500 -1.6740623314944105e-02 -4.6816307056235337e-02 2.7913337945102102e-03 0 0 0
2294 1 4.4e-03 2500 -1.1889430955390450e-02 -4.7806415791414064e-02 2.1883259606954434e-03 0 0 0
450 1 5.6e-03 2500 -3.3300990259279633e-03 -4.7211656830334021e-02 2.7800124576444073e-03 0 0 0
1388 1 4.4e-03 2500 1.6314764846448171e-03 -4.7469520878823758e-02 2.4353068311675995e-03 0 0 0
1476 1 4.4e-03 2500 5.9903996922319389e-03 -4.7811553291527829e-02 2.1867436542149098e-03 0 0 0
541 1 5.6e-03 2500 1.0880727168481949e-02 -4.7104763771205892e-02 2.7780386718525710e-03 0 0 0
57 1 5.6e-03 2500 1.6433756460373965e-02 -4.7162679418226119e-02 3.2275844424276175e-03 0 0 0
988 1 5.6e-03 2500 2.1998635639283188e-02 -4.7217463846293613e-02 2.7809483687442332e-03 0 0 0
1684 1 4.4e-03 2500 3.5015777517088995e-02 -4.7792417535133837e-02 2.1952060244408923e-03 0 0 0
)";

const char* settings_inc = R"(variable greeting string hello
print "included settings.inc"
)";

class Sandbox {
 public:
  Sandbox() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/servodem-fuzz-XXXXXX";
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    if (!::mkdtemp(name.data())) {
      std::perror("servodem fuzz: mkdtemp");
      std::abort();
    }
    path_ = name.data();
    home_ = fs::current_path();
  }
  ~Sandbox() {
    std::error_code ec;
    fs::current_path(home_, ec);
    fs::remove_all(path_, ec);
  }

  /// Back to the folder the program started in, so that libFuzzer's relative corpus and
  /// artifact paths keep working between inputs.
  void leave() {
    std::error_code ec;
    fs::current_path(home_, ec);
  }

  /// Empties the folder and writes the scene files again.
  void reset() {
    std::error_code ec;
    fs::current_path(path_, ec);  // a script cannot change it, but be sure
    for (const auto& entry : fs::directory_iterator(path_, ec)) fs::remove_all(entry.path(), ec);
    write("plate.stl", plate_stl);
    write("paddle.stl", plate_stl);
    write("face.stl", face_stl);
    write("bed.data", bed_data);
    write("settings.inc", settings_inc);
  }

  static void write(const std::string& name, const std::string& text) {
    std::ofstream out(name, std::ios::binary);
    out << text;
  }

 private:
  fs::path path_, home_;
};

Sandbox& sandbox() {
  static Sandbox box;
  return box;
}

// ---- running a script ---------------------------------------------------------------------

// A word that could name a file outside the sandbox.
bool leaves_sandbox(const std::string& word) {
  return !word.empty() &&
         (word[0] == '/' || word[0] == '~' || word.find("..") != std::string::npos);
}

[[noreturn]] void finding(const char* what, const char* detail) {
  std::fprintf(stderr, "servodem fuzz finding: %s: %s\n", what, detail);
  std::fflush(stderr);
  std::abort();
}

void run_text(const std::string& name, const std::string& text) {
  Console console;
  console.set_screen(nullptr);
  set_stop_request(StopReason::none);
  try {
    interp::Interpreter interpreter(console, std::make_unique<script::DiskFileReader>());
    interp::SimulationSession session(interpreter, console);
    session.set_step_limit(max_steps_per_run);
    interpreter.set_echo(false, false);
    long long commands = 0;
    auto session_hook = interpreter.before_command;
    interpreter.before_command = [&](const interp::Command& c, const interp::CommandFlags& flags) {
      if (++commands > max_commands)
        script_error(c.name.span, "fuzz sandbox: too many commands (a loop?)");
      for (const script::Word& w : c.words)
        if (leaves_sandbox(w.text))
          script_error(w.span, "fuzz sandbox: a path outside the sandbox folder");
      if (session_hook) session_hook(c, flags);
    };
    interpreter.run_source(SourceFile::from_text(name, text));
  } catch (const Error& e) {
    (void)e.format();  // the message and the caret line must format without failing
  } catch (const Interrupted& e) {
    finding("unexpected stop", e.what());
  } catch (const std::exception& e) {
    finding("internal error (exit code 70)", e.what());
  }
}

// ---- restart bytes -------------------------------------------------------------------------

std::uint32_t load32(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}
std::uint64_t load64(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint64_t v;
  std::memcpy(&v, b.data() + at, 8);
  return v;
}
void store_crc(std::vector<std::uint8_t>& b, std::size_t at, std::size_t from, std::size_t n) {
  const std::uint32_t crc = io::crc32c(b.data() + from, n);
  std::memcpy(b.data() + at, &crc, 4);
}

// Walks the framing of io/restart_file.h as far as it is intact and rewrites every checksum
// (format version 2: also every section's file identity and the trailer's table checksum).
void repair_checksums(std::vector<std::uint8_t>& b) {
  if (b.size() < 12) return;
  const bool tied = load32(b, 8) >= 2;
  const std::size_t header = tied ? 28 : 20, fixed = tied ? 36 : 28, trailer = tied ? 24 : 20;
  constexpr std::uint32_t section_magic = 0x54434553;
  if (b.size() < header + 4) return;
  store_crc(b, header, 0, header);
  const std::uint64_t file_id = tied ? load64(b, 20) : 0;
  std::uint32_t table = 0;
  std::size_t pos = header + 4;
  while (b.size() - pos >= fixed + 4 && load32(b, pos) == section_magic) {
    const std::uint64_t id_len = load32(b, pos + 12), style_len = load32(b, pos + 16);
    const std::size_t head_end = pos + fixed + id_len + style_len;
    if (id_len > 4096 || style_len > 4096 || head_end + 4 > b.size()) return;
    if (tied) std::memcpy(b.data() + pos + 28, &file_id, 8);
    store_crc(b, head_end, pos, head_end - pos);
    table = io::crc32c(b.data() + head_end, 4, table);
    const std::uint64_t payload = load64(b, pos + 20);
    const std::size_t start = head_end + 4;
    if (payload > b.size() - start || b.size() - start - payload < 4) return;
    store_crc(b, start + payload, start, payload);
    table = io::crc32c(b.data() + start + payload, 4, table);
    pos = start + payload + 4;
  }
  if (b.size() - pos >= trailer && b[pos] == 0x89 && b[pos + 1] == 'S') {
    if (tied) std::memcpy(b.data() + pos + 16, &table, 4);
    store_crc(b, pos + trailer - 4, pos, trailer - 4);
  }
}

// The fixes of the restart seeds (the servo_plate walls and servo, an insertion stream),
// defined by the scene that wrote them and again after read_restart.
const char* restart_physics = R"(neighbor 0.001 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 5.e6
fix m2 all property/global poissonsRatio peratomtype 0.45
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.4
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style gran model hertz tangential history
pair_coeff * *
timestep 2.e-5
fix grav all gravity 9.81 vector 0.0 0.0 -1.0
fix zw1 all wall/gran model hertz tangential history primitive type 1 zplane 0.0
fix integr all nve/sphere
fix servo all mesh/surface/stress/servo file plate.stl type 1 com 0. 0. 0.040 ctrlPV force axis 0. 0. 1. target_val -20 vel_max 0.5 kp 0.3
fix servowall all wall/gran model hertz tangential history mesh n_meshes 1 meshes servo
fix face all mesh/surface/planar file face.stl type 1
fix pts1 all particletemplate/sphere 15485863 atom_type 1 density constant 2500 radius constant 0.002
fix pdd all particledistribution/discrete 32452843 1 pts1 1.0
fix ins all insert/stream seed 32452867 distributiontemplate pdd nparticles 20 particlerate 1000 insert_every 1 overlapcheck yes vel constant 0 0 -1 insertion_face face extrude_length 0.01
thermo_style custom step atoms ke f_servo[3] f_ins[1]
thermo 1
)";

std::string restart_script() {
  return std::string("atom_style granular\nread_restart fuzz.restart\n") + restart_physics +
         "run 2\n";
}

void restore_bare(const io::RestartFile& file) {
  (void)io::describe_restart(file);
  Console console;
  console.set_screen(nullptr);
  core::Simulation sim(console);
  const io::RestartMeta meta = io::restore_meta(sim, file);
  io::restore_particles(sim, file, meta);
  io::restore_pair_history(sim, file);
}

bool parses(const std::vector<std::uint8_t>& bytes) {
  try {
    restore_bare(io::parse_restart_bytes(bytes, "fuzz.restart"));
    return true;
  } catch (const Error& e) {
    (void)e.format();
    return false;
  } catch (const std::exception& e) {
    finding("internal error (exit code 70)", e.what());
  }
}

// A LIGGGHTS 3.8 restart file: parsed, described and restored into a bare simulation.
bool liggghts_parses(const std::vector<std::uint8_t>& bytes) {
  try {
    const io::LiggghtsRestart file = io::parse_liggghts_restart(bytes, "fuzz.restart");
    (void)io::describe_liggghts_restart(file);
    Console console;
    console.set_screen(nullptr);
    core::Simulation sim(console);
    io::restore_liggghts_restart(sim, file);
    return true;
  } catch (const Error& e) {
    (void)e.format();
    return false;
  } catch (const std::exception& e) {
    finding("internal error (exit code 70)", e.what());
  }
}

}  // namespace

void run_mesh(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  using Parser = mesh::TriangleSoup (*)(const std::string&, const std::string&);
  for (const Parser parse :
       {Parser{&mesh::parse_stl}, Parser{&mesh::parse_obj}, Parser{&mesh::parse_vtk}}) {
    try {
      mesh::TriangleSoup soup = parse(bytes, "fuzz.mesh");
      // Healing and topology, both strict and forgiving, as fix mesh/surface builds them.
      for (const bool heal : {false, true}) {
        mesh::MeshBuildOptions options;
        options.heal = heal;
        options.curvature_tolerant = heal;
        try {
          (void)mesh::build_mesh(soup, options);
        } catch (const Error& e) {
          (void)e.format();
        }
      }
    } catch (const Error& e) {
      (void)e.format();
    } catch (const std::exception& e) {
      finding("internal error (exit code 70)", e.what());
    }
  }
}

void run_script(const std::uint8_t* data, std::size_t size) {
  sandbox().reset();
  run_text("in.fuzz", std::string(reinterpret_cast<const char*>(data), size));
  sandbox().leave();
}

void run_restart(const std::uint8_t* data, std::size_t size) {
  sandbox().reset();
  std::vector<std::uint8_t> bytes(data, data + size);
  // LIGGGHTS' layout has no checksums to repair: its bytes go to the reader as they are.
  if (io::looks_like_liggghts_restart(bytes.data(), bytes.size())) {
    if (liggghts_parses(bytes)) {
      Sandbox::write("fuzz.restart",
                     std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
      run_text("in.restart", restart_script());
    }
    sandbox().leave();
    return;
  }
  parses(bytes);
  repair_checksums(bytes);
  if (parses(bytes)) {
    Sandbox::write("fuzz.restart",
                   std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
    run_text("in.restart", restart_script());
  }
  sandbox().leave();
}

void write_restart_seeds(const std::string& folder) {
  const fs::path out = fs::absolute(folder);
  fs::create_directories(out);
  sandbox().reset();
  const std::string bed = std::string(
                              "atom_style granular\natom_modify map array\nboundary f f f\n"
                              "newton off\ncommunicate single vel yes\nunits si\n"
                              "read_data bed.data\n") +
                          restart_physics;
  run_text("in.seeds",
           bed + "run 5\nwrite_restart servo-5.rst\nrun 5\nwrite_restart servo-10.rst\n");
  run_text("in.seeds",
           "units si\natom_style granular\nboundary p p f\n"
           "region box block 0 0.01 0 0.01 0 0.01 units box\ncreate_box 1 box\n"
           "create_atoms 1 single 0.005 0.005 0.005\nwrite_restart bare.rst\n");
  for (const char* name : {"servo-5.rst", "servo-10.rst", "bare.rst"}) {
    if (!fs::exists(name)) finding("restart seed not written", name);
    fs::copy_file(name, out / name, fs::copy_options::overwrite_existing);
  }
  sandbox().leave();
}

}  // namespace servodem::fuzz
