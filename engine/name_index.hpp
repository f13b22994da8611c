// Names to indices for the look-ups over a chart's blocks (a name may be given
// twice, a pin names its source block): open addressing over views of names
// that outlive the index, so a 100 000-block chart costs no allocation per name.
#pragma once

#include <cstdint>
#include <functional>
#include <string_view>
#include <utility>
#include <vector>

namespace fbc {

class NameIndex {
 public:
  // Room for n names without growing.
  void reserve(std::size_t n) {
    if (n * 2 > table_.size()) rehash(capacity_for(n));
  }

  // name -> value unless the name is there: the value the name has, and whether it was added now.
  std::pair<int, bool> insert(std::string_view name, int value) {
    if ((size_ + 1) * 2 > table_.size()) rehash(capacity_for(size_ + 1));
    Entry& e = slot(name);
    if (e.used) return {e.value, false};
    e = {name, value, true};
    ++size_;
    return {value, true};
  }

  // The value of name, or null.
  const int* find(std::string_view name) const {
    if (table_.empty()) return nullptr;
    const Entry& e = const_cast<NameIndex*>(this)->slot(name);
    return e.used ? &e.value : nullptr;
  }

  std::size_t size() const { return size_; }

  // Every name, in no particular order.
  std::vector<std::string_view> names() const {
    std::vector<std::string_view> v;
    v.reserve(size_);
    for (const Entry& e : table_)
      if (e.used) v.push_back(e.name);
    return v;
  }

 private:
  struct Entry {
    std::string_view name;
    int value = 0;
    bool used = false;
  };

  static std::size_t capacity_for(std::size_t n) {
    std::size_t c = 16;
    while (c < n * 2) c *= 2;
    return c;
  }

  // The entry holding name, or the empty one where it would go (the table is never full).
  Entry& slot(std::string_view name) {
    const std::size_t mask = table_.size() - 1;
    for (std::size_t k = std::hash<std::string_view>{}(name) & mask;; k = (k + 1) & mask)
      if (!table_[k].used || table_[k].name == name) return table_[k];
  }

  void rehash(std::size_t capacity) {
    std::vector<Entry> old(capacity);
    old.swap(table_);
    for (const Entry& e : old)
      if (e.used) slot(e.name) = e;
  }

  std::vector<Entry> table_;
  std::size_t size_ = 0;
};

}  // namespace fbc
