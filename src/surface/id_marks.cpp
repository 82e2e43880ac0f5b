#include "surface/id_marks.h"

#include <memory>

namespace jz::surface {
namespace {

// The calling thread's free marks; a lease takes one (or makes one) and puts it back.
std::vector<std::unique_ptr<IdMarks>>& freeMarks() {
  thread_local std::vector<std::unique_ptr<IdMarks>> pool;
  return pool;
}

}  // namespace

MarksLease::MarksLease() {
  auto& pool = freeMarks();
  if (pool.empty()) {
    marks_ = new IdMarks();
  } else {
    marks_ = pool.back().release();
    pool.pop_back();
  }
}

MarksLease::~MarksLease() {
  try {
    freeMarks().emplace_back(marks_);
  } catch (...) {  // no room to keep it: the next lease makes another
    delete marks_;
  }
}

}  // namespace jz::surface
