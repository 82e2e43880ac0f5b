#pragma once
// Typed errors in three classes (errorClass): input the user can fix (bad files, options,
// regions that cannot hold the pattern; exit status 2), the environment (no Vulkan device, a
// missing program such as rsvg-convert or ffmpeg, no network; exit 3) and bugs (broken
// invariants, solvers failing on valid input; exit 1).
// Assertions throw and stay on in release builds (geometry-central style).
#include <stdexcept>
#include <string>
#include <string_view>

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

class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message)
      : std::runtime_error(message), code_(code) {}
  [[nodiscard]] ErrorCode code() const { return code_; }
  /// True for errors caused by the user's input (exit code 2).
  [[nodiscard]] bool isUserError() const { return jz::errorClass(code_) == ErrorClass::User; }
  [[nodiscard]] ErrorClass errorClass() const { return jz::errorClass(code_); }

 private:
  ErrorCode code_;
};

[[noreturn]] void assertionFailed(const char* expr, const char* file, int line,
                                  const std::string& msg);

}  // namespace jz

/// Assertion that throws jz::Error(Internal); on in every build type.
#define JZ_ASSERT(cond, msg)                                           \
  do {                                                                 \
    if (!(cond)) ::jz::assertionFailed(#cond, __FILE__, __LINE__, msg); \
  } while (0)
