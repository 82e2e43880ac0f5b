#include "core/error.h"

#include <sstream>

namespace jz {

void assertionFailed(const char* expr, const char* file, int line, const std::string& msg) {
  std::ostringstream os;
  os << "assertion failed: " << expr << " at " << file << ":" << line;
  if (!msg.empty()) os << ": " << msg;
  throw Error(ErrorCode::Internal, os.str());
}

}  // namespace jz
