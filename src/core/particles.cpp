#include "core/particles.h"

#include <algorithm>
#include <numbers>

namespace servodem::core {

std::size_t Particles::add(ParticleId pid, int ptype, const Vec3& position, double r, double rho) {
  x.push_back(position);
  v.emplace_back();
  omega.emplace_back();
  f.emplace_back();
  torque.emplace_back();
  radius.push_back(r);
  density.push_back(rho);
  mass.push_back(4.0 / 3.0 * std::numbers::pi * r * r * r * rho);
  type.push_back(ptype);
  mask.push_back(1u);
  id.push_back(pid);
  image.push_back({0, 0, 0});
  note_id(pid);
  const std::size_t index = id.size() - 1;
  if (!sparse_ids_ && static_cast<std::size_t>(pid) > dense_id_limit(id.size())) {
    rebuild_map();  // switches to the hash map, this particle included
    return index;
  }
  set_index(pid, index);
  return index;
}

void Particles::set_index(ParticleId pid, std::size_t index) {
  if (sparse_ids_) {
    sparse_map_[pid] = static_cast<std::int64_t>(index);
    return;
  }
  if (static_cast<std::size_t>(pid) >= map_.size())
    map_.resize(static_cast<std::size_t>(pid) + 1, -1);
  map_[static_cast<std::size_t>(pid)] = static_cast<std::int64_t>(index);
}

void Particles::update_mass(std::size_t i) {
  const double r = radius[i];
  mass[i] = 4.0 / 3.0 * std::numbers::pi * r * r * r * density[i];
}

namespace {
template <class T>
void apply_order(std::vector<T>& data, const std::vector<std::uint32_t>& order) {
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = data[order[k]];
  data.swap(out);
}
template <class T>
void drop_flagged(std::vector<T>& data, const std::vector<char>& flag) {
  std::size_t w = 0;
  for (std::size_t r = 0; r < data.size(); ++r)
    if (!flag[r]) data[w++] = data[r];
  data.resize(w);
}
}  // namespace

void Particles::permute(const std::vector<std::uint32_t>& order) {
  apply_order(x, order);
  apply_order(v, order);
  apply_order(omega, order);
  apply_order(f, order);
  apply_order(torque, order);
  apply_order(radius, order);
  apply_order(density, order);
  apply_order(mass, order);
  apply_order(type, order);
  apply_order(mask, order);
  apply_order(id, order);
  apply_order(image, order);
  rebuild_map();
}

void Particles::remove_if_flagged(const std::vector<char>& flag) {
  drop_flagged(x, flag);
  drop_flagged(v, flag);
  drop_flagged(omega, flag);
  drop_flagged(f, flag);
  drop_flagged(torque, flag);
  drop_flagged(radius, flag);
  drop_flagged(density, flag);
  drop_flagged(mass, flag);
  drop_flagged(type, flag);
  drop_flagged(mask, flag);
  drop_flagged(id, flag);
  drop_flagged(image, flag);
  rebuild_map();
}

void Particles::rebuild_map() {
  ParticleId largest = 0;
  for (const ParticleId pid : id) largest = std::max(largest, pid);
  sparse_ids_ = static_cast<std::size_t>(largest) > dense_id_limit(id.size());
  if (sparse_ids_) {
    std::vector<std::int64_t>().swap(map_);
    sparse_map_.clear();
    sparse_map_.reserve(id.size());
  } else {
    std::unordered_map<ParticleId, std::int64_t>().swap(sparse_map_);
    if (map_.size() > static_cast<std::size_t>(largest) + 1)
      map_.resize(static_cast<std::size_t>(largest) + 1);
    std::fill(map_.begin(), map_.end(), -1);
  }
  for (std::size_t i = 0; i < id.size(); ++i) set_index(id[i], i);
}

void Particles::renumber(const std::vector<ParticleId>& new_ids) {
  id = new_ids;
  max_id_ = 0;
  for (const ParticleId pid : id) max_id_ = std::max(max_id_, pid);
  rebuild_map();
}

std::size_t Particles::memory_bytes() const {
  const std::size_t n = x.capacity();
  return n * (5 * sizeof(Vec3) + 3 * sizeof(double) + sizeof(int) + sizeof(std::uint32_t) +
              sizeof(ParticleId) + sizeof(std::array<int, 3>)) +
         map_.capacity() * sizeof(std::int64_t) +
         sparse_map_.size() * (sizeof(ParticleId) + sizeof(std::int64_t) + 2 * sizeof(void*));
}

}  // namespace servodem::core
