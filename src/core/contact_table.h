#pragma once
// Candidate contacts in compressed rows, with contact history aligned to the entries.
//
// Rows belong to owners (local particle indices, ascending); each row lists partners in
// ascending order (a particle index for pairs, a triangle id for meshes, 0 for a primitive
// wall). The history is a separate flat array, `history_size` doubles per entry, so a
// frictionless scene stores none. When the candidate list is rebuilt, live history moves to
// the new entries by matching (owner, partner) — through particle ids when the local order
// changed — so history never lives inside the neighbour search and a rebuild at another
// step gives the same forces.

#include <cstdint>
#include <functional>
#include <vector>

#include "core/particles.h"

namespace servodem::core {

struct ContactTable {
  std::vector<std::uint32_t> owners;    ///< owner of each row, ascending (dense tables: empty)
  std::vector<std::uint32_t> offsets;   ///< row r spans entries [offsets[r], offsets[r+1])
  std::vector<std::uint32_t> partners;  ///< partner of each entry, ascending within a row
  std::vector<double> history;          ///< history_size doubles per entry
  int history_size = 0;
  bool dense = false;  ///< row r belongs to particle r (the pair list); else see owners

  std::size_t rows() const { return offsets.empty() ? 0 : offsets.size() - 1; }
  std::size_t entries() const { return partners.size(); }
  std::uint32_t owner_of_row(std::size_t r) const {
    return dense ? static_cast<std::uint32_t>(r) : owners[r];
  }
  void clear() {
    owners.clear();
    offsets.assign(1, 0);
    partners.clear();
    history.clear();
  }
  /// Whether the history of entry k is non-zero (a live contact).
  bool live(std::size_t k) const {
    const double* h = history.data() + k * static_cast<std::size_t>(history_size);
    for (int c = 0; c < history_size; ++c)
      if (h[c] != 0.0) return true;
    return false;
  }
  std::size_t memory_bytes() const {
    return owners.capacity() * 4 + offsets.capacity() * 4 + partners.capacity() * 4 +
           history.capacity() * sizeof(double);
  }
};

/// How the old table's indices map to the new ones.
struct IndexRemap {
  /// True when particle local indices changed since the old table was built (sort, removal).
  bool order_changed = false;
  /// Old local index -> new local index or -1 (only read when order_changed).
  std::function<std::int64_t(std::uint32_t)> particle;
  /// The same map as a table (old index -> new index or -1), when the owner of the remap
  /// made one: transfer_history reads it instead of calling `particle` for every entry.
  const std::vector<std::int64_t>* old_to_new = nullptr;
  /// New index of old index `old_index`, or -1.
  std::int64_t map(std::uint32_t old_index) const {
    if (old_to_new)
      return old_index < old_to_new->size() ? (*old_to_new)[old_index] : std::int64_t{-1};
    return particle(old_index);
  }
  /// Partners are particles (pair table: remap them too, and keep owner < partner by
  /// negating the antisymmetric history when the roles swap).
  bool partners_are_particles = false;
  /// False for a rebuild made only for a spatial sort: displacement references (half-skin
  /// checks of particles and meshes) keep counting from the last full build.
  bool restarts_skin_check = true;
};

/// The live entries of `table` only, as a sparse table (rows that hold at least one live
/// entry, same owners and partners). Carrying this across a rebuild instead of the whole old
/// table keeps one full pair table in memory, not two.
ContactTable live_entries(const ContactTable& table);

/// Moves the live history of `old_table` into `new_table` (whose entries must already be
/// built and whose history is sized and zeroed).
void transfer_history(const ContactTable& old_table, ContactTable& new_table,
                      const IndexRemap& remap);

}  // namespace servodem::core
