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
  for (ParticleProperty& q : properties)
    q.values.insert(q.values.end(), q.defaults.begin(), q.defaults.end());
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
// The same for a property of `width` values per particle.
void apply_order(std::vector<double>& data, std::size_t width,
                 const std::vector<std::uint32_t>& order) {
  std::vector<double> out(order.size() * width);
  for (std::size_t k = 0; k < order.size(); ++k)
    std::copy_n(data.begin() + static_cast<std::ptrdiff_t>(order[k] * width), width,
                out.begin() + static_cast<std::ptrdiff_t>(k * width));
  data.swap(out);
}
void drop_flagged(std::vector<double>& data, std::size_t width, const std::vector<char>& flag) {
  std::size_t w = 0;
  for (std::size_t r = 0; r < flag.size(); ++r)
    if (!flag[r]) {
      std::copy_n(data.begin() + static_cast<std::ptrdiff_t>(r * width), width,
                  data.begin() + static_cast<std::ptrdiff_t>(w * width));
      ++w;
    }
  data.resize(w * width);
}
}  // namespace

void Particles::add_property(const std::string& name, const std::string& owner,
                             std::vector<double> defaults) {
  ParticleProperty* q = find_property(name);
  if (!q) q = &properties.emplace_back();
  q->name = name;
  q->owner = owner;
  q->defaults = std::move(defaults);
  q->values.clear();
  for (std::size_t i = 0; i < size(); ++i)
    q->values.insert(q->values.end(), q->defaults.begin(), q->defaults.end());
}

void Particles::remove_property(const std::string& name, const std::string& owner) {
  properties.erase(
      std::remove_if(properties.begin(), properties.end(),
                     [&](const ParticleProperty& q) { return q.name == name && q.owner == owner; }),
      properties.end());
}

ParticleProperty* Particles::find_property(const std::string& name) {
  for (ParticleProperty& q : properties)
    if (q.name == name) return &q;
  return nullptr;
}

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
  for (ParticleProperty& q : properties) apply_order(q.values, q.width(), order);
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
  for (ParticleProperty& q : properties) drop_flagged(q.values, q.width(), flag);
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
  std::size_t extra = 0;
  for (const ParticleProperty& q : properties) extra += q.values.capacity() * sizeof(double);
  return extra +
         n * (5 * sizeof(Vec3) + 3 * sizeof(double) + sizeof(int) + sizeof(std::uint32_t) +
              sizeof(ParticleId) + sizeof(std::array<int, 3>)) +
         map_.capacity() * sizeof(std::int64_t) +
         sparse_map_.size() * (sizeof(ParticleId) + sizeof(std::int64_t) + 2 * sizeof(void*));
}

}  // namespace servodem::core
