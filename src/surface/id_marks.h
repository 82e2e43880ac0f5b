#pragma once
// A set (and map to int) over the ids 0 .. n-1 of a mesh's faces or vertices, for one pass of
// the region code: a stamp per id, so a fresh pass clears it in O(1) and reading or marking an
// id is one array access. Passes on one thread reuse the same arrays (MarksLease), so a region
// costs what it touches, not the mesh (the arrays grow to the mesh once per thread).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace jz::surface {

class IdMarks {
 public:
  /// Empties the set for ids 0 .. n-1 (withValues: also usable as a map).
  void reset(std::size_t n, bool withValues = false) {
    if (stamp_.size() < n) stamp_.resize(n, 0);
    if (withValues && value_.size() < n) value_.resize(n);
    if (++epoch_ == 0) {  // the stamp wrapped: every old stamp could read as current
      std::fill(stamp_.begin(), stamp_.end(), 0);
      epoch_ = 1;
    }
  }
  /// Marks id; true when it was not marked.
  bool insert(int id) {
    std::uint32_t& s = stamp_[std::size_t(id)];
    if (s == epoch_) return false;
    s = epoch_;
    return true;
  }
  [[nodiscard]] bool contains(int id) const { return stamp_[std::size_t(id)] == epoch_; }
  /// Marks id with value (reset withValues); true when it was not marked (an old value stays).
  bool tryEmplace(int id, int value) {
    if (!insert(id)) return false;
    value_[std::size_t(id)] = value;
    return true;
  }
  /// The value of a marked id, nullptr for an unmarked one.
  [[nodiscard]] int* find(int id) { return contains(id) ? &value_[std::size_t(id)] : nullptr; }

 private:
  std::vector<std::uint32_t> stamp_;
  std::vector<int> value_;
  std::uint32_t epoch_ = 0;
};

/// An IdMarks of the calling thread's pool, handed back when the lease ends: nested and
/// concurrent passes (another thread, a distance callback that grows a region) get their own.
class MarksLease {
 public:
  MarksLease();
  ~MarksLease();
  MarksLease(const MarksLease&) = delete;
  MarksLease& operator=(const MarksLease&) = delete;
  IdMarks& operator*() const { return *marks_; }
  IdMarks* operator->() const { return marks_; }

 private:
  IdMarks* marks_;
};

}  // namespace jz::surface
