#pragma once
// Running a computation on a thread with a deep stack. CGAL's Boolean operations walk the
// faces of their arrangement recursively (Gps_on_surface_base_2's Arr_bfs_scanner,
// all_incident_faces: a stack frame per face along a chain of faces), so an even-odd design
// of a few hundred crossing subpaths overflowed the 8 MiB main stack under ASan
// (fuzz_svg_path), and a larger one would in any build. geom2's Boolean operations run here.
#include <cstddef>
#include <functional>
#include <optional>
#include <utility>

namespace jz {

/// Address space reserved for the deep stack (pages are committed only as they are used).
inline constexpr std::size_t kDeepStackBytes = std::size_t(512) << 20;

/// Runs fn on a new thread whose stack holds `bytes`, waits for it and rethrows whatever it
/// threw. If no such thread can be made (address-space limits), runs fn here.
void runWithStack(std::size_t bytes, const std::function<void()>& fn);

/// f() on a deep stack (kDeepStackBytes), its result returned.
template <class F>
auto withDeepStack(F&& f) -> decltype(f()) {
  using R = decltype(f());
  std::optional<R> result;
  runWithStack(kDeepStackBytes, [&] { result.emplace(f()); });
  return std::move(*result);
}

}  // namespace jz
