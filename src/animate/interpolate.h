#pragma once
// Keyframe interpolation (paper §6: parameters as functions of time). Times in seconds.
//   step   - the value of the last key at or before t;
//   linear - straight between the two keys around t;
//   smooth - cubic Hermite between the two keys around t, tangents from Catmull-Rom (finite
//            differences over the neighbouring keys, for uneven key spacing) and zero at the
//            first and last key, so a two-key track eases in and out like smoothstep. With
//            `monotone` (scalar parameters) the tangents are limited as Fritsch & Carlson
//            (1980) do, so the curve never leaves the interval of the two keys around t and a
//            parameter whose keys are in range stays in range between them.
// Outside the key range the value is clamped to the first or last key.
#include <vector>

#include "core/math.h"
#include "scene/scene.h"

namespace jz::animate {

struct Sample {
  Vec3 value{0};
  int exactKey = -1;  // index of the key whose value this is exactly (at a key, clamped,
                      // step), or -1 between keys
};

/// times strictly increasing, values.size() == times.size() >= 1.
Sample interpolateKeys(const std::vector<double>& times, const std::vector<Vec3>& values,
                       scene::Interpolation mode, double t, bool monotone);

/// A non-anchor track at time t (values as stored in its keys).
Sample sampleTrack(const scene::Track& track, double t);

}  // namespace jz::animate
