#pragma once
/// @file
/// @brief VehicleMap: what is known of each vehicle, by id, in a vector kept sorted by id.
///
/// The subset of std::map's interface the core uses, with the same iteration order (ascending id), so a loop over
/// it visits the vehicles in the same reproducible order. Every vehicle steps over the whole map each step
/// (find_neighbours), so the walk is what costs: a contiguous vector walks several times faster than a tree
/// (docs/performance.md, "Experiment throughput"). Lookups are binary searches, as a tree's are. Inserting a new id
/// moves the later entries and invalidates pointers and iterators into the map; vehicles join rarely (at set-up, or
/// when a state with an id not heard before arrives), and no pointer into a map is kept across a step.

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <utility>
#include <vector>

#include "row/protocol/messages.hpp"

namespace row {

template <class T>
class VehicleMap {
 public:
  using key_type = VehicleId;
  using mapped_type = T;
  using value_type = std::pair<VehicleId, T>;
  using iterator = typename std::vector<value_type>::iterator;
  using const_iterator = typename std::vector<value_type>::const_iterator;

  iterator begin() noexcept { return items_.begin(); }
  iterator end() noexcept { return items_.end(); }
  const_iterator begin() const noexcept { return items_.begin(); }
  const_iterator end() const noexcept { return items_.end(); }
  std::size_t size() const noexcept { return items_.size(); }
  bool empty() const noexcept { return items_.empty(); }
  void clear() noexcept { items_.clear(); }

  /// @return the entry of `id`, or end().
  iterator find(const VehicleId& id) {
    const auto it = lower_bound(id);
    return it != items_.end() && it->first == id ? it : items_.end();
  }
  const_iterator find(const VehicleId& id) const {
    const auto it = lower_bound(id);
    return it != items_.end() && it->first == id ? it : items_.end();
  }
  std::size_t count(const VehicleId& id) const { return find(id) == end() ? 0 : 1; }
  /// @return the value of `id`; throws std::out_of_range when absent, as std::map::at does.
  const T& at(const VehicleId& id) const {
    const auto it = find(id);
    if (it == items_.end()) throw std::out_of_range("row::VehicleMap::at: no vehicle " + id);
    return it->second;
  }

  /// @return the value of `id`, inserted value-initialised (in id order) when absent.
  T& operator[](const VehicleId& id) {
    auto it = lower_bound(id);
    if (it == items_.end() || it->first != id) it = items_.insert(it, value_type{id, T{}});
    return it->second;
  }

  /// @return 1 when `id` was there and is removed, else 0.
  std::size_t erase(const VehicleId& id) {
    const auto it = find(id);
    if (it == items_.end()) return 0;
    items_.erase(it);
    return 1;
  }

  friend bool operator==(const VehicleMap& a, const VehicleMap& b) { return a.items_ == b.items_; }

 private:
  iterator lower_bound(const VehicleId& id) {
    return std::lower_bound(items_.begin(), items_.end(), id,
                            [](const value_type& item, const VehicleId& key) { return item.first < key; });
  }
  const_iterator lower_bound(const VehicleId& id) const {
    return std::lower_bound(items_.begin(), items_.end(), id,
                            [](const value_type& item, const VehicleId& key) { return item.first < key; });
  }

  std::vector<value_type> items_;
};

}  // namespace row
