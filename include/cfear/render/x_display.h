#pragma once
// Debian's VTK 9.1 renders only through X (no OSMesa, no EGL) and crashes without a display.
// EnsureXDisplay makes one available: the existing DISPLAY if it answers, else a private Xvfb
// started for the lifetime of the object. Without either it throws cfear::Error with one
// line saying what to install, before VTK is touched.
#include <sys/types.h>

#include <string>

namespace cfear::render {

class EnsureXDisplay {
 public:
  EnsureXDisplay();
  ~EnsureXDisplay();
  EnsureXDisplay(const EnsureXDisplay&) = delete;
  EnsureXDisplay& operator=(const EnsureXDisplay&) = delete;
  const std::string& display() const { return display_; }
  bool startedXvfb() const { return xvfb_pid_ > 0; }

 private:
  std::string display_;
  pid_t xvfb_pid_ = -1;
};

}  // namespace cfear::render
