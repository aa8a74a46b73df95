#pragma once
// Reads the 8-bit greyscale PNGs that radar datasets store scans in, with every check made
// before the pixels are inflated: the signature, every chunk's length and CRC, the IEND
// marker, and the image header (bit depth, colour type, interlacing, and the shape the
// caller accepts). A 1 MB file claiming 3779 x 250000 pixels is refused in microseconds
// instead of inflating 1 GB; a damaged file is one cfear::Error naming it. The decoder is
// our own (zlib + the five PNG row filters, RFC 2083 section 6): libpng reports damage
// through its own stderr lines, which the one-line error contract does not allow.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace cfear::detail {

struct PngHeader {
  std::uint32_t width = 0, height = 0;
  int bit_depth = 0, color_type = 0, interlace = 0;
};

struct GrayImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // row-major, width bytes per row
  const std::uint8_t* row(int r) const {
    return pixels.data() + static_cast<std::size_t>(r) * width;
  }
};

// `check_shape` sees the header of an 8-bit greyscale, non-interlaced image before any
// pixel is inflated and throws cfear::Error (naming `path`) for a shape it does not accept.
GrayImage readGrayPng(const std::string& path,
                      const std::function<void(const PngHeader&)>& check_shape);

// Decodes PNG bytes already in memory (`where` names them in errors).
GrayImage decodeGrayPng(const std::vector<std::uint8_t>& bytes, const std::string& where,
                        const std::function<void(const PngHeader&)>& check_shape);

}  // namespace cfear::detail
