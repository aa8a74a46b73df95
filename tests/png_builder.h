#pragma once
// Builds 8-bit greyscale PNG files byte by byte (zlib for the deflate stream), so that tests
// can make exactly the file they need: a chosen row filter, a header that lies about the
// size, image data cut short or too long. Real encoders never write most of these.
#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace cfear::test {

struct PngSpec {
  std::uint32_t width = 0, height = 0;  // what IHDR claims
  int bit_depth = 8, color_type = 0;
  std::vector<std::uint8_t> pixels;  // row-major, what the rows hold (may be fewer rows)
  int filter = 1;                    // 0..4 for every row, or -1 to cycle through 0..4
  std::size_t extra_bytes = 0;       // filtered bytes appended beyond the last row
  int bad_filter_row = -1;           // a row whose filter byte is 9 (no such filter)
  int idat_chunks = 1;               // the image data split into this many IDAT chunks
};

inline std::uint8_t paethPredictor(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return static_cast<std::uint8_t>(pa <= pb && pa <= pc ? a : pb <= pc ? b : c);
}

// The filtered scanlines (filter byte + row) of `spec.pixels`, spec.width bytes per row.
inline std::vector<std::uint8_t> filteredRows(const PngSpec& spec) {
  const std::size_t w = spec.width, rows = spec.pixels.size() / w;
  std::vector<std::uint8_t> out;
  for (std::size_t r = 0; r < rows; ++r) {
    const int f = spec.filter >= 0 ? spec.filter : static_cast<int>(r % 5);
    out.push_back(static_cast<std::uint8_t>(f));
    const std::uint8_t* row = &spec.pixels[r * w];
    for (std::size_t x = 0; x < w; ++x) {
      const int a = x ? row[x - 1] : 0, b = r ? row[x - w] : 0, c = r && x ? row[x - w - 1] : 0;
      const int predicted = f == 0   ? 0
                            : f == 1 ? a
                            : f == 2 ? b
                            : f == 3 ? (a + b) / 2
                                     : paethPredictor(a, b, c);
      out.push_back(static_cast<std::uint8_t>(row[x] - predicted));
    }
  }
  if (spec.bad_filter_row >= 0) out[static_cast<std::size_t>(spec.bad_filter_row) * (w + 1)] = 9;
  out.insert(out.end(), spec.extra_bytes, 0);
  return out;
}

inline void putChunk(std::vector<std::uint8_t>& png, const char* type,
                     const std::vector<std::uint8_t>& data) {
  const auto put32 = [&](std::uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) png.push_back(static_cast<std::uint8_t>(v >> s));
  };
  put32(static_cast<std::uint32_t>(data.size()));
  std::vector<std::uint8_t> typed(type, type + 4);
  typed.insert(typed.end(), data.begin(), data.end());
  png.insert(png.end(), typed.begin(), typed.end());
  put32(static_cast<std::uint32_t>(crc32(0L, typed.data(), static_cast<uInt>(typed.size()))));
}

inline std::vector<std::uint8_t> buildPng(const PngSpec& spec) {
  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<std::uint8_t> ihdr;
  for (std::uint32_t v : {spec.width, spec.height})
    for (int s = 24; s >= 0; s -= 8) ihdr.push_back(static_cast<std::uint8_t>(v >> s));
  ihdr.insert(ihdr.end(), {static_cast<std::uint8_t>(spec.bit_depth),
                           static_cast<std::uint8_t>(spec.color_type), 0, 0, 0});
  putChunk(png, "IHDR", ihdr);
  const std::vector<std::uint8_t> raw = filteredRows(spec);
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<std::uint8_t> deflated(size);
  compress(deflated.data(), &size, raw.data(), static_cast<uLong>(raw.size()));
  deflated.resize(size);
  const std::size_t part = deflated.size() / static_cast<std::size_t>(spec.idat_chunks) + 1;
  for (std::size_t at = 0; at < deflated.size(); at += part)
    putChunk(png, "IDAT",
             std::vector<std::uint8_t>(deflated.begin() + static_cast<std::ptrdiff_t>(at),
                                       deflated.begin() + static_cast<std::ptrdiff_t>(std::min(
                                                              at + part, deflated.size()))));
  putChunk(png, "IEND", {});
  return png;
}

inline void writePng(const std::string& path, const PngSpec& spec) {
  const auto bytes = buildPng(spec);
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
}

// Pixels of a Navtech scan row by row: 8-byte azimuth stamp, 2-byte encoder count, valid
// flag, then the range bins.
inline std::vector<std::uint8_t> navtechPixels(int azimuths, int bins, std::int64_t first_us,
                                               std::int64_t step_us) {
  const int w = bins + 11;
  std::vector<std::uint8_t> px(static_cast<std::size_t>(azimuths) * w);
  for (int a = 0; a < azimuths; ++a) {
    std::uint8_t* row = &px[static_cast<std::size_t>(a) * w];
    auto t = static_cast<std::uint64_t>(first_us) + static_cast<std::uint64_t>(step_us) * a;
    for (int i = 0; i < 8; ++i, t >>= 8) row[i] = static_cast<std::uint8_t>(t & 0xff);
    const int encoder = a * 5600 / azimuths;
    row[8] = static_cast<std::uint8_t>(encoder & 0xff);
    row[9] = static_cast<std::uint8_t>(encoder >> 8);
    row[10] = 255;
    for (int b = 0; b < bins; ++b) row[11 + b] = static_cast<std::uint8_t>((a * 7 + b * 13) % 251);
  }
  return px;
}

}  // namespace cfear::test
