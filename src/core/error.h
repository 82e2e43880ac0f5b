#pragma once
// Typed errors in three classes (errorClass): input the user can fix (bad files, options,
// regions that cannot hold the pattern; exit status 2), the environment (no Vulkan device, a
// missing program such as rsvg-convert or ffmpeg, no network; exit 3) and bugs (broken
// invariants, solvers failing on valid input; exit 1).
// Assertions throw and stay on in release builds (geometry-central style).
#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace jz {

enum class ErrorCode {
  InvalidArgument,    // a parameter or option out of range, unknown key
  ParseError,         // a file that cannot be parsed (names file and line)
  IoError,            // a file that cannot be opened or written
  PixelOnBackground,  // a screen-space anchor that hits no surface
  NotADisk,           // a region that is not a topological disk
  MeshDefect,         // a region that touches a defect of the input mesh (non-manifold, degenerate)
  PatternDoesNotFit,  // the pattern is larger than the region/model can hold
  SolverFailed,       // a numerical solver did not converge / factorization failed
  GpuError,           // Vulkan error, device lost, or no suitable device (environment)
  Environment,        // a program, library or service the command needs is missing or unreachable
  Internal,           // a bug: a broken invariant
};

constexpr std::string_view toString(ErrorCode c) {
  switch (c) {
    case ErrorCode::InvalidArgument: return "invalid argument";
    case ErrorCode::ParseError: return "parse error";
    case ErrorCode::IoError: return "i/o error";
    case ErrorCode::PixelOnBackground: return "pixel on background";
    case ErrorCode::NotADisk: return "region is not a disk";
    case ErrorCode::MeshDefect: return "region touches a mesh defect";
    case ErrorCode::PatternDoesNotFit: return "pattern does not fit";
    case ErrorCode::SolverFailed: return "solver failed";
    case ErrorCode::GpuError: return "gpu error";
    case ErrorCode::Environment: return "environment";
    case ErrorCode::Internal: return "internal error";
  }
  return "unknown error";
}

enum class ErrorClass { User, Environment, Bug };

constexpr ErrorClass errorClass(ErrorCode c) {
  switch (c) {
    case ErrorCode::GpuError:
    case ErrorCode::Environment: return ErrorClass::Environment;
    case ErrorCode::SolverFailed:  // on input that passed every check: ours to fix
    case ErrorCode::Internal: return ErrorClass::Bug;
    default: return ErrorClass::User;
  }
}

/// The command line's exit status for each class (0 is success).
constexpr int exitCode(ErrorClass c) {
  switch (c) {
    case ErrorClass::User: return 2;
    case ErrorClass::Environment: return 3;
    case ErrorClass::Bug: return 1;
  }
  return 1;
}

/// The exit status of a command that wrote its outputs but left part of its work undone and
/// said what (apply --keep-going with placements that could not be cut).
inline constexpr int kExitPartial = 4;

/// A placement of the document an error is about, as the document numbers it.
struct PlacementRef {
  std::size_t index = 0;
  bool partner = false;  // its mirror partner (scene/mirror.h)
  std::string pattern;   // its pattern id, when known
  /// "placement 2", "placement 0 (mirror partner)", "placement 1 (eye1)",
  /// "placement 0 (mirror partner) (eye1)".
  [[nodiscard]] std::string name() const;
  bool operator==(const PlacementRef&) const = default;
};

/// Where an error happened, kept as data beside the message: each layer fills in what it
/// knows (the scene reader the file and the key path, the engine the placement, mirror
/// expansion and the animation map placements to the document's numbering, animate the
/// frame), and Error::what() composes the text from the fields:
///   ORIGIN: frame F (t = T s): placements[I].KEY: MESSAGE
///   ORIGIN:LINE: KEY: MESSAGE
///   ORIGIN: frame F (t = T s): placement I (mirror partner) (PATTERN): MESSAGE (HOW placement J (P))
struct ErrorContext {
  std::string origin;                    // the file (or "scene") the key path is in; empty: none
  std::optional<std::size_t> line;       // the line of origin, counted from 1 (a parse error's)
  std::optional<std::size_t> frame;      // animation frame, counted from 1
  double time = 0;                       // the frame's time, seconds
  std::optional<PlacementRef> placement;
  /// The key path of the value at fault: below placements[I] when placement is set ("scale",
  /// "region.k", "params.n"), else from the top ("camera.fov_deg"); empty: none.
  std::string key;
  /// Placements whose cuts keep this one from being cut (scene/engine.h), named after the
  /// message as " (HOW placement J (P), ...)".
  std::vector<PlacementRef> blockers;
  std::string blockersHow;               // e.g. "the hole of "
  /// The full key path: "placements[I].KEY", KEY, or "placements[I]" without a key; empty
  /// when the error names no key and no placement.
  [[nodiscard]] std::string keyPath() const;
};

class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message) : Error(code, message, {}) {}
  Error(ErrorCode code, const std::string& message, ErrorContext context);
  [[nodiscard]] ErrorCode code() const { return code_; }
  /// True for errors caused by the user's input (exit code 2).
  [[nodiscard]] bool isUserError() const { return jz::errorClass(code_) == ErrorClass::User; }
  [[nodiscard]] ErrorClass errorClass() const { return jz::errorClass(code_); }

  /// What went wrong, without the context ("must be > 0").
  [[nodiscard]] const std::string& message() const { return message_; }
  [[nodiscard]] const ErrorContext& context() const { return context_; }
  /// The message as it follows a placement's name ("placement 1 (eye1) not cut: REASON"):
  /// the key (below the placement when one is named), the message and the placements in the
  /// way; not the file, the frame or the placement.
  [[nodiscard]] std::string reason() const;
  /// The whole text: the context's fields and the message (see ErrorContext).
  [[nodiscard]] const char* what() const noexcept override { return what_.c_str(); }

  // What a layer adds as the error passes through it (catch by reference, add, `throw;`).
  /// The file, unless one is named already.
  Error& inFile(const std::string& origin);
  /// The line of the file (one a parser found the error on).
  Error& atLine(std::size_t line);
  Error& atPlacement(PlacementRef placement);
  Error& atKey(const std::string& key);
  /// The key is below prefix: "face" under "anchor" is "anchor.face" (a key path joined,
  /// as a value's check does not know where the value sits).
  Error& under(const std::string& prefix);
  Error& atFrame(std::size_t frame, double time);
  Error& blockedBy(std::string how, std::vector<PlacementRef> blockers);
  /// Renames the placement and the blockers (one numbering to another: the engine's
  /// expanded placements to the document's entries, a frame's visible placements to the
  /// scene file's).
  Error& mapPlacements(const std::function<PlacementRef(const PlacementRef&)>& map);

 private:
  void compose();
  ErrorCode code_;
  std::string message_;
  ErrorContext context_;
  std::string what_;
};

[[noreturn]] void assertionFailed(const char* expr, const char* file, int line,
                                  const std::string& msg);

}  // namespace jz

/// Assertion that throws jz::Error(Internal); on in every build type.
#define JZ_ASSERT(cond, msg)                                           \
  do {                                                                 \
    if (!(cond)) ::jz::assertionFailed(#cond, __FILE__, __LINE__, msg); \
  } while (0)
