#include "datasets/png_file.h"

#include <zlib.h>

#include <cstring>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "cfear/error.h"

namespace cfear::detail {

namespace {
std::uint32_t bigEndian32(const unsigned char* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
         p[3];
}
}  // namespace

cv::Mat readPngChecked(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw Error(path, "radar scan file not found or not readable");
  std::vector<unsigned char> bytes(static_cast<std::size_t>(in.tellg()));
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size())))
    throw Error(path, "read error");
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kSignature, 8) != 0)
    throw Error(path, "not a readable PNG image (no PNG signature)");
  std::size_t pos = 8;
  bool ended = false;
  while (!ended) {
    if (pos + 12 > bytes.size())
      throw Error(path, "not a readable PNG image (truncated: no end marker)");
    const std::uint32_t length = bigEndian32(&bytes[pos]);
    if (length > bytes.size() - pos - 12)
      throw Error(path, "not a readable PNG image (truncated inside a chunk)");
    const unsigned char* type = &bytes[pos + 4];
    const std::uint32_t stored_crc = bigEndian32(&bytes[pos + 8 + length]);
    const auto crc = static_cast<std::uint32_t>(crc32(0L, type, length + 4));
    if (crc != stored_crc)
      throw Error(path, "not a readable PNG image (corrupt: CRC mismatch in chunk " +
                            std::string(reinterpret_cast<const char*>(type), 4) + ")");
    ended = std::memcmp(type, "IEND", 4) == 0;
    pos += 12 + length;
  }
  cv::Mat image = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  if (image.empty()) throw Error(path, "not a readable PNG image (decoding failed)");
  return image;
}

}  // namespace cfear::detail
