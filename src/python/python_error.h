#pragma once
// jz::Error as Python exceptions: jianzhi.Error and its three classes (InputError,
// EnvironmentFailure, InternalError) for the command line's exit classes (core/error.h), each
// carrying the message, the key path it names, the error code and the exit status.
#include <optional>
#include <string>

#include <pybind11/pybind11.h>

#include "core/error.h"

namespace jz::python {

/// The key path an error met while handling origin names: its context's (ErrorContext::keyPath,
/// e.g. "placements[1].scale", or "placements[2]" for an engine error about placement 2);
/// nullopt when it names none, or names a key of another file (a mesh, an SVG design).
std::optional<std::string> keyPathOf(const Error& e, const std::string& origin);

/// An error about the value at key (a key path of origin's document, or of a function's
/// argument when origin is empty), its context filled as the scene reader fills it.
Error keyedError(ErrorCode code, const std::string& origin, const std::string& key, const std::string& message);

/// Defines the exception classes in m and registers the translator of jz::Error.
void registerErrors(pybind11::module_& m);

/// A jz::Error met while handling origin (a scene file, or "scene" for a dict): the
/// translator finds its key path relative to origin.
class OriginError : public Error {
 public:
  OriginError(const Error& e, std::string origin) : Error(e), origin_(std::move(origin)) {}
  [[nodiscard]] const std::string& origin() const { return origin_; }

 private:
  std::string origin_;
};

/// Runs f; a jz::Error from it leaves as an OriginError of origin.
template <typename F>
auto withOrigin(const std::string& origin, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const OriginError&) {
    throw;
  } catch (const Error& e) {
    throw OriginError(e, origin);
  }
}

}  // namespace jz::python
