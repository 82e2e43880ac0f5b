#pragma once
// OpenMesh reports problems on its omerr stream (to stderr by default). Inside surface/ and
// io/ we capture them: readers put them into our error messages, edits into exceptions,
// and nothing reaches the user's terminal unasked.
#include <OpenMesh/Core/System/omstream.hh>

#include <iostream>
#include <sstream>
#include <string>

namespace jz::surface {

class CaptureOmErr {
 public:
  CaptureOmErr() {
    ::omerr().disconnect(std::cerr);
    ::omerr().connect(buffer_);
  }
  ~CaptureOmErr() {
    ::omerr().disconnect(buffer_);
    ::omerr().connect(std::cerr);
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
  std::ostringstream buffer_;
};

}  // namespace jz::surface
