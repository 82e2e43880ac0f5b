#pragma once
// Reading values out of a JSON document with errors that say where: every check names the
// key path of the value and the file it came from (and, for a placement's keys, the
// placement), as fields of the jz::Error (core/error.h) that compose its message
// ("scene.json: placements[2].scale: must be a number").
#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>

#include "core/error.h"
#include "core/math.h"

namespace jz::io {

/// Where the values being read are: their file (or "scene", "replay"), the placement when the
/// key paths are below one, and the code of the errors (InvalidArgument for a document's
/// values; ParseError for a file whose structure is at fault).
struct JsonWhere {
  JsonWhere(std::string origin, std::optional<std::size_t> placement = std::nullopt,
            ErrorCode code = ErrorCode::InvalidArgument)
      : origin(std::move(origin)), placement(placement), code(code) {}
  std::string origin;
  std::optional<std::size_t> placement;
  ErrorCode code = ErrorCode::InvalidArgument;
};

/// "path.key", or key when path is empty.
std::string joinKey(const std::string& path, const std::string& key);

/// Throws the error `what` about the value at key path `key`.
[[noreturn]] void fail(const JsonWhere& w, const std::string& key, const std::string& what);

/// Adds where to an error of a value's own check (its key relative to what was checked) at
/// key path `under`, and throws it on (call inside the catch block).
[[noreturn]] void rethrow(const JsonWhere& w, Error& e, const std::string& under = {});

/// j is an object whose keys are all in allowed; an unknown one is named with the nearest
/// allowed key and the whole list. path is j's key path ("" for the top level).
void checkKeys(const nlohmann::json& j, const JsonWhere& w, const std::string& path,
               const std::set<std::string>& allowed);

/// j[key], which must be there ("is required").
const nlohmann::json& required(const nlohmann::json& j, const JsonWhere& w, const std::string& path,
                               const std::string& key);

/// A finite number.
double number(const nlohmann::json& j, const JsonWhere& w, const std::string& key);
/// An array of 2 (3) finite numbers; an element at fault is named "key[i]".
Vec2 vec2(const nlohmann::json& j, const JsonWhere& w, const std::string& key);
Vec3 vec3(const nlohmann::json& j, const JsonWhere& w, const std::string& key);

}  // namespace jz::io
