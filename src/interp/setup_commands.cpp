// The set-up commands: units, atom_style, atom_modify, boundary, newton, communicate, region,
// create_box, read_data, write_data, set, group, timestep, neighbor, neigh_modify
// (create_atoms, delete_atoms and velocity are in particle_commands.cpp).

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/lookup.h"
#include "interp/sim_session.h"
#include "io/data_file.h"
#include "io/dump_base.h"
#include "util/error.h"
#include "util/strings.h"

namespace servodem::interp {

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

SimulationSession::Boundaries SimulationSession::read_boundary(script::ArgReader& args) {
  Boundaries out{};
  for (int d = 0; d < 3; ++d) {
    const script::Word& w =
        args.next(fmt::format("a boundary style for {} (p, f, s or m)", char('x' + d)));
    if (w.text.size() < 1 || w.text.size() > 2)
      args.fail(w, fmt::format("expected one or two of p, f, s, m, got '{}'", w.text));
    for (int side = 0; side < 2; ++side) {
      const char ch = w.text[w.text.size() == 1 ? 0 : static_cast<std::size_t>(side)];
      if (ch != 'p' && ch != 'f' && ch != 's' && ch != 'm')
        args.fail(w, fmt::format("unknown boundary style '{}'; expected p, f, s or m", ch));
      out[static_cast<std::size_t>(d)][static_cast<std::size_t>(side)] =
          static_cast<core::BoundaryStyle>(ch);
    }
    if ((w.text[0] == 'p') != (w.text.back() == 'p'))
      args.fail(w, "both sides of a periodic dimension must be periodic");
  }
  return out;
}

void SimulationSession::cmd_boundary(Command& c) {
  require_no_box(c);
  sim_.box.boundary = read_boundary(c.args);
  c.args.expect_end();
}

void SimulationSession::cmd_newton(Command& c) {
  sim_.newton_pair = c.args.choice("'on' or 'off'", {"on", "off"}) == "on";
  if (!c.args.done()) c.args.choice("'on' or 'off'", {"on", "off"});
  c.args.expect_end();
}

void SimulationSession::cmd_hard_particles(Command& c) {
  // LIGGGHTS' top-level switches for Young's moduli outside 5e6..1e9 Pa (si), read at run
  // start by every contact law.
  const bool on = c.args.choice("'yes' or 'no'", {"yes", "no"}) == "yes";
  c.args.expect_end();
  (c.name.text == "hard_particles" ? sim_.hard_particles : sim_.soft_particles) = on;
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
  const core::RegionFactory& make = script::read_style(
      c.args, "a region style", "region", region_styles_, core::liggghts_only_region_styles());
  const std::string style = c.args.previous().text;
  core::RegionArgs args{sim_.box, c.args, &sim_.regions};
  std::unique_ptr<core::Region> region = make(args);
  core::read_region_keywords(*region, c.args);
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
  const core::Region& region = core::region_or_error(
      sim_, rid.text, rid.span, fmt::format("create_box: region '{}' does not exist", rid.text));
  Vec3 lo, hi;
  if (!region.bounding_box(lo, hi))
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

void SimulationSession::cmd_read_data(Command& c) {
  require_no_box(c);
  const script::Word& file = c.args.next("a data file name");
  c.args.expect_end();
  at_location(file.span, [&] { io::read_data(sim_, file.text); });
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
  const std::string path = io::snapshot_path(file.text, sim_.step);
  at_location(file.span, [&] { io::write_data(sim_, path, program_version); });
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
    const core::Region& region = core::region_or_error(
        sim, target.text, target.span, fmt::format("unknown region '{}'", target.text));
    for (std::size_t i = 0; i < p.size(); ++i)
      if (region.inside(p.x[i])) out.push_back(i);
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
                                        "omegaz", "type", "x", "y", "z", "mass", "property/atom"});
    if (kw == "property/atom") {
      // `property/atom NAME v1 [v2 …]`: one value per component of a fix property/atom.
      const script::Word& name = c.args.next("a property/atom name");
      core::ParticleProperty* q = p.find_property(name.text);
      if (!q) {
        std::vector<std::string> names;
        for (const auto& r : p.properties) names.push_back(r.name);
        c.args.fail(name, fmt::format("there is no fix property/atom named '{}'{}", name.text,
                                      did_you_mean(name.text, names)));
      }
      std::vector<double> values;
      for (std::size_t k = 0; k < q->width(); ++k)
        values.push_back(c.args.number(fmt::format("value {} of property/atom '{}' ({} in all)",
                                                   k + 1, name.text, q->width())));
      for (std::size_t i : chosen)
        std::copy(values.begin(), values.end(),
                  q->values.begin() + static_cast<std::ptrdiff_t>(i * q->width()));
      continue;
    }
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

namespace {

/// An integer of a group's id or type list [-], as LIGGGHTS reads it but strict: "1*2" (which
/// its atoi reads as 1) is an error here, not a silent 1.
long long group_number(script::ArgReader& args, const script::Word& w, std::string_view text) {
  const auto v = parse_integer(text);
  if (!v)
    args.fail(w, fmt::format("expected an integer, a range A:B or A:B:C, or one of < <= > >= "
                             "== != <>, got '{}'{}",
                             w.text,
                             w.text.find('*') != std::string::npos
                                 ? " (LIGGGHTS 3.8 reads 'A*B' in a group as A alone; a range "
                                   "is A:B)"
                                 : ""));
  return *v;
}

}  // namespace

void SimulationSession::select_by_number(Command& c, const std::string& style, std::uint32_t bit) {
  core::Particles& p = sim_.particles;
  auto key = [&](std::size_t i) -> long long {
    return style == "id" ? static_cast<long long>(p.id[i]) : p.type[i];
  };
  const script::Word& first = c.args.next("an ID, a range or a comparison");
  static const std::vector<std::string> comparisons = {"<", "<=", ">", ">=", "==", "!=", "<>"};
  const auto op = std::find(comparisons.begin(), comparisons.end(), first.text);
  if (op != comparisons.end()) {
    // `group G id|type OP N` (`<> A B`: A ≤ key ≤ B), one comparison and nothing after it.
    const script::Word& w1 = c.args.next("a number");
    const long long a = group_number(c.args, w1, w1.text);
    long long b = a;
    if (first.text == "<>") {
      const script::Word& w2 = c.args.next("the upper end of the range");
      b = group_number(c.args, w2, w2.text);
    }
    if (first.text == "!=")
      // LIGGGHTS 3.8's group command selects the atoms *equal* to the value for `!=` (its
      // test is written as ==); servodem does the same, so a script gives one group in both.
      console_.warning_at(first.span,
                          "LIGGGHTS 3.8 selects the atoms equal to the value with '!=' (as "
                          "'=='); servodem does the same. For the others use two groups and "
                          "'group … subtract'");
    const std::string& o = first.text;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const long long k = key(i);
      const bool in = o == "<"    ? k < a
                      : o == "<=" ? k <= a
                      : o == ">"  ? k > a
                      : o == ">=" ? k >= a
                      : o == "<>" ? (k >= a && k <= b)
                                  : k == a;  // == and (as LIGGGHTS) !=
      if (in) p.mask[i] |= bit;
    }
    return;
  }
  // A list of values, each N, A:B or A:B:C (from A to B by C).
  const script::Word* w = &first;
  for (;;) {
    const std::string& t = w->text;
    long long lo = 0, hi = 0, stride = 1;
    const auto colon = t.find(':');
    if (colon == std::string::npos) {
      lo = hi = group_number(c.args, *w, t);
    } else {
      const auto colon2 = t.find(':', colon + 1);
      lo = group_number(c.args, *w, std::string_view(t).substr(0, colon));
      hi = group_number(
          c.args, *w,
          std::string_view(t).substr(
              colon + 1, colon2 == std::string::npos ? std::string::npos : colon2 - colon - 1));
      if (colon2 != std::string::npos) {
        stride = group_number(c.args, *w, std::string_view(t).substr(colon2 + 1));
        if (stride <= 0) c.args.fail(*w, "the stride of A:B:C must be positive");
      }
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
      const long long k = key(i);
      if (k >= lo && k <= hi && (k - lo) % stride == 0) p.mask[i] |= bit;
    }
    if (c.args.done()) break;
    w = &c.args.next("an ID or a range");
  }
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
  if (style == "region") {
    const script::Word& target = c.args.next("a region ID");
    for (std::size_t i : select_particles(sim_, c.args, "region", target)) p.mask[i] |= bit;
  } else if (style == "type" || style == "id") {
    select_by_number(c, style, bit);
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

}  // namespace servodem::interp
