// Restart files, part 2: the simulation state in sections (meta, particles, pair history, fix
// state) and back, and the text description of a file. The container is restart_file.cpp.

#include "io/restart.h"

#include <fmt/format.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "util/error.h"

namespace servodem::io {

namespace {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
static_assert(sizeof(std::array<int, 3>) == 12 && sizeof(int) == 4,
              "image flags must be three int32");
static_assert(sizeof(core::ParticleId) == 8);

// meta 2: each fix of the list says whether it wrote a state section (so a missing one is found).
constexpr std::uint32_t meta_version = 2, particles_version = 1, pair_version = 1,
                        neighbor_version = 2;

template <class T>
void get_array(core::StateReader& r, std::vector<T>& v, std::size_t n) {
  v.resize(n);
  r.get_raw(v.data(), n * sizeof(T));
}

}  // namespace

std::vector<OutSection> collect_restart_state(const core::Simulation& sim,
                                              const std::string& program_version) {
  std::vector<OutSection> out;
  const core::Particles& p = sim.particles;
  const std::size_t n = p.size();
  {
    OutSection s{SectionKind::meta, meta_version, "", "", {}, {}, {}, 0};
    core::StateWriter& w = s.payload;
    w.put_string(program_version);
    w.put_string(sim.units);
    w.put_i64(sim.step);
    w.put_double(sim.atime);
    w.put_i64(sim.atimestep);
    w.put_double(sim.dt);
    w.put_bool(sim.dt_set);
    w.put_i32(sim.ntypes);
    w.put_vec3(sim.box.lo);
    w.put_vec3(sim.box.hi);
    w.put_vec3(sim.box.initial_lo);
    w.put_vec3(sim.box.initial_hi);
    for (int d = 0; d < 3; ++d)
      for (int side = 0; side < 2; ++side)
        w.put_u8(static_cast<std::uint8_t>(
            sim.box.boundary[static_cast<std::size_t>(d)][static_cast<std::size_t>(side)]));
    w.put_u64(sim.groups.names().size());
    for (const auto& g : sim.groups.names()) w.put_string(g);
    w.put_bool(sim.forces_current);
    w.put_bool(sim.newton_pair);
    w.put_bool(sim.ghost_velocities);
    w.put_i32(sim.neighbor.settings.sort_every);
    w.put_i64(sim.lost_particles);
    w.put_i64(static_cast<std::int64_t>(n));
    w.put_u64(sim.fixes.size());
    for (const auto& f : sim.fixes) {
      w.put_string(f->id);
      w.put_string(f->style);
      w.put_bool(f->has_restart_state());
    }
    w.put_string(sim.pair ? sim.pair->style : std::string());
    w.put_i32(sim.pair_contacts.history_size);
    out.push_back(std::move(s));
  }
  {
    OutSection s{SectionKind::particles, particles_version, "", "", {}, {}, {}, 0};
    s.payload.put_u64(n);
    const auto array = [&](const auto& v) { s.arrays.emplace_back(v.data(), n * sizeof(v[0])); };
    array(p.id);
    array(p.type);
    array(p.mask);
    array(p.x);
    array(p.v);
    array(p.omega);
    array(p.f);
    array(p.torque);
    array(p.radius);
    array(p.density);
    array(p.mass);
    array(p.image);
    out.push_back(std::move(s));
  }
  {
    // Live entries only, in table order (owner ascending, partner ascending): per contact
    // the two particle ids, then the history values. Streamed: no copy of the table.
    const core::ContactTable& t = sim.pair_contacts;
    const int hs = t.history_size;
    // Table indices are local indices at the last neighbour build.
    const std::vector<core::ParticleId>& at_build =
        sim.neighbor.ids_at_build.empty() ? p.id : sim.neighbor.ids_at_build;
    const bool usable = hs > 0 && t.history.size() == t.entries() * static_cast<std::size_t>(hs);
    const bool same_order =
        at_build.size() == n && std::equal(at_build.begin(), at_build.end(), p.id.begin());
    const auto for_each_live = [&t, &at_build, &p, usable, same_order](auto&& f) {
      if (!usable) return;
      const std::size_t nb = at_build.size();
      for (std::size_t r = 0; r < t.rows(); ++r) {
        const std::uint32_t owner = t.owner_of_row(r);
        if (owner >= nb) continue;
        for (std::size_t k = t.offsets[r]; k < t.offsets[r + 1]; ++k) {
          if (!t.live(k) || t.partners[k] >= nb) continue;
          // Skip particles removed since the build.
          if (!same_order &&
              (p.index_of(at_build[owner]) < 0 || p.index_of(at_build[t.partners[k]]) < 0))
            continue;
          f(at_build[owner], at_build[t.partners[k]], k);
        }
      }
    };
    std::size_t count = 0;
    for_each_live([&count](core::ParticleId, core::ParticleId, std::size_t) { ++count; });
    OutSection s{SectionKind::pair_history, pair_version, "", "", {}, {}, {}, 0};
    s.payload.put_i32(hs);
    s.payload.put_u64(count);
    const std::size_t hbytes = sizeof(double) * static_cast<std::size_t>(hs);
    s.stream_bytes = count * (2 * sizeof(core::ParticleId) + hbytes);
    s.stream = [for_each_live, &t, hbytes, hs](const ByteSink& sink) {
      for_each_live([&](core::ParticleId a, core::ParticleId b, std::size_t k) {
        const core::ParticleId ids[2] = {a, b};
        sink(ids, sizeof ids);
        sink(t.history.data() + k * static_cast<std::size_t>(hs), hbytes);
      });
    };
    out.push_back(std::move(s));
  }
  for (const auto& f : sim.fixes) {
    if (!f->has_restart_state()) continue;
    OutSection s{SectionKind::fix_state,
                 static_cast<std::uint32_t>(f->restart_version()),
                 f->id,
                 f->style,
                 {},
                 {},
                 {},
                 0};
    f->write_restart(s.payload);
    out.push_back(std::move(s));
  }
  {
    // The last build's step and reference positions (particles, then each moving mesh by
    // fix id): the continued run rebuilds, and so lets separated pairs' history go, on the
    // steps the uninterrupted run does. Positions only while they match the local order.
    const core::NeighborSearch& nb = sim.neighbor;
    const bool aligned = nb.x_at_build.size() == n && nb.ids_at_build == p.id;
    OutSection s{SectionKind::neighbor_state, neighbor_version, "", "", {}, {}, {}, 0};
    core::StateWriter& w = s.payload;
    w.put_i64(nb.last_build_step);
    w.put_vec3s(aligned ? nb.x_at_build : std::vector<Vec3>{});
    std::uint64_t meshes = 0;
    for (const auto& f : sim.fixes) meshes += f->build_reference() != nullptr;
    w.put_u64(meshes);
    for (const auto& f : sim.fixes) {
      if (const std::vector<Vec3>* ref = f->build_reference()) {
        w.put_string(f->id);
        w.put_vec3s(*ref);
      }
    }
    // Version 2: the box at that build, from which a changing box (fix deform) shortens the
    // half-skin trigger.
    w.put_vec3(nb.box_lo_at_build);
    w.put_vec3(nb.box_hi_at_build);
    out.push_back(std::move(s));
  }
  return out;
}

namespace {

void check_version(const RestartFile& file, const InSection& s, std::uint32_t newest) {
  if (s.version == 0 || s.version > newest)
    io_error(fmt::format(
        "restart file '{}', {}: section version {} is {} (this servodem reads 1 to {})", file.path,
        s.label, s.version, s.version == 0 ? "invalid" : "newer than this servodem reads", newest));
}

const InSection& required(const RestartFile& file, SectionKind kind) {
  const InSection* s = file.find(kind);
  if (!s)
    io_error(fmt::format("restart file '{}' has no {} section", file.path,
                         section_kind_name(static_cast<std::uint32_t>(kind))));
  return *s;
}

void expect_consumed(const core::StateReader& r) {
  if (r.remaining() != 0)
    io_error(fmt::format("{}: {} byte(s) left over after the last field (corrupt section)",
                         r.what(), r.remaining()));
}

struct MetaFields {
  RestartMeta meta;
  std::string units;
  std::int64_t step = 0, atimestep = 0, lost = 0;
  double atime = 0, dt = 0;
  bool dt_set = false, forces_current = false, newton_pair = true, ghost_velocities = false;
  int ntypes = 0, sort_every = 1000, pair_history_size = 0;
  core::Box box;
  std::vector<std::string> groups;
};

MetaFields read_meta(const RestartFile& file) {
  const InSection& s = required(file, SectionKind::meta);
  check_version(file, s, meta_version);
  core::StateReader r = file.reader(s);
  MetaFields m;
  m.meta.program_version = r.get_string();
  m.units = r.get_string();
  m.step = r.get_i64();
  m.atime = r.get_double();
  m.atimestep = r.get_i64();
  m.dt = r.get_double();
  m.dt_set = r.get_bool();
  m.ntypes = r.get_i32();
  m.box.lo = r.get_vec3();
  m.box.hi = r.get_vec3();
  m.box.initial_lo = r.get_vec3();
  m.box.initial_hi = r.get_vec3();
  for (int d = 0; d < 3; ++d)
    for (int side = 0; side < 2; ++side) {
      const char c = static_cast<char>(r.get_u8());
      if (c != 'p' && c != 'f' && c != 's' && c != 'm')
        io_error(fmt::format("{}: unknown boundary style code {}", r.what(), int(c)));
      m.box.boundary[static_cast<std::size_t>(d)][static_cast<std::size_t>(side)] =
          static_cast<core::BoundaryStyle>(c);
    }
  m.box.defined = true;
  const std::uint64_t ngroups = r.get_count(8);
  if (ngroups < 1 || ngroups > 32)
    io_error(fmt::format("{}: {} groups (1 to 32 expected)", r.what(), ngroups));
  for (std::uint64_t k = 0; k < ngroups; ++k) m.groups.push_back(r.get_string());
  m.forces_current = r.get_bool();
  m.newton_pair = r.get_bool();
  m.ghost_velocities = r.get_bool();
  m.sort_every = r.get_i32();
  m.lost = r.get_i64();
  m.meta.particles = r.get_i64();
  const std::uint64_t nfix = r.get_count(16);
  for (std::uint64_t k = 0; k < nfix; ++k) {
    std::string id = r.get_string();
    std::string style = r.get_string();
    const bool has_state = s.version >= 2 && r.get_bool();
    // A fix that wrote its state must have its section: one that went missing (a file cut or
    // spliced by hand) would otherwise restart that fix from scratch without a word.
    if (has_state &&
        !std::any_of(file.sections.begin(), file.sections.end(), [&](const InSection& x) {
          return x.kind == static_cast<std::uint32_t>(SectionKind::fix_state) && x.id == id &&
                 x.style == style;
        }))
      io_error(fmt::format(
          "restart file '{}': fix {} ({}) wrote its state, but the file has no section for it: "
          "the file is incomplete or was put together from other files",
          file.path, id, style));
    m.meta.fixes.emplace_back(std::move(id), std::move(style));
  }
  m.meta.pair_style = r.get_string();
  m.pair_history_size = r.get_i32();
  expect_consumed(r);
  if (m.ntypes < 1) io_error(fmt::format("{}: {} atom types", r.what(), m.ntypes));
  // The time base (the step dt last changed at) lies in 0..step: time = atime + (step -
  // atimestep)·dt must not overflow.
  if (!(m.dt > 0) || m.step < 0 || m.atimestep < 0 || m.atimestep > m.step ||
      m.meta.particles < 0 || m.sort_every < 0 || m.pair_history_size < 0)
    io_error(fmt::format("{}: impossible values (dt {}, step {}, {} particles)", r.what(), m.dt,
                         m.step, m.meta.particles));
  if (m.groups[0] != "all")
    io_error(fmt::format("{}: the first group is '{}', not 'all'", r.what(), m.groups[0]));
  // The neighbour grid and the meshes divide by the box: it must be finite and not empty.
  if (!std::isfinite(m.dt) || !std::isfinite(m.atime))
    io_error(fmt::format("{}: non-finite time step {} or time {}", r.what(), m.dt, m.atime));
  for (int d = 0; d < 3; ++d) {
    const double v[4] = {m.box.lo[d], m.box.hi[d], m.box.initial_lo[d], m.box.initial_hi[d]};
    if (!std::all_of(v, v + 4, [](double x) { return std::isfinite(x) && std::fabs(x) < 1e200; }) ||
        !(m.box.lo[d] < m.box.hi[d]))
      io_error(fmt::format("{}: impossible box {} to {} in {}", r.what(), m.box.lo[d], m.box.hi[d],
                           char('x' + d)));
  }
  return m;
}

}  // namespace

RestartMeta restore_meta(core::Simulation& sim, const RestartFile& file) {
  MetaFields m = read_meta(file);
  const auto& existing = sim.groups.names();
  for (std::size_t k = 0; k < existing.size(); ++k)
    if (k >= m.groups.size() || existing[k] != m.groups[k])
      setup_error(fmt::format(
          "read_restart: group '{}' was defined before read_restart and the file's groups differ; "
          "define groups after read_restart",
          existing[k]));
  sim.units = m.units;
  sim.step = m.step;
  sim.atime = m.atime;
  sim.atimestep = m.atimestep;
  sim.dt = m.dt;
  sim.dt_set = m.dt_set;
  sim.ntypes = m.ntypes;
  sim.box = m.box;
  for (std::size_t k = existing.size(); k < m.groups.size(); ++k)
    sim.groups.restore_slot(m.groups[k]);  // bit k as in the file (free bits included)
  sim.forces_current = m.forces_current;
  sim.newton_pair = m.newton_pair;
  sim.ghost_velocities = m.ghost_velocities;
  sim.neighbor.settings.sort_every = m.sort_every;
  sim.lost_particles = m.lost;
  return m.meta;
}

void restore_particles(core::Simulation& sim, const RestartFile& file, const RestartMeta& meta) {
  const InSection& s = required(file, SectionKind::particles);
  check_version(file, s, particles_version);
  core::StateReader r = file.reader(s);
  constexpr std::size_t per_particle = 8 + 4 + 4 + 5 * 24 + 3 * 8 + 12;
  const std::uint64_t n = r.get_count(per_particle);
  if (static_cast<std::int64_t>(n) != meta.particles)
    io_error(fmt::format("{}: holds {} particles but the meta section counts {}", r.what(), n,
                         meta.particles));
  if (r.remaining() != n * per_particle)
    io_error(fmt::format("{}: {} bytes for {} particles, expected {}", r.what(), r.remaining(), n,
                         n * per_particle));
  core::Particles& p = sim.particles;
  if (!p.empty()) setup_error("read_restart: particles exist already");
  get_array(r, p.id, n);
  get_array(r, p.type, n);
  get_array(r, p.mask, n);
  get_array(r, p.x, n);
  get_array(r, p.v, n);
  get_array(r, p.omega, n);
  get_array(r, p.f, n);
  get_array(r, p.torque, n);
  get_array(r, p.radius, n);
  get_array(r, p.density, n);
  get_array(r, p.mass, n);
  get_array(r, p.image, n);
  core::ParticleId max_id = 0;
  // Sparse ids go to a hash map, so any id a data file may carry is accepted (memory stays
  // bounded by the particle count).
  const core::ParticleId id_limit = core::kMaxParticleId;
  const auto finite = [](const Vec3& a) {
    return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (p.id[i] < 1 || p.id[i] > id_limit)
      io_error(fmt::format("{}: particle {} has an impossible id {} (1 to {} for {} particles)",
                           r.what(), i, p.id[i], id_limit, n));
    if (!finite(p.x[i]) || !finite(p.v[i]) || !finite(p.omega[i]) || !finite(p.f[i]) ||
        !finite(p.torque[i]) || !(p.radius[i] > 0) || !std::isfinite(p.radius[i]) ||
        !(p.density[i] > 0) || !std::isfinite(p.density[i]) || !(p.mass[i] > 0) ||
        !std::isfinite(p.mass[i]))
      io_error(fmt::format("{}: particle id {} has a non-finite or impossible value", r.what(),
                           p.id[i]));
    if (p.type[i] < 1 || p.type[i] > sim.ntypes)
      io_error(fmt::format("{}: particle id {} has type {} outside 1..{}", r.what(), p.id[i],
                           p.type[i], sim.ntypes));
    max_id = std::max(max_id, p.id[i]);
  }
  p.rebuild_map();
  p.note_id(max_id);
  for (std::size_t i = 0; i < n; ++i)
    if (p.index_of(p.id[i]) != static_cast<std::int64_t>(i))
      io_error(fmt::format("{}: particle id {} appears twice", r.what(), p.id[i]));
  // The history tables below and in the wall fixes are in this local order; the first
  // neighbour build maps them through these ids.
  sim.neighbor.ids_at_build = p.id;
  // Without the file's build reference the first run starts with a full build.
  sim.neighbor.x_at_build.clear();
  sim.neighbor.last_build_step = sim.step;
  sim.pending_build_references.clear();
  if (const InSection* ns = file.find(SectionKind::neighbor_state);
      ns && ns->version <= neighbor_version) {
    core::StateReader nr = file.reader(*ns);
    const std::int64_t last_build = nr.get_i64();
    std::vector<Vec3> reference = nr.get_vec3s();
    const auto all_finite = [](const std::vector<Vec3>& v) {
      return std::all_of(v.begin(), v.end(), [](const Vec3& a) {
        return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
      });
    };
    const std::uint64_t meshes = nr.get_count(8 + 8);
    for (std::uint64_t m = 0; m < meshes; ++m) {
      std::string id = nr.get_string();
      std::vector<Vec3> nodes = nr.get_vec3s();
      if (!all_finite(nodes))
        io_error(fmt::format("{}: mesh '{}' has a non-finite build reference", nr.what(), id));
      sim.pending_build_references[id] = std::move(nodes);
    }
    // Version 1 files come from boxes that never changed between builds.
    Vec3 box_lo = sim.box.lo, box_hi = sim.box.hi;
    if (ns->version >= 2) {
      box_lo = nr.get_vec3();
      box_hi = nr.get_vec3();
    }
    expect_consumed(nr);
    if (!all_finite({box_lo, box_hi}))
      io_error(fmt::format("{}: a non-finite box at the last neighbour build", nr.what()));
    sim.neighbor.box_lo_at_build = box_lo;
    sim.neighbor.box_hi_at_build = box_hi;
    if (!all_finite(reference))
      io_error(fmt::format("{}: a non-finite build reference position", nr.what()));
    if (last_build > sim.step)
      io_error(fmt::format("{}: last neighbour build at step {} is after the file's step {}",
                           nr.what(), last_build, sim.step));
    if (reference.size() == n) {
      sim.neighbor.x_at_build = std::move(reference);
      sim.neighbor.last_build_step = last_build;
    }
  }
  sim.request_rebuild();
}

std::size_t restore_pair_history(core::Simulation& sim, const RestartFile& file) {
  const InSection* s = file.find(SectionKind::pair_history);
  core::ContactTable& t = sim.pair_contacts;
  sim.previous_pair_contacts.clear();
  t.clear();
  t.dense = true;
  t.history_size = 0;
  if (!s) return 0;
  check_version(file, *s, pair_version);
  core::StateReader r = file.reader(*s);
  const int hs = r.get_i32();
  if (hs < 0 || hs > 64) io_error(fmt::format("{}: history size {}", r.what(), hs));
  const std::size_t hsz = static_cast<std::size_t>(hs);
  const std::size_t entry_bytes = 2 * sizeof(core::ParticleId) + sizeof(double) * hsz;
  const std::uint64_t m = r.get_count(entry_bytes);
  if (r.remaining() != m * entry_bytes)
    io_error(fmt::format("{}: {} bytes for {} contacts", r.what(), r.remaining(), m));
  const std::uint8_t* entries = file.data + s->payload_offset + (s->payload_size - r.remaining());
  const core::Particles& p = sim.particles;
  const std::size_t n = p.size();
  const auto ids_of = [&](std::size_t k, std::int64_t& a, std::int64_t& b) {
    core::ParticleId id[2];
    std::memcpy(id, entries + k * entry_bytes, sizeof id);
    a = p.index_of(id[0]);
    b = p.index_of(id[1]);
    if (a < 0 || b < 0 || a == b)
      io_error(fmt::format(
          "{}: contact {} joins particle ids {} and {}, which are not two stored particles",
          r.what(), k, id[0], id[1]));
  };
  // Bytes, not a double*: an entry need not be 8-byte aligned in the file (memcpy it out).
  const auto history_of = [&](std::size_t k) {
    return entries + k * entry_bytes + 2 * sizeof(core::ParticleId);
  };
  t.history_size = hs;
  t.offsets.assign(n + 1, 0);
  t.partners.resize(m);
  t.history.resize(m * hsz);
  // Written from a table in the stored particle order, the entries come sorted: place them
  // as they are. Anything else (a hand-made file) is sorted first.
  bool sorted = true;
  std::int64_t last_a = -1, last_b = -1;
  for (std::size_t k = 0; k < m && sorted; ++k) {
    std::int64_t a, b;
    ids_of(k, a, b);
    sorted = a < b && (a > last_a || (a == last_a && b > last_b));
    last_a = a;
    last_b = b;
    if (!sorted) break;
    ++t.offsets[static_cast<std::size_t>(a) + 1];
    t.partners[k] = static_cast<std::uint32_t>(b);
    std::memcpy(t.history.data() + k * hsz, history_of(k), sizeof(double) * hsz);
  }
  if (!sorted) {
    struct Entry {
      std::uint32_t a, b;
      std::size_t k;
      bool negate;
    };
    std::vector<Entry> list;
    list.reserve(m);
    for (std::size_t k = 0; k < m; ++k) {
      std::int64_t a, b;
      ids_of(k, a, b);
      const bool negate = b < a;
      if (negate) std::swap(a, b);
      list.push_back({static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b), k, negate});
    }
    std::sort(list.begin(), list.end(),
              [](const Entry& x, const Entry& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
    t.offsets.assign(n + 1, 0);
    for (std::size_t e = 0; e < list.size(); ++e) {
      if (e > 0 && list[e].a == list[e - 1].a && list[e].b == list[e - 1].b)
        io_error(fmt::format("{}: the contact of particle ids {} and {} appears twice", r.what(),
                             p.id[list[e].a], p.id[list[e].b]));
      ++t.offsets[list[e].a + 1];
      t.partners[e] = list[e].b;
      // The file's bytes need not be 8-byte aligned: copy, then negate in place.
      double* h = t.history.data() + e * hsz;
      std::memcpy(h, history_of(list[e].k), sizeof(double) * hsz);
      if (list[e].negate)
        for (std::size_t c = 0; c < hsz; ++c) h[c] = -h[c];
    }
  }
  for (std::size_t i = 0; i < n; ++i) t.offsets[i + 1] += t.offsets[i];
  return m;
}

std::string describe_restart(const RestartFile& file) {
  MetaFields m = read_meta(file);
  std::string out = fmt::format("restart file   {} ({} bytes, format version {})\n", file.path,
                                file.size, file.format_version);
  out += fmt::format("written by     {}\n", m.meta.program_version);
  out += fmt::format("units          {}\n", m.units);
  out += fmt::format("step           {}\n", m.step);
  out += fmt::format("time           {} (time {} at step {}, dt {})\n",
                     m.atime + static_cast<double>(m.step - m.atimestep) * m.dt, m.atime,
                     m.atimestep, m.dt);
  std::string boundary;
  for (int d = 0; d < 3; ++d) {
    if (d) boundary += ' ';
    boundary += static_cast<char>(m.box.boundary[static_cast<std::size_t>(d)][0]);
    boundary += static_cast<char>(m.box.boundary[static_cast<std::size_t>(d)][1]);
  }
  out += fmt::format("box            ({} {} {}) to ({} {} {}), boundary {}\n", m.box.lo.x,
                     m.box.lo.y, m.box.lo.z, m.box.hi.x, m.box.hi.y, m.box.hi.z, boundary);
  out += fmt::format("atom types     {}\n", m.ntypes);
  out += fmt::format("particles      {}\n", m.meta.particles);
  std::string groups;
  for (const auto& g : m.groups) groups += (groups.empty() ? "" : " ") + (g.empty() ? "(free)" : g);
  out += fmt::format("groups         {}\n", groups);
  std::string fixes;
  for (const auto& [id, style] : m.meta.fixes)
    fixes += fmt::format("{}{} {}", fixes.empty() ? "" : ", ", id, style);
  out += fmt::format("fixes          {}\n", fixes.empty() ? "(none)" : fixes);
  out +=
      fmt::format("pair style     {}\n", m.meta.pair_style.empty() ? "(none)" : m.meta.pair_style);
  out += fmt::format("forces stored  {}\n",
                     m.forces_current ? "yes (the next run continues exactly)" : "no");
  if (const InSection* s = file.find(SectionKind::pair_history); s && s->version <= pair_version) {
    core::StateReader r = file.reader(*s);
    const int hs = r.get_i32();
    const std::uint64_t count = r.get_u64();
    out += fmt::format("pair contacts  {} live, {} history value(s) each\n", count, hs);
  }
  out += "sections\n";
  out += fmt::format("  {:>3}  {:<14} {:>7}  {:>12}  {:>12}  {}\n", "#", "kind", "version",
                     "offset", "bytes", "id / style");
  for (std::size_t k = 0; k < file.sections.size(); ++k) {
    const InSection& s = file.sections[k];
    out += fmt::format("  {:>3}  {:<14} {:>7}  {:>12}  {:>12}  {}\n", k + 1,
                       section_kind_name(s.kind), s.version, s.offset, s.payload_size,
                       s.id.empty() ? std::string("-") : s.id + " " + s.style);
  }
  return out;
}

}  // namespace servodem::io
