#include "cli/commands.h"

namespace jz::cli {
namespace {
bool gPartial = false;
}

void setPartialResult() { gPartial = true; }
bool partialResult() { return gPartial; }

}  // namespace jz::cli
