// The particle set-up commands of LIGGGHTS 3.8: create_atoms (single, random), delete_atoms
// (group, region, overlap) and velocity (set, ramp, zero).

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/lookup.h"
#include "fix/random_park.h"
#include "interp/sim_session.h"
#include "util/error.h"
#include "util/strings.h"

namespace servodem::interp {

namespace {

// `units box|lattice`: servodem has no lattice command, so only box scales (by 1).
void read_units_box(script::ArgReader& args, const char* command) {
  if (args.choice("'box' or 'lattice'", {"box", "lattice"}) == "lattice")
    args.fail(args.previous(), fmt::format("{}: units lattice needs a lattice, which servodem "
                                           "does not have (granular scripts use units box)",
                                           command));
}

// Wraps x into the box along periodic dimensions (create_atoms `remap yes`).
Vec3 remap_periodic(const core::Box& box, Vec3 x) {
  for (int d = 0; d < 3; ++d) {
    if (!box.periodic(d)) continue;
    const double len = box.hi[d] - box.lo[d];
    x[d] -= len * std::floor((x[d] - box.lo[d]) / len);
    if (x[d] >= box.hi[d]) x[d] = box.lo[d];
  }
  return x;
}

bool in_box(const core::Box& box, const Vec3& x) {
  for (int d = 0; d < 3; ++d)
    if (!(x[d] >= box.lo[d] && x[d] < box.hi[d])) return false;
  return true;
}

}  // namespace

void SimulationSession::cmd_create_atoms(Command& c) {
  require_box(c);
  const long long type = c.args.integer("an atom type");
  if (type < 1 || type > sim_.ntypes)
    c.args.fail(c.args.previous(), fmt::format("atom type {} is outside 1..{}", type, sim_.ntypes));
  const std::string style =
      c.args.choice("a create_atoms style", {"single", "random", "box", "region"});
  if (style == "box" || style == "region")
    c.args.fail(c.args.previous(),
                fmt::format("create_atoms {} fills a lattice, which servodem does not have "
                            "(LIGGGHTS: \"Cannot create atoms with undefined lattice\"); use "
                            "create_atoms single or random, or an insertion fix",
                            style));
  Vec3 x;
  long long count = 0;
  const core::Region* region = nullptr;
  if (style == "single") {
    x = c.args.vec3("a coordinate");
  } else {
    count = c.args.integer("the number of atoms");
    if (count < 0) c.args.fail(c.args.previous(), "the number of atoms must be >= 0");
    // LIGGGHTS 3.8 seeds its generator with N, not with the seed word (which it never reads),
    // so N must pass the seed rule.
    const std::string why = fix::seed_error(count);
    if (!why.empty())
      c.args.fail(c.args.previous(),
                  why + " (LIGGGHTS 3.8's create_atoms random uses N as the seed)");
    c.args.next("a seed");
    const script::Word& rid = c.args.next("a region ID or NULL");
    if (rid.text != "NULL")
      region =
          &core::region_or_error(sim_, rid.text, rid.span,
                                 fmt::format("create_atoms: region '{}' does not exist", rid.text));
  }
  bool remap = false;
  while (!c.args.done()) {
    const std::string kw = c.args.choice("a create_atoms keyword", {"units", "remap", "basis"});
    if (kw == "units")
      read_units_box(c.args, "create_atoms");
    else if (kw == "remap")
      remap = c.args.yes_no();
    else
      c.args.fail(c.args.previous(),
                  "create_atoms basis needs a lattice, which servodem does not have");
  }
  // LIGGGHTS' defaults for a new granular atom: radius 0.5, density 1.
  const auto add = [&](const Vec3& at) {
    sim_.particles.add(sim_.particles.max_id() + 1, static_cast<int>(type), at, 0.5, 1.0);
  };
  std::int64_t created = 0;
  if (style == "single") {
    if (remap) x = remap_periodic(sim_.box, x);
    if (in_box(sim_.box, x)) {
      add(x);
      created = 1;
    }
  } else {
    // As LIGGGHTS draws: uniform in the box cut to the region's bounding box, until the point
    // is in the region.
    Vec3 lo = sim_.box.lo, hi = sim_.box.hi, rlo, rhi;
    if (region && region->bounding_box(rlo, rhi))
      for (int d = 0; d < 3; ++d) {
        lo[d] = std::max(lo[d], rlo[d]);
        hi[d] = std::min(hi[d], rhi[d]);
      }
    if (lo.x > hi.x || lo.y > hi.y || lo.z > hi.z)
      c.args.fail(c.name, "create_atoms random: the region does not overlap the box");
    fix::RandomPark rng(count);
    for (long long k = 0; k < count; ++k) {
      int draw = 0;
      do {
        x = rng.point_in(lo, hi);
        if (++draw > 10'000'000)
          c.args.fail(c.name, "create_atoms random: no point of the region found in 1e7 draws");
      } while (region && !region->inside(x));
      if (in_box(sim_.box, x)) {
        add(x);
        ++created;
      }
    }
  }
  if (created) sim_.request_rebuild();
  console_.to_both(fmt::format("Created {} atoms\n", created));
}

void SimulationSession::cmd_delete_atoms(Command& c) {
  require_box(c);
  const std::string style =
      c.args.choice("a delete_atoms style", {"group", "region", "overlap", "porosity"});
  core::Particles& p = sim_.particles;
  const std::size_t n = p.size();
  std::vector<char> remove(n, 0);
  if (style == "group") {
    const std::uint32_t bit = fix::group_bit_or_error(sim_, c.args.next("a group ID"), c.args);
    for (std::size_t i = 0; i < n; ++i) remove[i] = (p.mask[i] & bit) ? 1 : 0;
  } else if (style == "region") {
    const script::Word& rid = c.args.next("a region ID");
    const core::Region& region =
        core::region_or_error(sim_, rid.text, rid.span,
                              fmt::format("delete_atoms: region '{}' does not exist", rid.text));
    for (std::size_t i = 0; i < n; ++i) remove[i] = region.inside(p.x[i]) ? 1 : 0;
  } else if (style == "overlap") {
    const double cut = c.args.number("a cutoff distance");
    const script::Word& cut_word = c.args.previous();
    const std::uint32_t bit1 = fix::group_bit_or_error(sim_, c.args.next("a group ID"), c.args);
    const std::uint32_t bit2 = fix::group_bit_or_error(sim_, c.args.next("a group ID"), c.args);
    if (!sim_.pair)
      c.args.fail(c.name,
                  "delete_atoms overlap needs a pair style (as LIGGGHTS, which builds "
                  "its neighbour list)");
    const double reach = 2.0 * sim_.max_radius() + sim_.neighbor.settings.skin;
    if (cut > reach)
      c.args.fail(cut_word, fmt::format("delete_atoms cutoff {} m > neighbor cutoff {} m "
                                        "(2 x largest radius + skin)",
                                        cut, reach));
    remove = overlap_deletions(cut, bit1, bit2);
  } else {
    c.args.fail(c.args.previous(),
                "delete_atoms porosity draws with LIGGGHTS' Marsaglia generator, which servodem "
                "does not have; use delete_atoms region or group");
  }
  bool compress = true;
  while (!c.args.done()) {
    const std::string kw = c.args.choice("a delete_atoms keyword", {"compress", "mol"});
    if (kw == "compress") {
      compress = c.args.yes_no();
    } else if (c.args.yes_no()) {
      c.args.fail(c.args.previous(),
                  "delete_atoms mol yes needs molecule ids, which granular atoms do not have");
    }
  }
  const std::int64_t deleted = std::count(remove.begin(), remove.end(), 1);
  if (deleted) {
    // As LIGGGHTS: each hole is filled by the last particle, so the storage order (which
    // later overlap deletions and `compress` numbering follow) is LIGGGHTS' own.
    std::vector<std::uint32_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
    std::size_t kept = n;
    for (std::size_t i = 0; i < kept;) {
      if (remove[order[i]])
        std::swap(order[i], order[--kept]);
      else
        ++i;
    }
    p.permute(order);
    std::vector<char> tail(n, 0);
    std::fill(tail.begin() + static_cast<std::ptrdiff_t>(kept), tail.end(), 1);
    sim_.remove_particles(tail);
    if (compress) {
      // The survivors numbered 1..N in storage order (LIGGGHTS' tag_extend).
      std::vector<core::ParticleId> ids(kept);
      for (std::size_t k = 0; k < kept; ++k) ids[k] = static_cast<core::ParticleId>(k + 1);
      sim_.renumber_particles(ids);
    }
  }
  sim_.forces_current = false;
  console_.to_both(
      fmt::format("Deleted {} atoms, new total = {}\n", deleted, sim_.particles.size()));
}

std::vector<char> SimulationSession::overlap_deletions(double cut, std::uint32_t bit1,
                                                       std::uint32_t bit2) const {
  const core::Particles& p = sim_.particles;
  const core::Box& box = sim_.box;
  const std::size_t n = p.size();
  std::vector<char> remove(n, 0);
  if (!(cut > 0) || n == 0) return remove;
  // Cells at least `cut` wide; a periodic dimension wraps around.
  int cells[3];
  double width[3];
  for (int d = 0; d < 3; ++d) {
    const double len = box.hi[d] - box.lo[d];
    cells[d] = std::clamp(static_cast<int>(len / cut), 1, 1000);
    width[d] = len / cells[d];
  }
  const auto cell_of = [&](const Vec3& x, int d) {
    return std::clamp(static_cast<int>(std::floor((x[d] - box.lo[d]) / width[d])), 0, cells[d] - 1);
  };
  const auto key = [&](int i, int j, int k) {
    return (static_cast<std::int64_t>(k) * cells[1] + j) * cells[0] + i;
  };
  std::unordered_map<std::int64_t, std::vector<std::size_t>> bins;
  for (std::size_t i = 0; i < n; ++i)
    bins[key(cell_of(p.x[i], 0), cell_of(p.x[i], 1), cell_of(p.x[i], 2))].push_back(i);
  // LIGGGHTS' rule: in local order, atom i in group 1 goes if an atom j in group 2 closer than
  // cut is not gone yet; across a periodic face (j a ghost) only the smaller id of a pair that
  // could go either way goes.
  for (std::size_t i = 0; i < n; ++i) {
    if (!(p.mask[i] & bit1)) continue;
    int lo[3], hi[3];
    for (int d = 0; d < 3; ++d) {
      const int c0 = cell_of(p.x[i], d);
      lo[d] = c0 - 1;
      hi[d] = c0 + 1;
      if (cells[d] < 3) {  // every cell is a neighbour
        lo[d] = 0;
        hi[d] = cells[d] - 1;
      }
    }
    bool gone = false;
    std::vector<std::int64_t> seen;
    for (int ck = lo[2]; ck <= hi[2] && !gone; ++ck)
      for (int cj = lo[1]; cj <= hi[1] && !gone; ++cj)
        for (int ci = lo[0]; ci <= hi[0] && !gone; ++ci) {
          int idx[3] = {ci, cj, ck};
          bool skip = false;
          for (int d = 0; d < 3; ++d) {
            if (idx[d] >= 0 && idx[d] < cells[d]) continue;
            if (!box.periodic(d)) skip = true;
            idx[d] = (idx[d] + cells[d]) % cells[d];
          }
          if (skip) continue;
          const std::int64_t kk = key(idx[0], idx[1], idx[2]);
          if (std::find(seen.begin(), seen.end(), kk) != seen.end()) continue;
          seen.push_back(kk);
          auto it = bins.find(kk);
          if (it == bins.end()) continue;
          for (std::size_t j : it->second) {
            if (j == i || !(p.mask[j] & bit2)) continue;
            Vec3 dx = p.x[i] - p.x[j];
            bool ghost = false;
            for (int d = 0; d < 3; ++d) {
              if (!box.periodic(d)) continue;
              const double len = box.hi[d] - box.lo[d];
              if (dx[d] > 0.5 * len) {
                dx[d] -= len;
                ghost = true;
              } else if (dx[d] < -0.5 * len) {
                dx[d] += len;
                ghost = true;
              }
            }
            if (norm2(dx) >= cut * cut) continue;
            if (!ghost) {
              if (remove[j]) continue;
            } else if ((p.mask[i] & bit2) && (p.mask[j] & bit1) && p.id[i] > p.id[j]) {
              continue;
            }
            gone = true;
            break;
          }
        }
    remove[i] = gone ? 1 : 0;
  }
  return remove;
}

void SimulationSession::cmd_velocity(Command& c) {
  require_box(c);
  const script::Word& group = c.args.next("a group ID");
  const std::uint32_t bit = fix::group_bit_or_error(sim_, group, c.args);
  if (!c.args.done() && (c.args.peek().text == "create" || c.args.peek().text == "scale"))
    c.args.fail(c.args.peek(), fmt::format("velocity {} is not in LIGGGHTS 3.8, whose velocity "
                                           "command has set, ramp, zero and setAngular",
                                           c.args.peek().text));
  const std::string style =
      c.args.choice("a velocity style", {"set", "ramp", "zero", "setAngular"});
  if (style == "setAngular")
    c.args.fail(c.args.previous(),
                "velocity setAngular sets the angular momentum of "
                "ellipsoids (atom_style ellipsoid), which granular atoms do "
                "not have; use set ID omegax/omegay/omegaz");
  core::Particles& p = sim_.particles;
  if (p.size() == 0) c.args.fail(c.name, "velocity command with no atoms existing");
  // The style's own words first; the keywords after them act on every style, so they are
  // read before anything changes (as LIGGGHTS does).
  const std::size_t style_words = c.args.position();
  const int nstyle = style == "set" ? 3 : style == "ramp" ? 6 : 1;
  for (int k = 0; k < nstyle; ++k)
    c.args.next(style == "zero" ? "'linear' or 'angular'" : "a value");
  bool sum = false;
  while (!c.args.done()) {
    const std::string kw = c.args.choice("a velocity keyword",
                                         {"dist", "sum", "mom", "rot", "loop", "rigid", "units"});
    // dist, mom, rot and loop shape `velocity create`, which 3.8 does not have: checked only.
    if (kw == "dist")
      c.args.choice("'uniform' or 'gaussian'", {"uniform", "gaussian"});
    else if (kw == "sum")
      sum = c.args.yes_no();
    else if (kw == "mom" || kw == "rot")
      c.args.yes_no();
    else if (kw == "loop")
      c.args.choice("'all', 'local' or 'geom'", {"all", "local", "geom"});
    else if (kw == "units")
      read_units_box(c.args, "velocity");
    else {
      const script::Word& fid = c.args.next("a fix ID");
      if (!sim_.find_fix(fid.text))
        c.args.fail(fid, fmt::format("fix ID '{}' for velocity does not exist", fid.text));
      if (style == "zero")
        c.args.fail(fid, fmt::format("velocity rigid: fix '{}' is not a rigid-body fix (servodem "
                                     "has none)",
                                     fid.text));
    }
  }
  const std::size_t end = c.args.position();
  c.args.rewind_to(style_words);
  const std::size_t n = p.size();
  const auto apply = [&](Vec3& v, int d, double value) { v[d] = sum ? v[d] + value : value; };
  if (style == "set") {
    // Each component: a number, NULL (left alone), or v_name (equal- or atom-style).
    std::vector<double> field[3];
    double constant[3] = {0, 0, 0};
    bool given[3] = {false, false, false};
    for (int d = 0; d < 3; ++d) {
      const script::Word& w = c.args.next("a velocity component, NULL or v_name");
      if (w.text == "NULL") continue;
      given[d] = true;
      if (w.text.rfind("v_", 0) == 0) {
        Variables& vars = interp_.variables();
        const std::string name = w.text.substr(2);
        if (!vars.exists(name))
          c.args.fail(w, fmt::format("variable '{}' for velocity set does not exist", name));
        if (vars.style(name) == VariableStyle::atom)
          vars.evaluate_atoms(name, w.span, field[d]);
        else if (vars.style(name) == VariableStyle::equal)
          constant[d] = vars.evaluate(name, w.span);
        else
          c.args.fail(w, fmt::format("variable '{}' for velocity set must be equal- or "
                                     "atom-style",
                                     name));
        continue;
      }
      auto v = parse_double(w.text);
      if (!v)
        c.args.fail(w, fmt::format("expected a velocity component or NULL, got '{}'", w.text));
      constant[d] = *v;
    }
    for (std::size_t i = 0; i < n; ++i)
      if (p.mask[i] & bit)
        for (int d = 0; d < 3; ++d)
          if (given[d]) apply(p.v[i], d, field[d].empty() ? constant[d] : field[d][i]);
  } else if (style == "ramp") {
    const int vdim = c.args.choice("vx, vy or vz", {"vx", "vy", "vz"})[1] - 'x';
    const double vlo = c.args.number("the low velocity [m/s]");
    const double vhi = c.args.number("the high velocity [m/s]");
    const int cdim = c.args.choice("x, y or z", {"x", "y", "z"})[0] - 'x';
    const double clo = c.args.number("the low coordinate [m]");
    const double chi = c.args.number("the high coordinate [m]");
    for (std::size_t i = 0; i < n; ++i) {
      if (!(p.mask[i] & bit)) continue;
      const double fraction = std::clamp((p.x[i][cdim] - clo) / (chi - clo), 0.0, 1.0);
      apply(p.v[i], vdim, vlo + fraction * (vhi - vlo));
    }
  } else {
    const bool linear = c.args.choice("'linear' or 'angular'", {"linear", "angular"}) == "linear";
    zero_group_motion(c, bit, linear);
  }
  c.args.rewind_to(end);
  sim_.forces_current = false;
}

// LIGGGHTS' velocity zero: takes the group's centre-of-mass velocity (linear) or its rigid
// rotation about the centre of mass, with point-mass inertia (angular), out of every
// particle's velocity. The particles' own spins are left alone.
void SimulationSession::zero_group_motion(Command& c, std::uint32_t bit, bool linear) {
  core::Particles& p = sim_.particles;
  const std::size_t n = p.size();
  double mass = 0;
  Vec3 mv, mx;
  std::size_t count = 0;
  const auto unwrapped = [&](std::size_t i) {
    Vec3 x = p.x[i];
    for (int d = 0; d < 3; ++d) x[d] += p.image[i][d] * (sim_.box.hi[d] - sim_.box.lo[d]);
    return x;
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (!(p.mask[i] & bit)) continue;
    ++count;
    mass += p.mass[i];
    mv += p.mass[i] * p.v[i];
    mx += p.mass[i] * unwrapped(i);
  }
  if (count == 0) c.args.fail(c.name, "cannot zero the momentum of no atoms");
  if (linear) {
    const Vec3 vcm = mv / mass;
    for (std::size_t i = 0; i < n; ++i)
      if (p.mask[i] & bit) p.v[i] -= vcm;
    return;
  }
  const Vec3 xcm = mx / mass;
  Vec3 angmom;
  double I[3][3] = {};
  for (std::size_t i = 0; i < n; ++i) {
    if (!(p.mask[i] & bit)) continue;
    const Vec3 d = unwrapped(i) - xcm;
    angmom += p.mass[i] * cross(d, p.v[i]);
    const double m = p.mass[i];
    I[0][0] += m * (d.y * d.y + d.z * d.z);
    I[1][1] += m * (d.x * d.x + d.z * d.z);
    I[2][2] += m * (d.x * d.x + d.y * d.y);
    I[0][1] -= m * d.x * d.y;
    I[1][2] -= m * d.y * d.z;
    I[0][2] -= m * d.x * d.z;
  }
  I[1][0] = I[0][1];
  I[2][1] = I[1][2];
  I[2][0] = I[0][2];
  const double det = I[0][0] * (I[1][1] * I[2][2] - I[1][2] * I[2][1]) -
                     I[0][1] * (I[1][0] * I[2][2] - I[1][2] * I[2][0]) +
                     I[0][2] * (I[1][0] * I[2][1] - I[1][1] * I[2][0]);
  if (!(det > 0)) return;  // collinear particles: no rotation to remove
  double inv[3][3];
  inv[0][0] = I[1][1] * I[2][2] - I[1][2] * I[2][1];
  inv[0][1] = -(I[0][1] * I[2][2] - I[0][2] * I[2][1]);
  inv[0][2] = I[0][1] * I[1][2] - I[0][2] * I[1][1];
  inv[1][0] = -(I[1][0] * I[2][2] - I[1][2] * I[2][0]);
  inv[1][1] = I[0][0] * I[2][2] - I[0][2] * I[2][0];
  inv[1][2] = -(I[0][0] * I[1][2] - I[0][2] * I[1][0]);
  inv[2][0] = I[1][0] * I[2][1] - I[1][1] * I[2][0];
  inv[2][1] = -(I[0][0] * I[2][1] - I[0][1] * I[2][0]);
  inv[2][2] = I[0][0] * I[1][1] - I[0][1] * I[1][0];
  Vec3 w;
  for (int r = 0; r < 3; ++r)
    w[r] = (inv[r][0] * angmom.x + inv[r][1] * angmom.y + inv[r][2] * angmom.z) / det;
  for (std::size_t i = 0; i < n; ++i)
    if (p.mask[i] & bit) p.v[i] -= cross(w, unwrapped(i) - xcm);
}

}  // namespace servodem::interp
