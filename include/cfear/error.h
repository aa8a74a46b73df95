#pragma once
// One exception type for every bad-input condition, so tools can print a single line
// "<file>: <problem>" and exit non-zero without knowing which reader failed.
#include <stdexcept>
#include <string>

namespace cfear {

class Error : public std::runtime_error {
 public:
  // `where` is the file or folder at fault (may be empty), `what` the problem. Control
  // characters in either (a newline or NUL from a file or a path) are shown as \n, \0 or
  // \xNN: the message stays one line, and a NUL cannot cut it short.
  Error(const std::string& where, const std::string& what)
      : std::runtime_error(oneLine(where.empty() ? what : where + ": " + what)), where_(where) {}
  const std::string& where() const { return where_; }

  static std::string oneLine(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (const char ch : text) {
      const auto c = static_cast<unsigned char>(ch);
      if (c >= 0x20 && c != 0x7f) {
        out += ch;
      } else if (c == '\n') {
        out += "\\n";
      } else if (c == '\t') {
        out += "\\t";
      } else if (c == 0) {
        out += "\\0";
      } else {
        const char digits[] = "0123456789abcdef";
        out += std::string("\\x") + digits[c >> 4] + digits[c & 15];
      }
    }
    return out;
  }

 private:
  std::string where_;
};

}  // namespace cfear
