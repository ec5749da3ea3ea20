#pragma once
// Particle storage: structure of arrays indexed by a dense local index 0..size()-1. Local
// indices change when particles are sorted for locality, inserted or removed; the stable id
// is what history, restarts and output use.

#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "util/vec3.h"

namespace servodem::core {

using ParticleId = std::int64_t;

/// The largest particle id accepted from a data or restart file (2^53: every id is exact as a
/// double in formulas and output).
inline constexpr ParticleId kMaxParticleId = ParticleId{1} << 53;

/// A per-particle value a script defines (fix property/atom): `width` numbers per particle,
/// which travel with it through sorting, removal and insertion.
struct ParticleProperty {
  std::string name;              ///< the property's name (fix property/atom NAME)
  std::string owner;             ///< the fix that defined it
  std::vector<double> defaults;  ///< the values of a new particle, one per component
  std::vector<double> values;    ///< values[i * width() + k], i the local index
  std::size_t width() const { return defaults.size(); }
};

class Particles {
 public:
  std::vector<Vec3> x;                       ///< position [m]
  std::vector<Vec3> v;                       ///< velocity [m/s]
  std::vector<Vec3> omega;                   ///< angular velocity [rad/s]
  std::vector<Vec3> f;                       ///< force [N]
  std::vector<Vec3> torque;                  ///< torque [N m]
  std::vector<double> radius;                ///< [m]
  std::vector<double> density;               ///< [kg/m^3]
  std::vector<double> mass;                  ///< [kg]
  std::vector<int> type;                     ///< atom type 1..ntypes
  std::vector<std::uint32_t> mask;           ///< group bits; bit 0 is group "all"
  std::vector<ParticleId> id;                ///< stable id, 1-based
  std::vector<std::array<int, 3>> image;     ///< periodic image counts
  std::vector<ParticleProperty> properties;  ///< script-defined per-particle values

  std::size_t size() const { return id.size(); }
  bool empty() const { return id.empty(); }

  /// Appends a particle at rest; mass from radius and density. Returns its local index.
  std::size_t add(ParticleId pid, int ptype, const Vec3& position, double r, double rho);

  /// Defines (or redefines) property `name` owned by fix `owner`: every particle, present and
  /// future, starts with `defaults`.
  void add_property(const std::string& name, const std::string& owner,
                    std::vector<double> defaults);
  /// Removes property `name` if fix `owner` still owns it.
  void remove_property(const std::string& name, const std::string& owner);
  /// The property `name`, or nullptr.
  ParticleProperty* find_property(const std::string& name);

  /// Recomputes one particle's mass from its radius and density [kg].
  void update_mass(std::size_t i);

  /// Reorders every array so that new index k holds old index order[k]. Ids stay attached.
  void permute(const std::vector<std::uint32_t>& order);

  /// Removes the particles whose flag is set, keeping the order of the rest.
  void remove_if_flagged(const std::vector<char>& flag);

  /// Local index of a stable id, or -1. Rebuilt by rebuild_map() after reorders.
  std::int64_t index_of(ParticleId pid) const {
    if (!sparse_ids_)
      return (pid >= 0 && static_cast<std::size_t>(pid) < map_.size())
                 ? map_[static_cast<std::size_t>(pid)]
                 : -1;
    const auto it = sparse_map_.find(pid);
    return it == sparse_map_.end() ? -1 : it->second;
  }
  void rebuild_map();
  /// Gives particle i the id `new_ids[i]` (delete_atoms' `compress`); max_id follows.
  void renumber(const std::vector<ParticleId>& new_ids);
  /// Whether ids are looked up in a hash map (ids far above the particle count) rather than
  /// the dense array.
  bool sparse_ids() const { return sparse_ids_; }
  ParticleId max_id() const { return max_id_; }
  void note_id(ParticleId pid) {
    if (pid > max_id_) max_id_ = pid;
  }

  /// Bytes held by the particle arrays (for the memory report).
  std::size_t memory_bytes() const;

 private:
  /// The dense map is used while the largest id is at most this (8 bytes per id: at most
  /// 64 bytes per particle plus 8 MB); sparser ids (a data file numbered 1, 10^9, …) use a hash.
  static std::size_t dense_id_limit(std::size_t count) {
    return (std::size_t{1} << 20) + 8 * count;
  }
  void set_index(ParticleId pid, std::size_t index);

  std::vector<std::int64_t> map_;  // id -> local index (LIGGGHTS' "map array")
  std::unordered_map<ParticleId, std::int64_t> sparse_map_;
  bool sparse_ids_ = false;
  ParticleId max_id_ = 0;
};

}  // namespace servodem::core
