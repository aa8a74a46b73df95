#pragma once
// One exception type for every bad-input condition, so tools can print a single line
// "<file>: <problem>" and exit non-zero without knowing which reader failed.
#include <stdexcept>
#include <string>

namespace cfear {

class Error : public std::runtime_error {
 public:
  // `where` is the file or folder at fault (may be empty), `what` the problem.
  Error(const std::string& where, const std::string& what)
      : std::runtime_error(where.empty() ? what : where + ": " + what), where_(where) {}
  const std::string& where() const { return where_; }

 private:
  std::string where_;
};

}  // namespace cfear
