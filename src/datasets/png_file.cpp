#include "datasets/png_file.h"

#include <libdeflate.h>
#include <zlib.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>

#include "cfear/error.h"
#include "cfear/io/input_file.h"

namespace cfear::detail {

namespace {

std::uint32_t bigEndian32(const std::uint8_t* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
         p[3];
}

[[noreturn]] void fail(const std::string& where, const std::string& problem) {
  throw Error(where, "not a readable PNG image (" + problem + ")");
}

struct Chunks {
  PngHeader header;
  std::vector<std::pair<const std::uint8_t*, std::uint32_t>> image_data;  // the IDAT chunks
};

// Walks the chunk list: lengths inside the file, CRCs right, IHDR first, IEND last.
Chunks readChunks(const std::vector<std::uint8_t>& bytes, const std::string& where) {
  static const std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kSignature, 8) != 0)
    throw Error(where, "not a readable PNG image (no PNG signature)");
  Chunks chunks;
  std::size_t pos = 8;
  for (bool ended = false; !ended;) {
    if (pos + 12 > bytes.size()) fail(where, "truncated: no end marker");
    const std::uint32_t length = bigEndian32(&bytes[pos]);
    if (length > bytes.size() - pos - 12) fail(where, "truncated inside a chunk");
    const std::uint8_t* type = &bytes[pos + 4];
    const std::uint8_t* data = type + 4;
    const std::uint32_t stored_crc = bigEndian32(data + length);
    if (static_cast<std::uint32_t>(crc32(0L, type, length + 4)) != stored_crc)
      fail(where,
           "corrupt: CRC mismatch in chunk " + std::string(reinterpret_cast<const char*>(type), 4));
    const bool first = pos == 8;
    if (first != (std::memcmp(type, "IHDR", 4) == 0)) fail(where, "the first chunk is not IHDR");
    if (first) {
      if (length != 13) fail(where, "IHDR chunk of " + std::to_string(length) + " bytes");
      chunks.header.width = bigEndian32(data);
      chunks.header.height = bigEndian32(data + 4);
      chunks.header.bit_depth = data[8];
      chunks.header.color_type = data[9];
      chunks.header.interlace = data[12];
    } else if (std::memcmp(type, "IDAT", 4) == 0) {
      chunks.image_data.emplace_back(data, length);
    }
    ended = std::memcmp(type, "IEND", 4) == 0;
    pos += 12 + length;
  }
  return chunks;
}

// Inflates the concatenated IDAT stream into exactly `out.size()` bytes. libdeflate, not zlib:
// it inflates a whole buffer at once into a buffer of known size, about twice as fast on the
// scans (docs/performance.md, "Speed"); scans store their image in one IDAT chunk, others are
// joined.
void inflateImageData(const Chunks& chunks, std::vector<std::uint8_t>& out,
                      const std::string& where) {
  std::vector<std::uint8_t> joined;
  const std::uint8_t* in = chunks.image_data.empty() ? nullptr : chunks.image_data[0].first;
  std::size_t in_size = chunks.image_data.empty() ? 0 : chunks.image_data[0].second;
  if (chunks.image_data.size() > 1) {
    for (const auto& [data, length] : chunks.image_data)
      joined.insert(joined.end(), data, data + length);
    in = joined.data();
    in_size = joined.size();
  }
  const std::unique_ptr<libdeflate_decompressor, void (*)(libdeflate_decompressor*)> inflater(
      libdeflate_alloc_decompressor(), libdeflate_free_decompressor);
  if (!inflater) throw Error(where, "cannot start the PNG decoder");
  std::size_t produced = 0;
  const libdeflate_result result =
      libdeflate_zlib_decompress(inflater.get(), in, in_size, out.data(), out.size(), &produced);
  if (result == LIBDEFLATE_INSUFFICIENT_SPACE)
    fail(where, "more image data than the header's size");
  if (result != LIBDEFLATE_SUCCESS) fail(where, "corrupt image data");
  if (produced < out.size())
    fail(where, "image data too short: " + std::to_string(produced) + " of " +
                    std::to_string(out.size()) + " bytes");
}

std::uint8_t paeth(int left, int up, int up_left) {
  const int p = left + up - up_left;
  const int pa = std::abs(p - left), pb = std::abs(p - up), pc = std::abs(p - up_left);
  if (pa <= pb && pa <= pc) return static_cast<std::uint8_t>(left);
  return static_cast<std::uint8_t>(pb <= pc ? up : up_left);
}

// Undoes the per-row filters (one byte per pixel, so the "left" byte is the previous one).
void unfilterRows(const std::vector<std::uint8_t>& filtered, GrayImage& image,
                  const std::string& where) {
  const std::size_t w = static_cast<std::size_t>(image.width);
  const std::vector<std::uint8_t> zeros(w, 0);
  for (int r = 0; r < image.height; ++r) {
    const std::uint8_t* in = filtered.data() + r * (w + 1);
    std::uint8_t* out = image.pixels.data() + r * w;
    const std::uint8_t* up = r > 0 ? out - w : zeros.data();
    const int filter = in[0];
    ++in;
    switch (filter) {
      case 0:
        std::memcpy(out, in, w);
        break;
      case 1:
        for (std::size_t x = 0; x < w; ++x) out[x] = in[x] + (x ? out[x - 1] : 0);
        break;
      case 2:
        for (std::size_t x = 0; x < w; ++x) out[x] = in[x] + up[x];
        break;
      case 3:
        for (std::size_t x = 0; x < w; ++x) out[x] = in[x] + ((x ? out[x - 1] : 0) + up[x]) / 2;
        break;
      case 4:
        for (std::size_t x = 0; x < w; ++x)
          out[x] = in[x] + paeth(x ? out[x - 1] : 0, up[x], x ? up[x - 1] : 0);
        break;
      default:
        fail(where, "row " + std::to_string(r) + " has filter type " + std::to_string(filter));
    }
  }
}

}  // namespace

GrayImage decodeGrayPng(const std::vector<std::uint8_t>& bytes, const std::string& where,
                        const std::function<void(const PngHeader&)>& check_shape) {
  const Chunks chunks = readChunks(bytes, where);
  const PngHeader& h = chunks.header;
  if (h.bit_depth != 8 || h.color_type != 0)
    throw Error(where, "expected an 8-bit greyscale PNG, found bit depth " +
                           std::to_string(h.bit_depth) + ", colour type " +
                           std::to_string(h.color_type));
  if (h.interlace != 0) throw Error(where, "interlaced PNGs are not radar scans");
  if (h.width == 0 || h.height == 0) fail(where, "image of zero size");
  check_shape(h);  // before any allocation that the header's size decides
  GrayImage image;
  image.width = static_cast<int>(h.width);
  image.height = static_cast<int>(h.height);
  std::vector<std::uint8_t> filtered(static_cast<std::size_t>(h.height) * (h.width + 1));
  inflateImageData(chunks, filtered, where);
  image.pixels.resize(static_cast<std::size_t>(h.height) * h.width);
  unfilterRows(filtered, image, where);
  return image;
}

GrayImage readGrayPng(const std::string& path,
                      const std::function<void(const PngHeader&)>& check_shape) {
  checkInputFile(path, "radar scan file", kMaxScanFileBytes);
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw Error(path, "radar scan file not found or not readable");
  const std::streamoff size = in.tellg();
  if (size < 0) throw Error(path, "read error");
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size())))
    throw Error(path, "read error");
  return decodeGrayPng(bytes, path, check_shape);
}

}  // namespace cfear::detail
