#include "interp/sim_session.h"

#include <fmt/format.h>
#include <cmath>

#include <limits>
#include "compute/computes.h"
#include "fix/adapt.h"
#include "fix/check_timestep_gran.h"
#include "fix/mesh_surface.h"
#include "fix/wall_gran.h"
#include "io/data_file.h"
#include "pair/pair_gran.h"
#include "util/error.h"
#include "util/stop_request.h"
#include "util/strings.h"

namespace servodem::interp {

// ---- formulas reading the simulation ----------------------------------------------------

class SimulationSession::Context : public script::ExpressionContext {
 public:
  explicit Context(core::Simulation& sim) : sim_(sim) {}

  std::optional<double> thermo_keyword(std::string_view name, const SourceSpan&) override {
    return io::thermo_keyword_value(sim_, std::string(name));
  }
  double compute_value(std::string_view id, int index, const SourceSpan& where) override {
    core::Compute* c = sim_.find_compute(std::string(id));
    if (!c) script_error(where, fmt::format("unknown compute ID '{}'", id));
    if (index == 0) {
      if (!c->has_scalar())
        script_error(where, fmt::format("compute '{}' does not compute a scalar", id));
      return c->scalar(sim_);
    }
    if (index > c->vector_size())
      script_error(where, fmt::format("compute '{}' vector is accessed out of range ([{}] of {})",
                                      id, index, c->vector_size()));
    return c->vector(sim_, index - 1);
  }
  double fix_value(std::string_view id, int index, const SourceSpan& where) override {
    core::Fix* f = sim_.find_fix(std::string(id));
    if (!f) script_error(where, fmt::format("unknown fix ID '{}'", id));
    if (index == 0) {
      if (!f->has_scalar())
        script_error(where, fmt::format("fix '{}' does not compute a scalar", id));
      return f->scalar(sim_);
    }
    if (index > f->vector_size())
      script_error(where, fmt::format("fix '{}' vector is accessed out of range ([{}] of {})", id,
                                      index, f->vector_size()));
    return f->vector(sim_, index - 1);
  }
  double atom_value_by_id(std::string_view field, long long id, const SourceSpan& where) override {
    const std::int64_t i = sim_.particles.index_of(id);
    if (i < 0) script_error(where, fmt::format("there is no particle with id {}", id));
    double v = 0;
    if (!compute::particle_field(sim_, std::string(field), static_cast<std::size_t>(i), v))
      script_error(where, fmt::format("unknown per-particle field '{}'{}", field,
                                      did_you_mean(field, compute::particle_field_names())));
    return v;
  }
  int resolve_atom_field(std::string_view field, const SourceSpan&) override {
    auto get = compute::particle_field_accessor(std::string(field));
    if (!get) return -1;
    accessors_.push_back(get);
    return static_cast<int>(accessors_.size() - 1);
  }
  int resolve_atom_compute(std::string_view id, int column, const SourceSpan& where) override {
    core::Compute* c = sim_.find_compute(std::string(id));
    if (!c) script_error(where, fmt::format("unknown compute ID '{}'", id));
    if (c->peratom_columns() == 0) return -1;
    const int col = column == 0 ? 0 : column - 1;
    if (col >= c->peratom_columns())
      script_error(where, fmt::format("compute '{}' has {} per-particle column(s), not {}", id,
                                      c->peratom_columns(), column));
    columns_.emplace_back();
    c->peratom(sim_, col, columns_.back());
    return 100000 + static_cast<int>(columns_.size() - 1);
  }
  int resolve_atom_fix(std::string_view, int, const SourceSpan&) override { return -1; }
  double atom_value(int handle, std::size_t index) override {
    if (handle >= 100000) return columns_[static_cast<std::size_t>(handle - 100000)][index];
    return accessors_[static_cast<std::size_t>(handle)](sim_, index);
  }
  std::size_t atom_count() override {
    // A new atom-style evaluation starts: drop handles of the previous one.
    accessors_.clear();
    columns_.clear();
    return sim_.particles.size();
  }
  double group_value(const script::GroupQuery& q, const SourceSpan& where) override {
    const std::uint32_t bit = sim_.groups.bit(q.group);
    if (!bit)
      script_error(where, fmt::format("unknown group '{}' in {}(){}", q.group, q.function,
                                      did_you_mean(q.group, sim_.groups.names())));
    const core::Region* region = nullptr;
    if (!q.region.empty()) {
      auto it = sim_.regions.find(q.region);
      if (it == sim_.regions.end()) {
        std::vector<std::string> names;
        for (const auto& [id, r] : sim_.regions) names.push_back(id);
        script_error(where, fmt::format("unknown region '{}' in {}(){}", q.region, q.function,
                                        did_you_mean(q.region, names)));
      }
      region = it->second.get();
    }
    const core::Particles& p = sim_.particles;
    const int dim = q.detail.empty() ? 0 : q.detail[0] - 'x';
    const bool lowest = q.detail.size() == 4 && q.detail.compare(1, 3, "min") == 0;
    // Resolved once, not per particle.
    enum class Kind { count, mass, xcm, vcm, fcm, ke, bound };
    const std::string& f = q.function;
    const Kind kind = f == "count"  ? Kind::count
                      : f == "mass" ? Kind::mass
                      : f == "xcm"  ? Kind::xcm
                      : f == "vcm"  ? Kind::vcm
                      : f == "fcm"  ? Kind::fcm
                      : f == "ke"   ? Kind::ke
                                    : Kind::bound;
    // Sums in particle order, as thermo's: the same digits every run.
    double count = 0, mass = 0, weighted = 0, sum = 0;
    // An empty group's bound is ±1e20, as LAMMPS' group bounds start.
    double bound = lowest ? 1e20 : -1e20;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!(p.mask[i] & bit) || (region && !region->inside(p.x[i]))) continue;
      count += 1;
      mass += p.mass[i];
      switch (kind) {
        case Kind::xcm:  // unwrapped across periodic boundaries
          weighted += p.mass[i] * (p.x[i][dim] + p.image[i][dim] * sim_.box.length(dim));
          break;
        case Kind::vcm:
          weighted += p.mass[i] * p.v[i][dim];
          break;
        case Kind::fcm:
          sum += p.f[i][dim];
          break;
        case Kind::ke:
          sum += p.mass[i] * norm2(p.v[i]);
          break;
        case Kind::bound:
          bound = lowest ? std::min(bound, p.x[i][dim]) : std::max(bound, p.x[i][dim]);
          break;
        case Kind::count:
        case Kind::mass:
          break;
      }
    }
    switch (kind) {
      case Kind::count:
        return count;
      case Kind::mass:
        return mass;
      case Kind::xcm:
      case Kind::vcm:
        return mass > 0 ? weighted / mass : 0.0;
      case Kind::fcm:
        return sum;
      case Kind::ke:
        return 0.5 * sum;
      case Kind::bound:
        break;
    }
    return bound;
  }
  double ramp_fraction(const SourceSpan& where) override {
    if (!sim_.running) script_error(where, "ramp() can only be used during a run");
    const double span = static_cast<double>(sim_.ramp_end - sim_.ramp_begin);
    return span > 0 ? static_cast<double>(sim_.step - sim_.ramp_begin) / span : 0.0;
  }

 private:
  core::Simulation& sim_;
  std::vector<std::function<double(const core::Simulation&, std::size_t)>> accessors_;
  std::vector<std::vector<double>> columns_;
};

class SimulationSession::VariableBridge : public core::VariableAccess,
                                          public fix::AtomVariableAccess {
 public:
  explicit VariableBridge(Variables& v) : vars_(v) {}
  bool is_atom_style(const std::string& name) const override {
    return vars_.exists(name) && vars_.style(name) == VariableStyle::atom;
  }
  void evaluate_atom(const std::string& name, std::vector<double>& out) override {
    vars_.evaluate_atoms(name, SourceSpan{}, out);
  }
  bool is_equal_style(const std::string& name) const override {
    return vars_.exists(name) && vars_.style(name) != VariableStyle::atom;
  }
  double evaluate_equal(const std::string& name) override {
    return vars_.evaluate(name, SourceSpan{});
  }

 private:
  Variables& vars_;
};

// ---- the session --------------------------------------------------------------------------

std::map<std::string, fix::FixFactory> make_fix_styles();  // sim_styles.cpp

SimulationSession::SimulationSession(Interpreter& interp, Console& console)
    : interp_(interp), console_(console), sim_(console) {
  context_ = std::make_unique<Context>(sim_);
  bridge_ = std::make_unique<VariableBridge>(interp_.variables());
  sim_.variables = bridge_.get();
  sim_.observers.push_back(&thermo_);
  interp_.set_expression_context(context_.get());
  fix_styles_ = make_fix_styles();
  register_commands();
  interp_.before_command = [this](const Command& c, const CommandFlags& flags) {
    before_command(c, flags);
  };
}

SimulationSession::~SimulationSession() { interp_.set_expression_context(nullptr); }

void SimulationSession::before_command(const Command& c, const CommandFlags& flags) {
  // A command that may change the physics makes the stored forces stale; the next run's
  // setup recomputes them. Output and control commands keep them, so `run N` twice or a
  // restart continues exactly.
  // After read_restart the script redefines pair style, fixes and groups: the stored forces
  // stay valid (a fix that was not in the file resets them in claim_restart_state).
  const std::string& name = c.name.text;
  const bool redefinition =
      name == "fix" || name == "pair_style" || name == "pair_coeff" || name == "group";
  if (!flags.keeps_forces && !(pending_restart_ && redefinition)) sim_.forces_current = false;
}

void SimulationSession::require_box(const Command& c) const {
  if (!sim_.box.defined)
    c.args.fail(
        c.name,
        fmt::format("{}: no simulation box yet; define one with create_box or read_data first",
                    c.name.text));
}

void SimulationSession::require_no_box(const Command& c) const {
  if (sim_.box.defined)
    c.args.fail(c.name,
                fmt::format("{} must come before the simulation box is defined", c.name.text));
}

void SimulationSession::register_commands() {
  using Handler = void (SimulationSession::*)(Command&);
  struct Row {
    const char* name;
    Handler handler;
    bool keeps_forces;
  };
  static const Row rows[] = {
      {"units", &SimulationSession::cmd_units, false},
      {"atom_style", &SimulationSession::cmd_atom_style, false},
      {"atom_modify", &SimulationSession::cmd_atom_modify, true},
      {"boundary", &SimulationSession::cmd_boundary, false},
      {"newton", &SimulationSession::cmd_newton, true},
      {"communicate", &SimulationSession::cmd_communicate, true},
      {"comm_modify", &SimulationSession::cmd_communicate, true},
      {"region", &SimulationSession::cmd_region, true},
      {"create_box", &SimulationSession::cmd_create_box, false},
      {"create_atoms", &SimulationSession::cmd_create_atoms, false},
      {"read_data", &SimulationSession::cmd_read_data, false},
      {"write_data", &SimulationSession::cmd_write_data, true},
      {"set", &SimulationSession::cmd_set, false},
      {"group", &SimulationSession::cmd_group, false},
      {"timestep", &SimulationSession::cmd_timestep, true},
      {"neighbor", &SimulationSession::cmd_neighbor, true},
      {"neigh_modify", &SimulationSession::cmd_neigh_modify, true},
      {"pair_style", &SimulationSession::cmd_pair_style, false},
      {"pair_coeff", &SimulationSession::cmd_pair_coeff, false},
      {"fix", &SimulationSession::cmd_fix, false},
      {"unfix", &SimulationSession::cmd_unfix, false},
      {"fix_modify", &SimulationSession::cmd_fix_modify, true},
      {"compute", &SimulationSession::cmd_compute, true},
      {"uncompute", &SimulationSession::cmd_uncompute, true},
      {"thermo", &SimulationSession::cmd_thermo, true},
      {"thermo_style", &SimulationSession::cmd_thermo_style, true},
      {"thermo_modify", &SimulationSession::cmd_thermo_modify, true},
      {"run", &SimulationSession::cmd_run, true},
      {"reset_timestep", &SimulationSession::cmd_reset_timestep, true},
      {"velocity", &SimulationSession::cmd_velocity, false},
      {"dump", &SimulationSession::cmd_dump, true},
      {"dump_modify", &SimulationSession::cmd_dump_modify, true},
      {"undump", &SimulationSession::cmd_undump, true},
      {"thermo_log", &SimulationSession::cmd_thermo_log, true},
      {"write_restart", &SimulationSession::cmd_write_restart, true},
      {"restart", &SimulationSession::cmd_restart, true},
      {"read_restart", &SimulationSession::cmd_read_restart, true},
  };
  for (const Row& r : rows) {
    Handler h = r.handler;
    CommandFlags flags;
    flags.keeps_forces = r.keeps_forces;
    interp_.add_command(
        r.name, [this, h](Command& c) { (this->*h)(c); }, flags);
  }
  register_output();
}

// ---- setup commands -------------------------------------------------------------------------

void SimulationSession::cmd_units(Command& c) {
  require_no_box(c);
  const std::string style = c.args.choice(
      "a unit style", {"si", "cgs", "lj", "metal", "real", "micro", "nano", "electron"});
  if (style != "si" && style != "cgs")
    c.args.fail(
        c.args.previous(),
        fmt::format("units {} is not consistent with granular models; use si or cgs", style));
  c.args.expect_end();
  sim_.units = style;
  // LIGGGHTS' defaults for the unit style.
  sim_.dt = style == "si" ? 1e-8 : 1e-8;
  if (!sim_.neighbor.settings.settings_given)
    sim_.neighbor.settings.skin = style == "si" ? 0.001 : 0.1;
}

void SimulationSession::cmd_atom_style(Command& c) {
  require_no_box(c);
  c.args.choice("an atom style", {"granular", "sphere"});
  c.args.expect_end();
}

void SimulationSession::cmd_atom_modify(Command& c) {
  while (!c.args.done()) {
    const std::string kw = c.args.choice("an atom_modify keyword", {"map", "sort", "first", "id"});
    if (kw == "map") {
      require_no_box(c);
      c.args.choice("a map style", {"array", "hash", "yes"});  // servodem always keeps an id map
    } else if (kw == "sort") {
      const long long every = c.args.integer("the sort period in steps");
      if (every < 0) c.args.fail(c.args.previous(), "the sort period must be >= 0");
      c.args.number("the sort bin size");  // bins follow the neighbour cells
      sim_.neighbor.settings.sort_every = static_cast<int>(every);
    } else if (kw == "first") {
      c.args.next("a group name");
    } else {
      c.args.yes_no();
    }
  }
}

void SimulationSession::cmd_boundary(Command& c) {
  require_no_box(c);
  for (int d = 0; d < 3; ++d) {
    const script::Word& w =
        c.args.next(fmt::format("a boundary style for {} (p, f, s or m)", char('x' + d)));
    if (w.text.size() < 1 || w.text.size() > 2)
      c.args.fail(w, fmt::format("expected one or two of p, f, s, m, got '{}'", w.text));
    for (int side = 0; side < 2; ++side) {
      const char ch = w.text[w.text.size() == 1 ? 0 : static_cast<std::size_t>(side)];
      if (ch != 'p' && ch != 'f' && ch != 's' && ch != 'm')
        c.args.fail(w, fmt::format("unknown boundary style '{}'; expected p, f, s or m", ch));
      sim_.box.boundary[static_cast<std::size_t>(d)][static_cast<std::size_t>(side)] =
          static_cast<core::BoundaryStyle>(ch);
    }
    if ((w.text[0] == 'p') != (w.text.back() == 'p'))
      c.args.fail(w, "both sides of a periodic dimension must be periodic");
  }
  c.args.expect_end();
}

void SimulationSession::cmd_newton(Command& c) {
  sim_.newton_pair = c.args.choice("'on' or 'off'", {"on", "off"}) == "on";
  if (!c.args.done()) c.args.choice("'on' or 'off'", {"on", "off"});
  c.args.expect_end();
}

void SimulationSession::cmd_communicate(Command& c) {
  // Only matters in parallel; `vel yes` is recorded for LIGGGHTS' pair gran check.
  while (!c.args.done()) {
    const script::Word& w = c.args.next("a communicate keyword");
    if (w.text == "vel") sim_.ghost_velocities = c.args.yes_no();
  }
}

void SimulationSession::cmd_region(Command& c) {
  const script::Word& id = c.args.next("a region ID");
  if (sim_.regions.count(id.text)) c.args.fail(id, fmt::format("reuse of region ID '{}'", id.text));
  const std::string style = c.args.choice("a region style", {"block", "cylinder", "sphere"});
  // INF/EDGE bounds come from the box.
  auto bound = [&](int dim, int side) {
    const script::Word& w = c.args.next("a region bound");
    if (w.text == "INF" || w.text == "EDGE") {
      if (!sim_.box.defined)
        c.args.fail(w, fmt::format("'{}' can only be used once the box exists", w.text));
      if (w.text == "INF") return side == 0 ? -1e300 : 1e300;
      return side == 0 ? sim_.box.lo[dim] : sim_.box.hi[dim];
    }
    auto v = parse_double(w.text);
    if (!v)
      c.args.fail(w, fmt::format("expected a region bound after '{}', got '{}'",
                                 c.args.words()[c.args.position() - 2].text, w.text));
    return *v;
  };
  std::unique_ptr<core::Region> region;
  if (style == "block") {
    Vec3 lo, hi;
    for (int d = 0; d < 3; ++d) {
      lo[d] = bound(d, 0);
      hi[d] = bound(d, 1);
      if (lo[d] > hi[d])
        c.args.fail(c.args.previous(),
                    fmt::format("illegal region block: {}lo > {}hi", char('x' + d), char('x' + d)));
    }
    region = std::make_unique<core::BlockRegion>(lo, hi);
  } else if (style == "cylinder") {
    const std::string dim = c.args.choice("the cylinder axis", {"x", "y", "z"});
    const double c1 = c.args.number("the first axis coordinate");
    const double c2 = c.args.number("the second axis coordinate");
    const double r = c.args.number("the cylinder radius");
    if (!(r > 0)) c.args.fail(c.args.previous(), "illegal region cylinder: radius must be > 0");
    const int axis = dim[0] - 'x';
    const double lo = bound(axis, 0), hi = bound(axis, 1);
    if (lo > hi) c.args.fail(c.args.previous(), "illegal region cylinder: lo > hi");
    region = std::make_unique<core::CylinderRegion>(axis, c1, c2, r, lo, hi);
  } else {
    const Vec3 centre = c.args.vec3("a sphere centre coordinate");
    const double r = c.args.number("the sphere radius");
    if (!(r > 0)) c.args.fail(c.args.previous(), "illegal region sphere: radius must be > 0");
    region = std::make_unique<core::SphereRegion>(centre, r);
  }
  while (!c.args.done()) {
    const std::string kw = c.args.choice("a region keyword", {"side", "units"});
    if (kw == "side")
      region->side_out = c.args.choice("'in' or 'out'", {"in", "out"}) == "out";
    else if (c.args.choice("'box' or 'lattice'", {"box", "lattice"}) == "lattice")
      c.args.fail(
          c.args.previous(),
          "units lattice needs a lattice, which granular scripts do not define; use units box");
  }
  region->id = id.text;
  region->style = style;
  region->defined_at = c.name.span;
  sim_.regions[id.text] = std::move(region);
}

void SimulationSession::cmd_create_box(Command& c) {
  if (sim_.box.defined)
    c.args.fail(c.name, "cannot create_box after the simulation box is defined");
  const long long n = c.args.integer("the number of atom types");
  if (n < 1) c.args.fail(c.args.previous(), "the number of atom types must be at least 1");
  const script::Word& rid = c.args.next("a region ID");
  auto it = sim_.regions.find(rid.text);
  if (it == sim_.regions.end()) {
    std::vector<std::string> names;
    for (const auto& [k, v] : sim_.regions) names.push_back(k);
    c.args.fail(rid, fmt::format("create_box: region '{}' does not exist{}", rid.text,
                                 did_you_mean(rid.text, names)));
  }
  Vec3 lo, hi;
  if (!it->second->bounding_box(lo, hi))
    c.args.fail(rid, "create_box: the region does not have a bounding box");
  c.args.expect_end();
  sim_.box.lo = lo;
  sim_.box.hi = hi;
  sim_.box.initial_lo = lo;
  sim_.box.initial_hi = hi;
  sim_.box.defined = true;
  sim_.ntypes = static_cast<int>(n);
  console_.to_both(fmt::format("Created orthogonal box = ({} {} {}) to ({} {} {})\n", lo.x, lo.y,
                               lo.z, hi.x, hi.y, hi.z));
}

void SimulationSession::cmd_create_atoms(Command& c) {
  require_box(c);
  const long long type = c.args.integer("an atom type");
  if (type < 1 || type > sim_.ntypes)
    c.args.fail(c.args.previous(), fmt::format("atom type {} is outside 1..{}", type, sim_.ntypes));
  c.args.choice("a create_atoms style", {"single"});
  const Vec3 x = c.args.vec3("a coordinate");
  while (!c.args.done()) {
    const std::string kw = c.args.choice("a create_atoms keyword", {"units", "remap"});
    if (kw == "units") {
      if (c.args.choice("'box' or 'lattice'", {"box", "lattice"}) == "lattice")
        c.args.fail(c.args.previous(), "units lattice is not supported; use units box");
    } else {
      c.args.yes_no();
    }
  }
  int created = 0;
  bool inside = true;
  for (int d = 0; d < 3; ++d) inside = inside && x[d] >= sim_.box.lo[d] && x[d] < sim_.box.hi[d];
  if (inside) {
    // LIGGGHTS' defaults for a new granular atom: radius 0.5, density 1.
    sim_.particles.add(sim_.particles.max_id() + 1, static_cast<int>(type), x, 0.5, 1.0);
    sim_.request_rebuild();
    created = 1;
  }
  console_.to_both(fmt::format("Created {} atoms\n", created));
}

void SimulationSession::cmd_read_data(Command& c) {
  require_no_box(c);
  const script::Word& file = c.args.next("a data file name");
  c.args.expect_end();
  try {
    io::read_data(sim_, file.text);
  } catch (Error& e) {
    throw Error(e.kind(), e.message(), file.span);
  }
  sim_.request_rebuild();
  console_.to_both(fmt::format("  {} atoms\n", sim_.particles.size()));
}

void SimulationSession::cmd_write_data(Command& c) {
  require_box(c);
  const script::Word& file = c.args.next("a data file name");
  while (!c.args.done()) {
    const std::string kw = c.args.choice("a write_data keyword", {"pair", "nocoeff"});
    if (kw == "pair") c.args.next("ii or ij");
  }
  std::string path = file.text;
  if (auto star = path.find('*'); star != std::string::npos)
    path.replace(star, 1, std::to_string(sim_.step));
  try {
    io::write_data(sim_, path, program_version);
  } catch (Error& e) {
    throw Error(e.kind(), e.message(), file.span);
  }
}

// Selects particles for set/group/velocity: atom ID | type T | group G | region R.
namespace {
std::vector<std::size_t> select_particles(core::Simulation& sim, script::ArgReader& args,
                                          const std::string& style, const script::Word& target) {
  std::vector<std::size_t> out;
  const core::Particles& p = sim.particles;
  if (style == "atom" || style == "type") {
    // `N`, `N*`, `*N`, `M*N` ranges as LAMMPS accepts.
    long long lo = 0, hi = 0;
    const std::string& t = target.text;
    const auto star = t.find('*');
    auto num = [&](const std::string& s, long long dflt) {
      if (s.empty()) return dflt;
      auto v = parse_integer(s);
      if (!v)
        args.fail(target, fmt::format("expected an {} or a range, got '{}'",
                                      style == "atom" ? "atom id" : "atom type", t));
      return *v;
    };
    if (star == std::string::npos) {
      lo = hi = num(t, 0);
    } else {
      lo = num(t.substr(0, star), 1);
      hi = num(t.substr(star + 1), std::numeric_limits<long long>::max());
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
      const long long key = style == "atom" ? p.id[i] : p.type[i];
      if (key >= lo && key <= hi) out.push_back(i);
    }
  } else if (style == "group") {
    const std::uint32_t bit = fix::group_bit_or_error(sim, target, args);
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.mask[i] & bit) out.push_back(i);
  } else {
    auto it = sim.regions.find(target.text);
    if (it == sim.regions.end()) args.fail(target, fmt::format("unknown region '{}'", target.text));
    for (std::size_t i = 0; i < p.size(); ++i)
      if (it->second->inside(p.x[i])) out.push_back(i);
  }
  return out;
}
}  // namespace

void SimulationSession::cmd_set(Command& c) {
  require_box(c);
  const std::string style = c.args.choice("what to set", {"atom", "type", "group", "region"});
  const script::Word& target = c.args.next("an ID");
  const std::vector<std::size_t> chosen = select_particles(sim_, c.args, style, target);
  if (c.args.done()) c.args.fail_expected("a set keyword");
  core::Particles& p = sim_.particles;
  while (!c.args.done()) {
    const std::string kw =
        c.args.choice("a set keyword", {"diameter", "density", "vx", "vy", "vz", "omegax", "omegay",
                                        "omegaz", "type", "x", "y", "z", "mass"});
    const double v = c.args.number(fmt::format("a value for '{}'", kw));
    if (kw == "diameter" && v < 0)
      c.args.fail(c.args.previous(), "invalid diameter in set command (must be >= 0)");
    if ((kw == "density" || kw == "mass") && !(v > 0))
      c.args.fail(c.args.previous(), fmt::format("invalid {} in set command (must be > 0)", kw));
    if (kw == "type" && (v < 1 || v > sim_.ntypes || v != std::floor(v)))
      c.args.fail(c.args.previous(),
                  fmt::format("invalid type {} in set command (1..{})", v, sim_.ntypes));
    for (std::size_t i : chosen) {
      if (kw == "diameter") {
        p.radius[i] = 0.5 * v;
        p.update_mass(i);
      } else if (kw == "density") {
        p.density[i] = v;
        p.update_mass(i);
      } else if (kw == "mass") {
        p.mass[i] = v;
      } else if (kw == "type") {
        p.type[i] = static_cast<int>(v);
      } else if (kw[0] == 'v') {
        p.v[i][kw[1] - 'x'] = v;
      } else if (kw.rfind("omega", 0) == 0) {
        p.omega[i][kw[5] - 'x'] = v;
      } else {
        p.x[i][kw[0] - 'x'] = v;
      }
    }
  }
  sim_.request_rebuild();
  console_.to_both(fmt::format("  {} settings made\n", chosen.size()));
}

void SimulationSession::cmd_group(Command& c) {
  const script::Word& name = c.args.next("a group name");
  const std::string style = c.args.choice(
      "a group style", {"region", "type", "id", "delete", "subtract", "union", "intersect"});
  if (style == "delete") {
    c.args.expect_end();
    if (name.text == "all") c.args.fail(name, "the group 'all' cannot be deleted");
    const std::uint32_t bit = fix::group_bit_or_error(sim_, name, c.args);
    // As LIGGGHTS: a group that a fix, compute or dump works on stays.
    const auto in_use = [&](const std::string& what) {
      c.args.fail(name, fmt::format("group '{}' cannot be deleted: {} uses it", name.text, what));
    };
    for (const auto& f : sim_.fixes)
      if (f->groupbit == bit) in_use(fmt::format("fix {} ({})", f->id, f->style));
    for (const auto& k : sim_.computes)
      if (k->groupbit == bit) in_use(fmt::format("compute {} ({})", k->id, k->style));
    for (const auto& d : dumps_)
      if (d->settings().groupbit == bit) in_use(fmt::format("dump {}", d->settings().id));
    for (std::uint32_t& m : sim_.particles.mask) m &= ~bit;
    sim_.groups.remove(name.text);
    return;
  }
  if (name.text == "all") c.args.fail(name, "the group 'all' cannot be changed");
  const std::uint32_t bit = sim_.groups.define(name.text);
  core::Particles& p = sim_.particles;
  std::size_t count = 0;
  if (style == "region" || style == "type" || style == "id") {
    const std::string sel = style == "id" ? "atom" : style;
    do {
      const script::Word& target =
          c.args.next(style == "region" ? "a region ID" : "an ID or range");
      for (std::size_t i : select_particles(sim_, c.args, sel, target)) p.mask[i] |= bit;
    } while (style != "region" && !c.args.done());
  } else {
    std::vector<std::uint32_t> bits;
    while (!c.args.done())
      bits.push_back(fix::group_bit_or_error(sim_, c.args.next("a group name"), c.args));
    if (bits.empty()) c.args.fail_expected("a group name");
    for (std::size_t i = 0; i < p.size(); ++i) {
      bool in = false;
      if (style == "union") {
        for (auto b : bits) in = in || (p.mask[i] & b);
      } else if (style == "intersect") {
        in = true;
        for (auto b : bits) in = in && (p.mask[i] & b);
      } else {
        in = p.mask[i] & bits[0];
        for (std::size_t k = 1; k < bits.size(); ++k) in = in && !(p.mask[i] & bits[k]);
      }
      if (in) p.mask[i] |= bit;
    }
  }
  c.args.expect_end();
  for (std::size_t i = 0; i < p.size(); ++i) count += (p.mask[i] & bit) ? 1 : 0;
  console_.to_both(fmt::format("{} atoms in group {}\n", count, name.text));
}

void SimulationSession::cmd_timestep(Command& c) {
  const double dt = c.args.number("a time step");
  if (!(dt > 0)) c.args.fail(c.args.previous(), "the time step must be > 0");
  c.args.expect_end();
  sim_.set_timestep(dt);
}

void SimulationSession::cmd_neighbor(Command& c) {
  const double skin = c.args.number("a skin distance");
  if (skin < 0) c.args.fail(c.args.previous(), "the skin must be >= 0");
  // Binning is always used: nsq and multi would give the same lists, only slower.
  c.args.choice("a neighbor style", {"bin", "nsq", "multi"});
  c.args.expect_end();
  sim_.neighbor.settings.skin = skin;
  sim_.neighbor.settings.settings_given = true;
}

void SimulationSession::cmd_neigh_modify(Command& c) {
  auto& s = sim_.neighbor.settings;
  while (!c.args.done()) {
    const std::string kw = c.args.choice(
        "a neigh_modify keyword",
        {"delay", "every", "check", "once", "one", "page", "contact_distance_factor", "binsize"});
    if (kw == "delay") {
      const long long n = c.args.integer("a delay in steps");
      if (n < 0) c.args.fail(c.args.previous(), "delay must be >= 0");
      s.delay = static_cast<int>(n);
    } else if (kw == "every") {
      const long long n = c.args.integer("a check interval in steps");
      if (n < 1) c.args.fail(c.args.previous(), "every must be >= 1");
      s.every = static_cast<int>(n);
    } else if (kw == "check") {
      s.check = c.args.yes_no();
    } else if (kw == "once") {
      c.args.yes_no();
    } else if (kw == "contact_distance_factor") {
      const double f = c.args.number("a factor");
      if (f < 1.0) c.args.fail(c.args.previous(), "contact_distance_factor must be >= 1");
      s.contact_distance_factor = f;
    } else {
      c.args.number("a value");  // one/page/binsize: sizes of LAMMPS' pages, not needed here
    }
  }
}

void SimulationSession::cmd_pair_style(Command& c) {
  const std::string style = c.args.choice("a pair style", {"gran", "none"});
  if (style == "none") {
    sim_.pair.reset();
    c.args.expect_end();
    return;
  }
  auto params = pair::parse_pair_gran(c.args);
  auto p = std::make_unique<pair::PairGran>(std::move(params));
  p->defined_at = c.name.span;
  sim_.pair = std::move(p);
  sim_.request_rebuild();
}

void SimulationSession::cmd_pair_coeff(Command& c) {
  if (!sim_.pair) c.args.fail(c.name, "pair_coeff before pair_style");
  for (int k = 0; k < 2; ++k) {
    const script::Word& w = c.args.next("an atom type or range (*, n*, *n, m*n)");
    bool ok = !w.text.empty();
    for (char ch : w.text) ok = ok && (std::isdigit(static_cast<unsigned char>(ch)) || ch == '*');
    if (!ok) c.args.fail(w, fmt::format("expected an atom type or range, got '{}'", w.text));
  }
  if (!c.args.done())
    c.args.fail(c.args.peek(),
                "incorrect args for pair coefficients: pair gran takes no coefficients (use "
                "'pair_coeff * *')");
}

// ---- fixes and computes ---------------------------------------------------------------------

void SimulationSession::cmd_fix(Command& c) {
  require_box(c);
  const script::Word& id = c.args.next("a fix ID");
  const script::Word& group = c.args.next("a group ID");
  const std::uint32_t groupbit = fix::group_bit_or_error(sim_, group, c.args);
  const script::Word& style = c.args.next("a fix style");
  auto it = fix_styles_.find(style.text);
  if (it == fix_styles_.end()) {
    std::vector<std::string> names;
    for (const auto& [k, v] : fix_styles_) names.push_back(k);
    c.args.fail(style, fmt::format("unknown fix style '{}'{}", style.text,
                                   did_you_mean(style.text, names)));
  }
  // Redefining an ID replaces the old fix in place (LIGGGHTS); a different style is allowed
  // too, except that restart state only goes to the same style.
  std::size_t position = sim_.fixes.size();
  for (std::size_t k = 0; k < sim_.fixes.size(); ++k)
    if (sim_.fixes[k]->id == id.text) position = k;
  std::unique_ptr<core::Fix> old;
  if (position < sim_.fixes.size()) old = std::move(sim_.fixes[position]);
  sim_.fixes.erase(
      sim_.fixes.begin() + static_cast<std::ptrdiff_t>(std::min(position, sim_.fixes.size())),
      sim_.fixes.begin() +
          static_cast<std::ptrdiff_t>(std::min(position + (old ? 1 : 0), sim_.fixes.size())));
  old.reset();
  fix::FixArgs args{
      sim_,        id.text,
      group.text,  groupbit,
      style,       c.args,
      c.name.span, [this](const script::Word& w) { return interp_.substitute_word(w); }};
  std::unique_ptr<core::Fix> f = it->second(args);
  f->defined_at = c.name.span;
  if (pending_restart_) claim_restart_state(*f);
  sim_.fixes.insert(
      sim_.fixes.begin() + static_cast<std::ptrdiff_t>(std::min(position, sim_.fixes.size())),
      std::move(f));
  sim_.request_rebuild();
}

void SimulationSession::cmd_unfix(Command& c) {
  const script::Word& id = c.args.next("a fix ID");
  c.args.expect_end();
  for (std::size_t k = 0; k < sim_.fixes.size(); ++k) {
    if (sim_.fixes[k]->id != id.text) continue;
    if (auto* m = dynamic_cast<fix::MeshSurface*>(sim_.fixes[k].get())) {
      for (const auto& f : sim_.fixes)
        if (f->id == m->used_by_wall)
          c.args.fail(
              id, fmt::format(
                      "cannot unfix mesh '{}' while fix {} wall/gran uses it; unfix the wall first",
                      id.text, f->id));
    }
    if (auto* w = dynamic_cast<fix::WallGran*>(sim_.fixes[k].get()))
      for (const auto& mid : w->params().mesh_ids)
        if (auto* m = dynamic_cast<fix::MeshSurface*>(sim_.find_fix(mid))) m->used_by_wall.clear();
    sim_.fixes.erase(sim_.fixes.begin() + static_cast<std::ptrdiff_t>(k));
    sim_.request_rebuild();
    return;
  }
  std::vector<std::string> names;
  for (const auto& f : sim_.fixes) names.push_back(f->id);
  c.args.fail(id, fmt::format("could not find fix ID '{}' to delete{}", id.text,
                              did_you_mean(id.text, names)));
}

void SimulationSession::cmd_fix_modify(Command& c) {
  const script::Word& id = c.args.next("a fix ID");
  core::Fix* f = sim_.find_fix(id.text);
  if (!f) {
    std::vector<std::string> names;
    for (const auto& x : sim_.fixes) names.push_back(x->id);
    c.args.fail(id, fmt::format("could not find fix_modify ID '{}'{}", id.text,
                                did_you_mean(id.text, names)));
  }
  auto* modifiable = dynamic_cast<fix::ModifiableFix*>(f);
  if (c.args.done()) c.args.fail_expected("a fix_modify option");
  while (!c.args.done()) {
    const script::Word& option = c.args.peek();
    if (option.text == "energy") {
      c.args.next("energy");
      c.args.yes_no();
      continue;
    }
    if (modifiable && modifiable->modify_option(c.args)) continue;
    std::vector<std::string> names{"energy"};
    if (modifiable)
      for (const auto& n : modifiable->modify_option_names()) names.push_back(n);
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    c.args.fail(option,
                fmt::format("unknown fix_modify option '{}' for fix {} ({}){}; valid options: {}",
                            option.text, f->id, f->style, did_you_mean(option.text, names), list));
  }
}

std::unique_ptr<core::Compute> SimulationSession::make_compute(Command& c, const std::string& id,
                                                               std::uint32_t groupbit) {
  const std::string style =
      c.args.choice("a compute style", {"ke", "erotate/sphere", "property/atom", "reduce"});
  if (style == "ke" || style == "erotate/sphere") {
    if (!c.args.done()) c.args.accept("halfstep");
    c.args.expect_end();
    if (style == "ke") return std::make_unique<compute::ComputeKe>(id, style, groupbit);
    return std::make_unique<compute::ComputeErotateSphere>(id, style, groupbit);
  }
  if (style == "property/atom") {
    std::vector<std::string> fields;
    while (!c.args.done())
      fields.push_back(c.args.choice("a per-particle field", compute::particle_field_names()));
    if (fields.empty()) c.args.fail_expected("a per-particle field");
    return std::make_unique<compute::ComputePropertyAtom>(id, groupbit, std::move(fields));
  }
  const std::string mode = c.args.choice("a reduce mode", {"sum", "min", "max", "ave"});
  compute::ComputeReduce::Mode m = mode == "sum"   ? compute::ComputeReduce::Mode::sum
                                   : mode == "min" ? compute::ComputeReduce::Mode::min
                                   : mode == "max" ? compute::ComputeReduce::Mode::max
                                                   : compute::ComputeReduce::Mode::ave;
  std::vector<compute::PeratomSource> inputs;
  while (!c.args.done()) {
    const script::Word& w = c.args.next("a per-particle input");
    if (auto get = compute::particle_field_accessor(w.text)) {
      inputs.push_back([get](core::Simulation& s, std::vector<double>& out) {
        out.resize(s.particles.size());
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = get(s, i);
      });
    } else if (w.text.rfind("v_", 0) == 0) {
      const std::string name = w.text.substr(2);
      const SourceSpan span = w.span;
      inputs.push_back([this, name, span](core::Simulation&, std::vector<double>& out) {
        interp_.variables().evaluate_atoms(name, span, out);
      });
    } else if (w.text.rfind("c_", 0) == 0) {
      std::string ref = w.text.substr(2);
      int column = 0;
      if (auto open = ref.find('['); open != std::string::npos) {
        auto n = parse_integer(ref.substr(open + 1, ref.size() - open - 2));
        if (!n || ref.back() != ']' || *n < 1)
          c.args.fail(w, fmt::format("bad compute reference '{}'", w.text));
        column = static_cast<int>(*n) - 1;
        ref = ref.substr(0, open);
      }
      core::Compute* src = sim_.find_compute(ref);
      if (!src || src->peratom_columns() <= column)
        c.args.fail(w, fmt::format("compute '{}' does not exist or has no per-particle column {}",
                                   ref, column + 1));
      inputs.push_back([src, column](core::Simulation& s, std::vector<double>& out) {
        src->peratom(s, column, out);
      });
    } else {
      c.args.fail(w, fmt::format("expected a per-particle field, c_ID or v_name, got '{}'{}",
                                 w.text, did_you_mean(w.text, compute::particle_field_names())));
    }
  }
  if (inputs.empty()) c.args.fail_expected("a per-particle input");
  return std::make_unique<compute::ComputeReduce>(id, groupbit, m, std::move(inputs));
}

void SimulationSession::cmd_compute(Command& c) {
  require_box(c);
  const script::Word& id = c.args.next("a compute ID");
  if (sim_.find_compute(id.text)) c.args.fail(id, fmt::format("reuse of compute ID '{}'", id.text));
  const script::Word& group = c.args.next("a group ID");
  const std::uint32_t groupbit = fix::group_bit_or_error(sim_, group, c.args);
  auto comp = make_compute(c, id.text, groupbit);
  comp->defined_at = c.name.span;
  sim_.computes.push_back(std::move(comp));
}

void SimulationSession::cmd_uncompute(Command& c) {
  const script::Word& id = c.args.next("a compute ID");
  c.args.expect_end();
  for (std::size_t k = 0; k < sim_.computes.size(); ++k)
    if (sim_.computes[k]->id == id.text) {
      sim_.computes.erase(sim_.computes.begin() + static_cast<std::ptrdiff_t>(k));
      return;
    }
  c.args.fail(id, fmt::format("could not find compute ID '{}' to delete", id.text));
}

// ---- output and runs ------------------------------------------------------------------------

void SimulationSession::cmd_thermo(Command& c) {
  const script::Word& w = c.args.next("a thermo interval");
  c.args.expect_end();
  if (w.text.rfind("v_", 0) == 0) {
    thermo_settings_.every_variable = w.text.substr(2);
    return;
  }
  auto n = parse_integer(w.text);
  if (!n || *n < 0)
    c.args.fail(w,
                fmt::format("expected a thermo interval (a whole number >= 0 or v_name), got '{}'",
                            w.text));
  thermo_settings_.every = *n;
  thermo_settings_.every_variable.clear();
}

void SimulationSession::cmd_thermo_style(Command& c) {
  const std::string style = c.args.choice("a thermo style", {"one", "custom", "multi"});
  std::vector<std::string> keywords;
  if (style == "one" || style == "multi") {
    keywords = {"step", "atoms", "ke", "cpu"};
    c.args.expect_end();
  } else {
    while (!c.args.done()) {
      const script::Word& w = c.args.next("a thermo keyword");
      // Check now, so the error points at the word.
      // Check now, so the error points at the word; references to fixes, computes and
      // variables defined later are checked at the next run.
      const bool reference = w.text.size() > 2 && w.text[1] == '_' &&
                             (w.text[0] == 'c' || w.text[0] == 'f' || w.text[0] == 'v');
      if (!reference)
        io::make_thermo_column(sim_, w.text, [&](const std::string& msg) { c.args.fail(w, msg); });
      keywords.push_back(w.text);
    }
    if (keywords.empty()) c.args.fail_expected("at least one thermo keyword");
  }
  thermo_settings_.keywords = keywords;
  thermo_settings_.format_column.clear();
  thermo_style_at_ = c.name.span;
}

void SimulationSession::cmd_thermo_modify(Command& c) {
  while (!c.args.done()) {
    const std::string kw = c.args.choice(
        "a thermo_modify keyword",
        {"lost", "norm", "flush", "format", "line", "every", "lost/bond", "temp", "press"});
    if (kw == "lost") {
      const std::string p = c.args.choice("a lost policy", {"ignore", "warn", "error"});
      sim_.lost_policy = p == "error"
                             ? core::LostPolicy::error
                             : (p == "warn" ? core::LostPolicy::warn : core::LostPolicy::ignore);
    } else if (kw == "norm") {
      thermo_settings_.norm = c.args.yes_no();
    } else if (kw == "flush") {
      thermo_settings_.flush = c.args.yes_no();
    } else if (kw == "line") {
      c.args.choice("a line style", {"one"});
    } else if (kw == "format") {
      const script::Word& which = c.args.next("'int', 'float' or a column number");
      const script::Word& fmt_word = c.args.next("a printf format");
      if (fmt_word.text.find('%') == std::string::npos)
        c.args.fail(fmt_word, "a thermo format needs a % conversion");
      if (which.text == "int") {
        thermo_settings_.format_int = fmt_word.text;
      } else if (which.text == "float") {
        thermo_settings_.format_float = fmt_word.text;
      } else if (auto n = parse_integer(which.text); n && *n >= 1) {
        thermo_settings_.format_column[static_cast<int>(*n)] = fmt_word.text;
      } else {
        c.args.fail(
            which, fmt::format("expected 'int', 'float' or a column number, got '{}'", which.text));
      }
    } else if (kw == "lost/bond") {
      c.args.next("a policy");
    } else {
      c.args.fail(c.args.previous(), fmt::format("thermo_modify {} is not supported: granular runs "
                                                 "have no temperature or pressure compute",
                                                 kw));
    }
  }
}

void SimulationSession::run_steps(const core::RunOptions& options, const SourceSpan& at) {
  thermo_.configure(sim_, [&](const std::string& msg) {
    script_error(thermo_style_at_.valid() ? thermo_style_at_ : at, msg);
  });
  if (pending_restart_) finish_pending_restart();
  pending_restart_ = false;
  if (options.pre || !sim_.first_run_done) fix::report_timestep_at_run_start(sim_);
  sim_.run(options);
  if (stop_requested()) stop_run(at);
}

void SimulationSession::cmd_run(Command& c) {
  require_box(c);
  const long long n = c.args.integer("the number of steps");
  core::RunOptions o;
  bool upto = false;
  std::vector<const script::Word*> every_commands;
  long long every = 0;
  while (!c.args.done()) {
    const std::string kw =
        c.args.choice("a run keyword", {"upto", "start", "stop", "pre", "post", "every"});
    if (kw == "upto") {
      upto = true;
    } else if (kw == "start") {
      o.start_step = c.args.integer("a start step");
    } else if (kw == "stop") {
      o.stop_step = c.args.integer("a stop step");
    } else if (kw == "pre") {
      o.pre = c.args.yes_no();
    } else if (kw == "post") {
      o.post = c.args.yes_no();
    } else {
      every = c.args.integer("a chunk length in steps");
      if (every < 1) c.args.fail(c.args.previous(), "run every needs a chunk length >= 1");
      while (!c.args.done()) every_commands.push_back(&c.args.next("a command"));
      if (every_commands.size() == 1 && every_commands[0]->text == "NULL") every_commands.clear();
    }
  }
  long long steps = upto ? n - sim_.step : n;
  if (steps < 0)
    c.args.fail(c.args.words()[0],
                upto ? "run upto a step before the current one" : "invalid run command N value");
  if (o.start_step >= 0 && o.start_step > sim_.step)
    c.args.fail(c.name, "run command start value is after start of run");
  if (o.stop_step >= 0 && o.stop_step < sim_.step + steps)
    c.args.fail(c.name, "run command stop value is before end of run");
  steps = std::min<long long>(steps, step_limit_);
  if (every == 0) {
    o.steps = steps;
    run_steps(o, c.name.span);
    return;
  }
  if (o.start_step < 0) o.start_step = sim_.step;
  if (o.stop_step < 0) o.stop_step = sim_.step + steps;
  // The chunks continue one run: forces stay current between them, so the steps are the
  // same as an uninterrupted run.
  long long remaining = steps;
  while (remaining > 0) {
    core::RunOptions chunk = o;
    chunk.steps = std::min(every, remaining);
    run_steps(chunk, c.name.span);
    remaining -= chunk.steps;
    if (remaining > 0)
      for (const script::Word* w : every_commands) interp_.execute_word(*w);
  }
}

void SimulationSession::cmd_reset_timestep(Command& c) {
  const long long n = c.args.integer("a step number");
  if (n < 0) c.args.fail(c.args.previous(), "the step number must be >= 0");
  c.args.expect_end();
  sim_.atime = sim_.time();
  sim_.atimestep = n;
  sim_.step = n;
}

void SimulationSession::cmd_velocity(Command& c) {
  require_box(c);
  const script::Word& group = c.args.next("a group ID");
  const std::uint32_t bit = fix::group_bit_or_error(sim_, group, c.args);
  const std::string style = c.args.choice("a velocity style", {"set", "zero"});
  core::Particles& p = sim_.particles;
  if (style == "zero") {
    const std::string what = c.args.choice("'linear' or 'angular'", {"linear", "angular"});
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.mask[i] & bit) (what == "linear" ? p.v[i] : p.omega[i]) = Vec3{};
  } else {
    double comp[3];
    bool given[3];
    for (int d = 0; d < 3; ++d) {
      const script::Word& w = c.args.next("a velocity component or NULL");
      given[d] = w.text != "NULL";
      if (given[d]) {
        auto v = parse_double(w.text);
        if (!v)
          c.args.fail(w, fmt::format("expected a velocity component or NULL, got '{}'", w.text));
        comp[d] = *v;
      }
    }
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.mask[i] & bit)
        for (int d = 0; d < 3; ++d)
          if (given[d]) p.v[i][d] = comp[d];
  }
  while (!c.args.done()) {
    const std::string kw = c.args.choice("a velocity keyword", {"units", "sum"});
    if (kw == "units")
      c.args.choice("'box'", {"box"});
    else
      c.args.yes_no();
  }
}

}  // namespace servodem::interp
