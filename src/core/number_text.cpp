#include "core/number_text.h"

#include <cstdio>

namespace jz {

std::string formatNumber(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

}  // namespace jz
