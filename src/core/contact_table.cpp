#include "core/contact_table.h"

#include <algorithm>

namespace servodem::core {

namespace {

// Index of the row owned by `owner` in a sparse table, or -1.
std::int64_t find_row(const ContactTable& t, std::uint32_t owner) {
  if (t.dense) return owner < t.rows() ? static_cast<std::int64_t>(owner) : -1;
  auto it = std::lower_bound(t.owners.begin(), t.owners.end(), owner);
  if (it == t.owners.end() || *it != owner) return -1;
  return it - t.owners.begin();
}

// Entry index of `partner` in row r, or -1.
std::int64_t find_entry(const ContactTable& t, std::size_t r, std::uint32_t partner) {
  const auto begin = t.partners.begin() + t.offsets[r];
  const auto end = t.partners.begin() + t.offsets[r + 1];
  auto it = std::lower_bound(begin, end, partner);
  if (it == end || *it != partner) return -1;
  return it - t.partners.begin();
}

}  // namespace

ContactTable live_entries(const ContactTable& table) {
  ContactTable out;
  out.clear();
  out.history_size = table.history_size;
  out.dense = false;
  const std::size_t hsz = static_cast<std::size_t>(table.history_size);
  if (hsz == 0 || table.history.size() != table.entries() * hsz) return out;
  // Sized exactly first: in a dense bed nearly every entry is live, and a grown vector's
  // slack would cost more than the table it replaces.
  std::size_t live_count = 0, live_rows = 0;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    std::size_t in_row = 0;
    for (std::size_t k = table.offsets[r]; k < table.offsets[r + 1]; ++k) in_row += table.live(k);
    live_count += in_row;
    live_rows += in_row > 0;
  }
  out.owners.resize(live_rows);
  out.offsets.resize(live_rows + 1);
  out.partners.resize(live_count);
  out.history.resize(live_count * hsz);
  // Written by index into the sized arrays: a vector insert per entry cost more than the
  // rest of the copy.
  const double* src = table.history.data();
  double* dst = out.history.data();
  std::size_t w = 0, wr = 0;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const std::size_t w_row = w;
    for (std::size_t k = table.offsets[r]; k < table.offsets[r + 1]; ++k) {
      if (!table.live(k)) continue;
      out.partners[w] = table.partners[k];
      std::copy_n(src + k * hsz, hsz, dst + w * hsz);
      ++w;
    }
    if (w > w_row) {
      out.owners[wr] = table.owner_of_row(r);
      out.offsets[++wr] = static_cast<std::uint32_t>(w);
    }
  }
  return out;
}

void transfer_history(const ContactTable& old_table, ContactTable& new_table,
                      const IndexRemap& remap) {
  const int hs = new_table.history_size;
  if (hs == 0 || old_table.history_size != hs) return;
  const std::size_t hsz = static_cast<std::size_t>(hs);

  if (!remap.order_changed) {
    // Same local order: walk both tables row by row, partners ascending in both.
    std::size_t nr = 0;
    for (std::size_t r = 0; r < old_table.rows(); ++r) {
      const std::uint32_t owner = old_table.owner_of_row(r);
      if (new_table.dense) {
        nr = owner;
        if (nr >= new_table.rows()) continue;
      } else {
        while (nr < new_table.rows() && new_table.owners[nr] < owner) ++nr;
        if (nr >= new_table.rows() || new_table.owners[nr] != owner) continue;
      }
      std::size_t kn = new_table.offsets[nr];
      const std::size_t kn_end = new_table.offsets[nr + 1];
      for (std::size_t k = old_table.offsets[r]; k < old_table.offsets[r + 1]; ++k) {
        if (!old_table.live(k)) continue;
        const std::uint32_t partner = old_table.partners[k];
        while (kn < kn_end && new_table.partners[kn] < partner) ++kn;
        if (kn < kn_end && new_table.partners[kn] == partner)
          std::copy_n(old_table.history.data() + k * hsz, hsz, new_table.history.data() + kn * hsz);
      }
    }
    return;
  }

  // The local order changed: map each live entry through the particle ids and place it by
  // a search in its new row (rows are short and ascending).
  for (std::size_t r = 0; r < old_table.rows(); ++r) {
    const std::int64_t owner = remap.map(old_table.owner_of_row(r));
    if (owner < 0) continue;
    for (std::size_t k = old_table.offsets[r]; k < old_table.offsets[r + 1]; ++k) {
      if (!old_table.live(k)) continue;
      std::int64_t a = owner;
      std::int64_t b = old_table.partners[k];
      bool negate = false;
      if (remap.partners_are_particles) {
        b = remap.map(old_table.partners[k]);
        if (b < 0) continue;
        if (b < a) {
          std::swap(a, b);
          negate = true;
        }
      }
      const std::int64_t nr = find_row(new_table, static_cast<std::uint32_t>(a));
      if (nr < 0) continue;
      const std::int64_t kn =
          find_entry(new_table, static_cast<std::size_t>(nr), static_cast<std::uint32_t>(b));
      if (kn < 0) continue;
      const double* src = old_table.history.data() + k * hsz;
      double* dst = new_table.history.data() + static_cast<std::size_t>(kn) * hsz;
      for (std::size_t c = 0; c < hsz; ++c) dst[c] = negate ? -src[c] : src[c];
    }
  }
}

}  // namespace servodem::core
