#include "mesh/tri_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <unordered_map>
#include <utility>

namespace servodem::mesh {

namespace {

struct CellKey {
  std::int64_t i, j, k;
  bool operator==(const CellKey&) const = default;
};

struct CellKeyHash {
  std::size_t operator()(const CellKey& c) const {
    std::uint64_t h = static_cast<std::uint64_t>(c.i) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(c.j) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(c.k) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h);
  }
};

bool nodes_equal(const Vec3& a, const Vec3& b, double precision) {
  return std::abs(a.x - b.x) <= precision && std::abs(a.y - b.y) <= precision &&
         std::abs(a.z - b.z) <= precision;
}

}  // namespace

// A hash grid of cell size `precision` finds candidates in the 27 surrounding cells.
std::vector<int> deduplicate_nodes(std::span<const Vec3> corners, double precision, int& n_nodes) {
  std::vector<int> index(corners.size());
  std::vector<Vec3> unique;
  unique.reserve(corners.size() / 2 + 1);
  const double h = precision > 0.0 ? precision : 1e-300;
  // Cell indices are clamped to ±1e18 (NaN to the low end), so an absurd or non-finite
  // coordinate cannot overflow the integer conversion or the ±1 neighbour offsets.
  auto cell_index = [h](double coordinate) {
    const double c = std::floor(coordinate / h);
    return static_cast<std::int64_t>(!(c > -1e18) ? -1e18 : (c < 1e18 ? c : 1e18));
  };
  auto cell_of = [&cell_index](const Vec3& p) {
    return CellKey{cell_index(p.x), cell_index(p.y), cell_index(p.z)};
  };
  std::unordered_map<CellKey, int, CellKeyHash> head;  // cell → first node in the cell
  std::vector<int> next;                               // chain of nodes in the same cell
  head.reserve(corners.size());
  for (std::size_t c = 0; c < corners.size(); ++c) {
    const Vec3& p = corners[c];
    const CellKey cell = cell_of(p);
    int found = -1;
    for (int di = -1; di <= 1 && found < 0; ++di)
      for (int dj = -1; dj <= 1 && found < 0; ++dj)
        for (int dk = -1; dk <= 1 && found < 0; ++dk) {
          auto it = head.find(CellKey{cell.i + di, cell.j + dj, cell.k + dk});
          if (it == head.end()) continue;
          for (int nidx = it->second; nidx >= 0; nidx = next[nidx])
            if (nodes_equal(unique[nidx], p, precision)) {
              found = nidx;
              break;
            }
        }
    if (found < 0) {
      found = static_cast<int>(unique.size());
      unique.push_back(p);
      auto [it, inserted] = head.try_emplace(cell, found);
      next.push_back(inserted ? -1 : it->second);
      it->second = found;
    }
    index[c] = found;
  }
  n_nodes = static_cast<int>(unique.size());
  return index;
}

Vec3 rotate_point(const Vec3& p, const Vec3& a, const Vec3& origin, double angle) {
  if (angle == 0.0) return p;
  const Vec3 r = p - origin;
  const double c = std::cos(angle), s = std::sin(angle);
  // Rodrigues: r cosθ + (a × r) sinθ + a (a·r)(1 − cosθ)
  return origin + c * r + s * cross(a, r) + (dot(a, r) * (1.0 - c)) * a;
}

TriMesh::TriMesh(std::vector<Vec3> corners, double precision, double curvature_cos,
                 std::vector<int> file_index)
    : n_(static_cast<int>(corners.size() / 3)),
      precision_(precision),
      curvature_cos_(curvature_cos),
      node_orig_(std::move(corners)) {
  node_orig_.resize(3 * static_cast<std::size_t>(n_));
  node_orig_.shrink_to_fit();
  placed_.assign(static_cast<std::size_t>(n_), 0);
  if (file_index.size() == static_cast<std::size_t>(n_)) {
    bool identity = true;
    for (int t = 0; t < n_ && identity; ++t) identity = file_index[t] == t + 1;
    if (!identity) file_index_ = std::move(file_index);
  }
  face_.resize(n_);
  compute_face_data();
  compute_positions_only();
  compute_original_bounds();
  build_topology();
}

double TriMesh::area(int t) const {
  const Vec3* p = geometry_corners(t);
  return 0.5 * norm(cross(p[1] - p[0], p[2] - p[1]));
}

double TriMesh::bounding_radius(int t) const {
  const Vec3* p = geometry_corners(t);
  double rb2 = 0.0;
  const Vec3 c = (p[0] + p[1] + p[2]) / 3.0;
  for (int k = 0; k < 3; ++k) rb2 = std::max(rb2, norm2(p[k] - c));
  return std::sqrt(rb2);
}

void TriMesh::compute_face_data() {
  for (int t = 0; t < n_; ++t) {
    const Vec3* p = geometry_corners(t);
    Vec3 unit[3];
    double len[3];
    for (int k = 0; k < 3; ++k) edge(t, k, unit[k], len[k]);
    const Vec3 v0 = p[1] - p[0], v1 = p[2] - p[0];
    const Vec3 c = cross(v0, p[2] - p[1]);  // LIGGGHTS: (n1−n0)×(n2−n1)
    face_[t].normal = c / norm(c);
    int obtuse = -1;
    // corner k lies between edge k (outgoing) and edge k−1 (incoming)
    for (int k = 0; k < 3; ++k)
      if (dot(unit[k], unit[k == 0 ? 2 : k - 1]) > 0.0) obtuse = k;
    face_[t].obtuse = static_cast<std::int8_t>(obtuse);
    const double d00 = dot(v0, v0), d01 = dot(v0, v1), d11 = dot(v1, v1);
    const double inv = 1.0 / (d00 * d11 - d01 * d01);
    face_[t].g1 = (d11 * inv) * v0 - (d01 * inv) * v1;
    face_[t].g2 = (d00 * inv) * v1 - (d01 * inv) * v0;
    face_[t].eps = precision_ / (2.0 * bounding_radius(t));
  }
}

void TriMesh::compute_geometry() {
  geometry_ = Geometry::current;
  std::vector<Vec3>().swap(geometry_nodes_);
  compute_face_data();
  compute_positions_only();
}

void TriMesh::compute_positions_only() {
  if (n_ == 0) {
    box_ = Box3{};
    return;
  }
  box_.lo = box_.hi = placed_node(0, 0);
  for (int t = 0; t < n_; ++t)
    for (int k = 0; k < 3; ++k) {
      const Vec3 p = placed_node(t, k);
      box_.lo = {std::min(box_.lo.x, p.x), std::min(box_.lo.y, p.y), std::min(box_.lo.z, p.z)};
      box_.hi = {std::max(box_.hi.x, p.x), std::max(box_.hi.y, p.y), std::max(box_.hi.z, p.z)};
    }
  for (int t = 0; t < n_; ++t) face_[t].n0 = placed_node(t, 0);
}

void TriMesh::build_topology() {
  const std::size_t n3 = node_orig_.size();
  node_index_ = deduplicate_nodes(node_orig_, precision_, n_nodes_);
  auto coplanar = [this](int a, int b) {
    return std::abs(dot(face_[a].normal, face_[b].normal)) >= curvature_cos_;
  };

  // --- edges: group the 3n directed edges by their (sorted) node pair ---
  for (TriFace& f : face_) f.active = 0x3F;
  struct EdgeRef {
    std::uint64_t key;
    int slot;  // 3*t+k
  };
  std::vector<EdgeRef> edges;
  edges.reserve(n3);
  for (int t = 0; t < n_; ++t)
    for (int k = 0; k < 3; ++k) {
      std::uint64_t a = static_cast<std::uint32_t>(node_index_[3 * t + k]);
      std::uint64_t b = static_cast<std::uint32_t>(node_index_[3 * t + (k == 2 ? 0 : k + 1)]);
      if (a > b) std::swap(a, b);
      edges.push_back({(a << 32) | b, 3 * t + k});
    }
  std::sort(edges.begin(), edges.end(), [](const EdgeRef& x, const EdgeRef& y) {
    return x.key != y.key ? x.key < y.key : x.slot < y.slot;
  });
  n_overlapping_ = 0;
  for (std::size_t g = 0; g < edges.size();) {
    std::size_t end = g + 1;
    while (end < edges.size() && edges[end].key == edges[g].key) ++end;
    for (std::size_t i = g; i < end; ++i)
      for (std::size_t j = i + 1; j < end; ++j) {
        const int si = edges[i].slot, sj = edges[j].slot;  // si < sj, so ti ≤ tj
        const int ti = si / 3, ki = si % 3, tj = sj / 3, kj = sj % 3;
        bool flat = coplanar(ti, tj);
        if (flat) {
          // Both opposite corners on the same side of the edge: the faces fold onto each
          // other, which LIGGGHTS treats as a real (non-coplanar) edge.
          const Vec3& ref = node_orig_[si];
          const Vec3 en = edge_normal(ti, ki);
          const double d1 = dot(node_orig_[3 * ti + (ki + 2) % 3] - ref, en);
          const double d2 = dot(node_orig_[3 * tj + (kj + 2) % 3] - ref, en);
          if (d1 * d2 > 0.0) {
            flat = false;
            ++n_overlapping_;
          }
        }
        face_[ti].active &= static_cast<std::uint8_t>(~(1u << ki));
        if (flat) face_[tj].active &= static_cast<std::uint8_t>(~(1u << kj));
      }
    g = end;
  }

  // --- node → corners table (CSR) ---
  std::vector<int> node_offset(n_nodes_ + 1, 0);
  for (int idx : node_index_) ++node_offset[idx + 1];
  std::partial_sum(node_offset.begin(), node_offset.end(), node_offset.begin());
  std::vector<int> node_slots(n3);
  {
    std::vector<int> fill(node_offset.begin(), node_offset.end() - 1);
    for (int s = 0; s < 3 * n_; ++s) node_slots[fill[node_index_[s]]++] = s;  // ascending
  }

  // --- corners: per node, per edge-connected fan of elements sharing it ---
  std::vector<int> fan;                    // union-find parent over the node's slot list
  std::vector<std::array<Vec3, 2>> fan_e;  // the two edges at each member's corner
  for (int nd = 0; nd < n_nodes_; ++nd) {
    const int b = node_offset[nd], e = node_offset[nd + 1], m = e - b;
    fan.resize(m);
    std::iota(fan.begin(), fan.end(), 0);
    auto find = [&fan](int x) {
      while (fan[x] != x) x = fan[x] = fan[fan[x]];
      return x;
    };
    auto other_nodes = [this](int slot, int& n1, int& n2) {
      const int t = slot / 3, k = slot % 3;
      n1 = node_index_[3 * t + (k + 1) % 3];
      n2 = node_index_[3 * t + (k + 2) % 3];
    };
    for (int i = 0; i < m; ++i)
      for (int j = i + 1; j < m; ++j) {
        int a1, a2, b1, b2;
        other_nodes(node_slots[b + i], a1, a2);
        other_nodes(node_slots[b + j], b1, b2);
        if (a1 == b1 || a1 == b2 || a2 == b1 || a2 == b2) fan[find(i)] = find(j);
      }
    fan_e.resize(m);
    for (int i = 0; i < m; ++i) {
      const int si = node_slots[b + i], t = si / 3, k = si % 3;
      fan_e[i] = {edge_vec(t, k), edge_vec(t, (k + 2) % 3)};
    }
    for (int root = 0; root < m; ++root) {
      if (find(root) != root) continue;
      bool any_active = false, collinear = false;
      int max_slot = -1;
      for (int i = 0; i < m; ++i) {
        if (find(i) != root) continue;
        const int si = node_slots[b + i], t = si / 3, k = si % 3, kp = (k + 2) % 3;
        max_slot = std::max(max_slot, si);
        if (edge_active(t, k) || edge_active(t, kp)) any_active = true;
        // the two edges at this corner against those of the other fan members
        const Vec3* ei = fan_e[i].data();
        const int fi[2] = {node_index_[3 * t + (k + 1) % 3], node_index_[3 * t + kp]};
        if (std::abs(dot(ei[0], ei[1])) > curvature_cos_) collinear = true;
        for (int j = i + 1; j < m && !collinear; ++j) {
          if (find(j) != root) continue;
          const int sj = node_slots[b + j], u = sj / 3, l = sj % 3, lp = (l + 2) % 3;
          const Vec3* ej = fan_e[j].data();
          const int fj[2] = {node_index_[3 * u + (l + 1) % 3], node_index_[3 * u + lp]};
          for (int x = 0; x < 2; ++x)
            for (int y = 0; y < 2; ++y)
              if (fi[x] != fj[y] && std::abs(dot(ei[x], ej[y])) > curvature_cos_) collinear = true;
        }
      }
      for (int i = 0; i < m; ++i) {
        if (find(i) != root) continue;
        const int si = node_slots[b + i];
        if (collinear || !any_active || si != max_slot)
          face_[si / 3].active &= static_cast<std::uint8_t>(~(1u << (3 + si % 3)));
      }
    }
  }
}

std::vector<int> TriMesh::coplanar_neighbours(int t) const {
  std::vector<int> out;
  for (int u = 0; u < n_; ++u)
    if (are_coplanar_neighbours(t, u)) out.push_back(u);
  return out;
}

std::vector<Vec3> TriMesh::nodes() const {
  std::vector<Vec3> out(3 * static_cast<std::size_t>(n_));
  for (int t = 0; t < n_; ++t)
    for (int k = 0; k < 3; ++k) out[3 * static_cast<std::size_t>(t) + k] = placed_node(t, k);
  return out;
}

void TriMesh::zero_velocities() {
  uniform_velocity_ = true;
  velocity_ = Vec3{};
  node_vel_.clear();
}

void TriMesh::per_corner_velocities() {
  if (!uniform_velocity_) return;
  node_vel_.assign(3 * static_cast<std::size_t>(n_), velocity_);
  uniform_velocity_ = false;
}

void TriMesh::add_rigid_velocity(const Vec3& v, const Vec3& omega, const Vec3& centre) {
  if (uniform_velocity_ && omega.x == 0.0 && omega.y == 0.0 && omega.z == 0.0) {
    // Per corner this adds v + (±0 from ω × r): v itself where v ≠ 0, a zero that leaves the
    // sum as it was where v = ±0; v + (+0) is that, for every corner alike.
    velocity_ += v + Vec3{};
    return;
  }
  per_corner_velocities();
  for (int t = 0; t < n_; ++t)
    for (int k = 0; k < 3; ++k)
      node_vel_[3 * static_cast<std::size_t>(t) + k] +=
          v + cross(omega, placed_node(t, k) - centre);
}

void TriMesh::place_one(int t) const {
  face_[t].n0 = node_orig_[3 * static_cast<std::size_t>(t)] + shift_;
  placed_[static_cast<std::size_t>(t)] = epoch_;
}

void TriMesh::place_all() const {
  if (placement_ != Placement::shifted) return;
  for (int t = 0; t < n_; ++t) place(t);
}

void TriMesh::make_explicit() {
  if (placement_ == Placement::explicit_nodes) return;
  place_all();  // the packed corner 0 too
  std::vector<Vec3> current = nodes();
  node_.swap(current);
  placement_ = Placement::explicit_nodes;
}

void TriMesh::place_translated(const Vec3& d) {
  if (orientation_is_orig_) {
    // Deferred: every triangle is stale until read (place_one forms orig + d, as this loop did).
    if (epoch_ == UINT32_MAX) {
      place_all();
      std::fill(placed_.begin(), placed_.end(), 0u);
      epoch_ = 0;
    }
    ++epoch_;
    if (geometry_ == Geometry::current) {
      geometry_nodes_.swap(node_);  // the orientation data stays that of these corners
      geometry_ = Geometry::own;
    }
    std::vector<Vec3>().swap(node_);
    placement_ = Placement::shifted;
    shift_ = d;
    // Rounding is monotonic, so min/max of (orig + d) is (min/max of orig) + d, bit for bit.
    box_.lo = box_orig_.lo + d;
    box_.hi = box_orig_.hi + d;
    return;
  }
  make_explicit();
  for (std::size_t s = 0; s < node_.size(); ++s) node_[s] = node_orig_[s] + d;
  compute_geometry();
  orientation_is_orig_ = true;
}

void TriMesh::place_rotated(const Vec3& axis, const Vec3& point, double angle) {
  make_explicit();
  for (std::size_t s = 0; s < node_.size(); ++s)
    node_[s] = rotate_point(node_orig_[s], axis, point, angle);
  compute_geometry();
  orientation_is_orig_ = angle == 0.0;
}

void TriMesh::incremental_translate(const Vec3& dx) {
  make_explicit();
  if (geometry_ == Geometry::current) {
    geometry_nodes_ = node_;  // the orientation data stays that of the corners before the move
    geometry_ = Geometry::own;
  }
  for (Vec3& p : node_) p += dx;
  compute_positions_only();
}

void TriMesh::incremental_rotate(const Vec3& axis, const Vec3& point, double angle) {
  make_explicit();
  for (Vec3& p : node_) p = rotate_point(p, axis, point, angle);
  compute_geometry();
  orientation_is_orig_ = false;
}

void TriMesh::rebase() {
  reference_to_nodes();
  orientation_is_orig_ = true;
  if (placement_ == Placement::originals) return;  // the originals are the current corners
  make_explicit();
  if (geometry_ == Geometry::originals) {
    geometry_nodes_.swap(node_orig_);  // the orientation data stays that of the old originals
    geometry_ = Geometry::own;
  } else if (geometry_ == Geometry::current) {
    geometry_ = Geometry::originals;
  }
  node_orig_.swap(node_);
  std::vector<Vec3>().swap(node_);
  placement_ = Placement::originals;
  compute_original_bounds();
}
void TriMesh::compute_original_bounds() {
  box_orig_ = Box3{};
  centroid_box_orig_ = Box3{};
  orig_abs_max_ = 0.0;
  if (n_ == 0) return;
  box_orig_.lo = box_orig_.hi = node_orig_[0];
  centroid_box_orig_.lo = centroid_box_orig_.hi =
      (node_orig_[0] + node_orig_[1] + node_orig_[2]) / 3.0;
  for (int t = 0; t < n_; ++t) {
    const Vec3* p = &node_orig_[3 * static_cast<std::size_t>(t)];
    const Vec3 c = (p[0] + p[1] + p[2]) / 3.0;
    for (int d = 0; d < 3; ++d) {
      for (int k = 0; k < 3; ++k) {
        box_orig_.lo[d] = std::min(box_orig_.lo[d], p[k][d]);
        box_orig_.hi[d] = std::max(box_orig_.hi[d], p[k][d]);
        orig_abs_max_ = std::max(orig_abs_max_, std::abs(p[k][d]));
      }
      centroid_box_orig_.lo[d] = std::min(centroid_box_orig_.lo[d], c[d]);
      centroid_box_orig_.hi[d] = std::max(centroid_box_orig_.hi[d], c[d]);
    }
  }
}

namespace {
double abs_max(const Vec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }
}  // namespace

Box3 TriMesh::centroid_bound() const {
  if (placement_ != Placement::shifted) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    return Box3{{-inf, -inf, -inf}, {inf, inf, inf}};  // not known without the loop
  }
  // Each corner sum and the mean round by a few ulp of the largest coordinate: 1e-13 of it
  // is ample (about 400 ulp).
  const double e = 1e-13 * (orig_abs_max_ + abs_max(shift_)) + 1e-300;
  const Vec3 pad{e, e, e};
  return Box3{centroid_box_orig_.lo + shift_ - pad, centroid_box_orig_.hi + shift_ + pad};
}

void TriMesh::record_reference() {
  if (placement_ == Placement::originals) {
    reference_ = Reference::originals;
    std::vector<Vec3>().swap(reference_nodes_);
    return;
  }
  if (placement_ == Placement::shifted) {
    reference_ = Reference::shift;
    reference_shift_ = shift_;
    std::vector<Vec3>().swap(reference_nodes_);
    return;
  }
  reference_ = Reference::nodes;
  reference_nodes_.assign(node_.begin(), node_.end());
}

void TriMesh::set_reference(std::vector<Vec3> nodes) {
  reference_ = Reference::nodes;
  reference_nodes_ = std::move(nodes);
}

bool TriMesh::has_reference() const {
  return reference_ == Reference::shift || reference_ == Reference::originals ||
         (reference_ == Reference::nodes && reference_nodes_.size() == node_orig_.size());
}

const std::vector<Vec3>& TriMesh::reference_nodes() const {
  if (reference_ == Reference::originals) reference_nodes_ = node_orig_;
  if (reference_ == Reference::shift) {
    // The nodes as they were placed when recorded: the same sums.
    reference_nodes_.resize(node_orig_.size());
    for (std::size_t s = 0; s < node_orig_.size(); ++s)
      reference_nodes_[s] = node_orig_[s] + reference_shift_;
  }
  return reference_nodes_;
}

void TriMesh::reference_to_nodes() {
  if (reference_ != Reference::shift && reference_ != Reference::originals) return;
  reference_nodes();
  reference_ = Reference::nodes;
}

bool TriMesh::moved_beyond(double limit) const {
  if ((reference_ == Reference::shift || reference_ == Reference::originals) &&
      placement_ != Placement::explicit_nodes) {
    // Every corner moved by shift − reference up to the round-off of the two placements
    // (a few ulp of the largest coordinate): decide from that unless it is too close to call.
    // The originals are "shift 0" here, as reference or as placement: o − o and (o + 0) − o
    // are the same lengths. (Forming the reference nodes here would hold 72 bytes a triangle.)
    const Vec3 ref = reference_ == Reference::shift ? reference_shift_ : Vec3{};
    const Vec3 shift = placement_ == Placement::shifted ? shift_ : Vec3{};
    if (reference_ == Reference::originals && placement_ == Placement::originals)
      return 0.0 > limit;
    const double moved = norm(shift - ref);
    const double e = 1e-14 * (orig_abs_max_ + std::max(abs_max(shift), abs_max(ref)) + moved);
    if (moved + e <= limit) return false;
    if (moved - e > limit) return true;
  }
  return max_displacement(reference_nodes()) > limit;
}

std::size_t TriMesh::memory_bytes() const {
  const auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return bytes(node_orig_) + bytes(node_) + bytes(geometry_nodes_) + bytes(node_vel_) +
         bytes(node_index_) + bytes(face_) + bytes(placed_) + bytes(file_index_) +
         bytes(reference_nodes_);
}

double TriMesh::max_displacement(std::span<const Vec3> reference) const {
  double m2 = 0.0;
  const std::size_t n = std::min(reference.size(), node_orig_.size());
  for (std::size_t s = 0; s < n; ++s)
    m2 = std::max(
        m2, norm2(placed_node(static_cast<int>(s / 3), static_cast<int>(s % 3)) - reference[s]));
  return std::sqrt(m2);
}

}  // namespace servodem::mesh
