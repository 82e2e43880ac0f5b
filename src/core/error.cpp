#include "core/error.h"

#include <sstream>

namespace jz {

std::string PlacementRef::name() const {
  std::string s = "placement " + std::to_string(index);
  if (partner) s += " (mirror partner)";
  if (!pattern.empty()) s += " (" + pattern + ")";
  return s;
}

std::string ErrorContext::keyPath() const {
  if (!placement) return key;
  const std::string p = "placements[" + std::to_string(placement->index) + "]";
  if (key.empty()) return p;
  return p + (key.front() == '[' ? "" : ".") + key;
}

Error::Error(ErrorCode code, const std::string& message, ErrorContext context)
    : std::runtime_error(message), code_(code), message_(message), context_(std::move(context)) {
  compose();
}

namespace {

// " (the hole of placement 0 (eye1), placement 2 (nose))", or nothing.
std::string blockersText(const ErrorContext& c) {
  if (c.blockers.empty()) return {};
  std::string s = " (" + c.blockersHow;
  for (std::size_t i = 0; i < c.blockers.size(); ++i) s += (i == 0 ? "" : ", ") + c.blockers[i].name();
  return s + ")";
}

}  // namespace

std::string Error::reason() const {
  const std::string key = context_.key.empty() ? "" : context_.key + ": ";
  return key + message_ + blockersText(context_);
}

void Error::compose() {
  std::ostringstream os;
  if (!context_.origin.empty()) {
    os << context_.origin;
    if (context_.line) os << ':' << *context_.line;
    os << ": ";
  }
  if (context_.frame) os << "frame " << *context_.frame << " (t = " << context_.time << " s): ";
  // A key below a placement names it by its path, as the scene file does; without a key,
  // the placement by its name.
  if (context_.key.empty() && context_.placement)
    os << context_.placement->name() << ": ";
  else if (!context_.key.empty())
    os << context_.keyPath() << (context_.placement && context_.placement->partner ? " (mirror partner)" : "")
       << ": ";
  os << message_ << blockersText(context_);
  what_ = os.str();
}

Error& Error::inFile(const std::string& origin) {
  if (context_.origin.empty()) context_.origin = origin;
  compose();
  return *this;
}

Error& Error::atLine(std::size_t line) {
  context_.line = line;
  compose();
  return *this;
}

Error& Error::atPlacement(PlacementRef placement) {
  context_.placement = std::move(placement);
  compose();
  return *this;
}

Error& Error::atKey(const std::string& key) {
  context_.key = key;
  compose();
  return *this;
}

Error& Error::under(const std::string& prefix) {
  if (context_.key.empty()) context_.key = prefix;
  else if (!prefix.empty()) context_.key = prefix + (context_.key.front() == '[' ? "" : ".") + context_.key;
  compose();
  return *this;
}

Error& Error::atFrame(std::size_t frame, double time) {
  context_.frame = frame;
  context_.time = time;
  compose();
  return *this;
}

Error& Error::blockedBy(std::string how, std::vector<PlacementRef> blockers) {
  context_.blockersHow = std::move(how);
  context_.blockers = std::move(blockers);
  compose();
  return *this;
}

Error& Error::mapPlacements(const std::function<PlacementRef(const PlacementRef&)>& map) {
  if (context_.placement) context_.placement = map(*context_.placement);
  for (PlacementRef& b : context_.blockers) b = map(b);
  compose();
  return *this;
}

void assertionFailed(const char* expr, const char* file, int line, const std::string& msg) {
  std::ostringstream os;
  os << "assertion failed: " << expr << " at " << file << ":" << line;
  if (!msg.empty()) os << ": " << msg;
  throw Error(ErrorCode::Internal, os.str());
}

}  // namespace jz
