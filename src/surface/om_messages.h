#pragma once
// OpenMesh reports problems on its omerr stream (to stderr by default). Inside surface/ and
// io/ we capture them: readers put them into our error messages, edits into exceptions,
// and nothing reaches the user's terminal unasked.
//
// omerr is connected once to a router that forwards to the innermost capture (or to stderr
// outside any): OpenMesh's multiplex_streambuf::disconnect never frees what connect
// allocated, so connecting per capture leaked on every mesh read (found by fuzz_mesh_*).
#include <OpenMesh/Core/System/omstream.hh>

#include <iostream>
#include <sstream>
#include <string>

namespace jz::surface {
namespace detail {

struct OmErrRoute : std::streambuf {
  std::ostream* to = &std::cerr;
  int overflow(int c) override {
    if (c != traits_type::eof()) to->put(char(c));
    return c;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    to->write(s, n);
    return n;
  }
};

// Never destroyed: omerr (a static of OpenMesh's) may flush into it during exit.
inline OmErrRoute& omErrRoute() {
  static OmErrRoute* const buf = new OmErrRoute;
  static std::ostream* const os = [] {
    auto* o = new std::ostream(buf);
    ::omerr().disconnect(std::cerr);
    ::omerr().connect(*o);
    return o;
  }();
  (void)os;
  return *buf;
}

}  // namespace detail

class CaptureOmErr {
 public:
  CaptureOmErr() : previous_(detail::omErrRoute().to) { detail::omErrRoute().to = &buffer_; }
  ~CaptureOmErr() {
    ::omerr().flush();
    detail::omErrRoute().to = previous_;
  }
  CaptureOmErr(const CaptureOmErr&) = delete;
  CaptureOmErr& operator=(const CaptureOmErr&) = delete;
  std::string text() {
    ::omerr().flush();
    std::string s = buffer_.str();
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    return s;
  }

 private:
  std::ostream* previous_;
  std::ostringstream buffer_;
};

}  // namespace jz::surface
