#include "cfear/render/x_display.h"

#include <X11/Xlib.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "cfear/error.h"

namespace cfear::render {

namespace {

bool displayAnswers(const char* name) {
  if (!name || !*name) return false;
  Display* d = XOpenDisplay(name);
  if (!d) return false;
  XCloseDisplay(d);
  return true;
}

std::string findXvfb() {
  for (const char* p : {"/usr/bin/Xvfb", "/usr/local/bin/Xvfb"})
    if (::access(p, X_OK) == 0) return p;
  return "";
}

}  // namespace

EnsureXDisplay::EnsureXDisplay() {
  const char* current = std::getenv("DISPLAY");
  if (displayAnswers(current)) {
    display_ = current;
    return;
  }
  const std::string xvfb = findXvfb();
  if (xvfb.empty())
    throw Error("",
                "no X display for VTK's offscreen rendering and no Xvfb: install it (apt-get "
                "install xvfb) or set DISPLAY");
  // A display number unlikely to be taken: derived from the pid, skipping used ones.
  for (int attempt = 0; attempt < 20; ++attempt) {
    const int number = 100 + (::getpid() + attempt * 7) % 800;
    const std::string lock = "/tmp/.X" + std::to_string(number) + "-lock";
    if (::access(lock.c_str(), F_OK) == 0) continue;
    const std::string name = ":" + std::to_string(number);
    const pid_t pid = ::fork();
    if (pid == 0) {
      const int null = ::open("/dev/null", O_RDWR);
      ::dup2(null, 1);
      ::dup2(null, 2);
      ::execl(xvfb.c_str(), "Xvfb", name.c_str(), "-screen", "0", "1920x1080x24", "-nolisten",
              "tcp", "-noreset", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    if (pid < 0) break;
    for (int wait = 0; wait < 100; ++wait) {  // up to 5 s for the server to answer
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      int status = 0;
      if (::waitpid(pid, &status, WNOHANG) == pid) break;  // it died (display taken?)
      if (displayAnswers(name.c_str())) {
        xvfb_pid_ = pid;
        display_ = name;
        ::setenv("DISPLAY", name.c_str(), 1);
        return;
      }
    }
    ::kill(pid, SIGTERM);
    ::waitpid(pid, nullptr, 0);
  }
  throw Error("", "could not start Xvfb for offscreen rendering");
}

EnsureXDisplay::~EnsureXDisplay() {
  if (xvfb_pid_ > 0) {
    ::kill(xvfb_pid_, SIGTERM);
    ::waitpid(xvfb_pid_, nullptr, 0);
  }
}

}  // namespace cfear::render
