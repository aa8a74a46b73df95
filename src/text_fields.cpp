#include "text_fields.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "cfear/error.h"
#include "cfear/timestamp.h"

namespace cfear::detail {

std::vector<std::string> splitFields(const std::string& line, char delimiter) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = line.find(delimiter, start);
    std::string field =
        line.substr(start, end == std::string::npos ? std::string::npos : end - start);
    const auto first = field.find_first_not_of(" \t");
    const auto last = field.find_last_not_of(" \t\r");
    fields.push_back(first == std::string::npos ? "" : field.substr(first, last - first + 1));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return fields;
}

bool parseInt64(const std::string& token, std::int64_t& value) {
  if (token.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(token.c_str(), &end, 10);
  // The whole token: a NUL inside it ends strtoll's reading there, and "1\0x" is not 1.
  if (end != token.c_str() + token.size() || errno == ERANGE) return false;
  value = v;
  return true;
}

bool parseTimestamp_us(const std::string& token, std::int64_t& value) {
  std::int64_t v = 0;
  if (!parseInt64(token, v) || !isPlausibleTimestamp_us(v)) return false;
  value = v;
  return true;
}

bool parseTimestamp_ns(const std::string& token, std::int64_t& value) {
  std::int64_t v = 0;
  if (!parseInt64(token, v) || !isPlausibleTimestamp_ns(v)) return false;
  value = v;
  return true;
}

bool parseFiniteDouble(const std::string& token, double& value) {
  if (token.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(token.c_str(), &end);
  // Overflow gives +-HUGE_VAL, refused as not finite; underflow (ERANGE with a subnormal or
  // zero) is a finite value like any other, and what the writers print for it must read back.
  if (end != token.c_str() + token.size() || !std::isfinite(v)) return false;
  value = v;
  return true;
}

void failAt(const std::string& path, std::size_t line_index, const std::string& what) {
  throw Error(path + ":" + std::to_string(line_index + 1), what);
}

}  // namespace cfear::detail
