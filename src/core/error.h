#pragma once
// Typed errors. User-facing failures (bad input, unsupported regions) are jz::Error with a
// code the command line maps to exit status 2; bugs are ErrorCode::Internal (exit 1).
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
  PatternDoesNotFit,  // the pattern is larger than the region/model can hold
  SolverFailed,       // a numerical solver did not converge / factorization failed
  GpuError,           // Vulkan error or no suitable device
  Internal,           // a bug: a broken invariant
};

constexpr std::string_view toString(ErrorCode c) {
  switch (c) {
    case ErrorCode::InvalidArgument: return "invalid argument";
    case ErrorCode::ParseError: return "parse error";
    case ErrorCode::IoError: return "i/o error";
    case ErrorCode::PixelOnBackground: return "pixel on background";
    case ErrorCode::NotADisk: return "region is not a disk";
    case ErrorCode::PatternDoesNotFit: return "pattern does not fit";
    case ErrorCode::SolverFailed: return "solver failed";
    case ErrorCode::GpuError: return "gpu error";
    case ErrorCode::Internal: return "internal error";
  }
  return "unknown error";
}

class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message)
      : std::runtime_error(message), code_(code) {}
  [[nodiscard]] ErrorCode code() const { return code_; }
  /// True for errors caused by the user's input (exit code 2), false for bugs.
  [[nodiscard]] bool isUserError() const { return code_ != ErrorCode::Internal; }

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
