#pragma once
// Running a computation on a deep stack. CGAL's Boolean operations walk the faces of their
// arrangement recursively (Gps_on_surface_base_2's Arr_bfs_scanner, all_incident_faces: a
// stack frame per face along a chain of faces), so an even-odd design of a hundred crossing
// subpaths overflowed the 8 MiB main stack under ASan (fuzz_svg_path), and a larger one would
// in any build. geom2's Boolean operations run here.
#include <cstddef>
#include <functional>
#include <optional>
#include <utility>

namespace jz {

/// Address space reserved for the deep stack (pages are committed only as they are used).
inline constexpr std::size_t kDeepStackBytes = std::size_t(512) << 20;

/// Runs fn on one long-lived worker thread whose stack holds kDeepStackBytes (made at first
/// use; callers from several threads take turns), waits for it and rethrows whatever it threw.
/// Called from that thread, or if the thread cannot be made, fn runs where it is.
void runOnDeepStack(const std::function<void()>& fn);

/// f() on the deep stack, its result returned.
template <class F>
auto withDeepStack(F&& f) -> decltype(f()) {
  using R = decltype(f());
  std::optional<R> result;
  runOnDeepStack([&] { result.emplace(f()); });
  return std::move(*result);
}

}  // namespace jz
