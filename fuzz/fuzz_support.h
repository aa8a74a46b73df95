#pragma once
// What every harness shares: most readers of cfear::core take a path, so the input is written
// to a scratch file first, in one folder per process (mkdtemp under $TMPDIR, else /tmp; several
// fuzzers may run at once) made on first use. libFuzzer ends with _Exit, so no exit handler
// could remove it: tools/fuzz.sh points TMPDIR to a folder of its own and removes that. A harness
// that finds a real problem (a round trip that does not hold) calls fail(), which prints and
// aborts: libFuzzer then keeps the input as a crash.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace cfear::fuzz {

[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

inline const std::string& scratchDir() {
  static const std::string dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::string templ = std::string(tmp && *tmp ? tmp : "/tmp") + "/cfear_fuzz_XXXXXX";
    if (!mkdtemp(templ.data())) fail("cannot create a scratch folder from " + templ);
    return templ;
  }();
  return dir;
}

// A path in the scratch folder.
inline std::string scratchPath(const std::string& name) { return scratchDir() + "/" + name; }

// Writes the bytes to <scratch folder>/<name> and returns the path. Failing to write is the
// harness' problem, not the reader's, so it aborts rather than report a wrong "rejected".
inline std::string writeInputFile(const std::uint8_t* data, std::size_t size,
                                  const std::string& name) {
  const std::string path = scratchPath(name);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) fail("cannot create " + path);
  const bool ok = (size == 0 || std::fwrite(data, 1, size, f) == size);
  if (std::fclose(f) != 0 || !ok) fail("cannot write " + path);
  return path;
}

}  // namespace cfear::fuzz
