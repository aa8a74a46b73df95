#pragma once
// Strict parsing of delimited text records (CSV rows, timestamp lists). Every failure is
// reported with the file and line, never silently skipped.
#include <cstdint>
#include <string>
#include <vector>

namespace cfear::detail {

std::vector<std::string> splitFields(const std::string& line, char delimiter);
// Whole-token conversions; false if the token is not entirely a (finite) number.
bool parseInt64(const std::string& token, std::int64_t& value);
bool parseFiniteDouble(const std::string& token, double& value);
// An integer timestamp within the plausible range of cfear/timestamp.h (in us, or in ns
// for MulRan's nanosecond stamps); false otherwise.
bool parseTimestamp_us(const std::string& token, std::int64_t& value);
bool parseTimestamp_ns(const std::string& token, std::int64_t& value);

// Throws cfear::Error("<path>:<line>", ...) with a uniform message.
[[noreturn]] void failAt(const std::string& path, std::size_t line_index, const std::string& what);

}  // namespace cfear::detail
