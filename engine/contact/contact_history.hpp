#pragma once
// Per-contact state, stored contiguously beside the pair list, and carried across neighbour-list
// rebuilds by the persistent ids of the two bodies (a particle id, or a wall index for walls).
// A contact that opens loses its history (set to zero); only touching contacts are carried.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/reserve_headroom.hpp"
#include "core/vec3.hpp"

namespace scree {

struct ContactHistory {
  Vec3 shear_m = Vec3::Zero();             // stored tangential spring displacement
  Vec3 rolling_torque_n_m = Vec3::Zero();  // stored epsd / epsd2 rolling spring torque
};

struct ContactKey {
  std::uint64_t a = 0, b = 0;
  friend bool operator<(const ContactKey& x, const ContactKey& y) { return x.a < y.a || (x.a == y.a && x.b < y.b); }
  friend bool operator==(const ContactKey& x, const ContactKey& y) { return x.a == y.a && x.b == y.b; }
};

inline ContactKey particle_pair_key(std::uint64_t id1, std::uint64_t id2) {
  return id1 < id2 ? ContactKey{id1, id2} : ContactKey{id2, id1};
}

// Sorted snapshot of the histories of touching contacts, taken before a rebuild.
class HistorySnapshot {
 public:
  void clear() {
    entries_.clear();
    indexed_ = false;
  }
  void add(const ContactKey& key, const ContactHistory& h) { entries_.push_back({key, h}); }
  void finish() {
    std::sort(entries_.begin(), entries_.end(), [](const Entry& x, const Entry& y) { return x.key < y.key; });
    // Where the entries of each first id start, so that a lookup scans the few entries of its own
    // first id instead of searching them all (the list rebuild looks up every listed pair). Ids
    // are dense (0 .. particles - 1); for sparse ids the index would be large, and lookups search.
    const std::uint64_t max_a = entries_.empty() ? 0 : entries_.back().key.a;
    indexed_ = max_a < 8 * static_cast<std::uint64_t>(entries_.size()) + 65536;
    if (!indexed_) return;
    reserve_headroom(first_of_, static_cast<std::size_t>(max_a) + 2);
    first_of_.assign(static_cast<std::size_t>(max_a) + 2, 0);
    for (const Entry& e : entries_) ++first_of_[static_cast<std::size_t>(e.key.a) + 1];
    for (std::size_t a = 1; a < first_of_.size(); ++a) first_of_[a] += first_of_[a - 1];
  }
  // The stored history, or a zero history for a new contact.
  ContactHistory find(const ContactKey& key) const {
    const ContactHistory* h = lookup(key);
    return h ? *h : ContactHistory{};
  }
  // The stored history, or nullptr when the contact was not touching.
  const ContactHistory* lookup(const ContactKey& key) const {
    if (indexed_) {
      if (key.a + 1 >= first_of_.size()) return nullptr;
      for (std::uint32_t q = first_of_[key.a]; q < first_of_[key.a + 1]; ++q)
        if (entries_[q].key.b == key.b) return &entries_[q].history;
      return nullptr;
    }
    auto it = std::lower_bound(entries_.begin(), entries_.end(), key,
                               [](const Entry& e, const ContactKey& k) { return e.key < k; });
    return (it != entries_.end() && it->key == key) ? &it->history : nullptr;
  }
  template <class F>
  void for_each(F&& f) const {
    for (const Entry& e : entries_) f(e.key, e.history);
  }
  std::size_t size() const { return entries_.size(); }
  std::size_t capacity_bytes() const {
    return entries_.capacity() * sizeof(Entry) + first_of_.capacity() * sizeof(std::uint32_t);
  }

 private:
  struct Entry {
    ContactKey key;
    ContactHistory history;
  };
  std::vector<Entry> entries_;
  std::vector<std::uint32_t> first_of_;  // entries of first id a: [first_of_[a], first_of_[a + 1])
  bool indexed_ = false;
};

}  // namespace scree
