#include "render/png.h"

#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace liftplan {
namespace {

// Level 1 with the Sub filter: a 1280x720 snapshot in a few milliseconds, within about 10 % of
// the size that level 6 gives (tests/benchmarks/report_benchmark.cpp).
constexpr int kDeflateLevel = 1;
constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

void PutU32(std::vector<unsigned char>& out, uint32_t v) {
  out.push_back(static_cast<unsigned char>(v >> 24));
  out.push_back(static_cast<unsigned char>(v >> 16));
  out.push_back(static_cast<unsigned char>(v >> 8));
  out.push_back(static_cast<unsigned char>(v));
}

uint32_t GetU32(const unsigned char* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | uint32_t{p[3]};
}

// A chunk: length, type, data, CRC of type and data.
void PutChunk(std::vector<unsigned char>& out, const char type[4], const unsigned char* data,
              size_t size) {
  PutU32(out, static_cast<uint32_t>(size));
  const size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  if (size > 0) out.insert(out.end(), data, data + size);
  const uLong crc = crc32(0L, out.data() + start, static_cast<uInt>(size + 4));
  PutU32(out, static_cast<uint32_t>(crc));
}

int Paeth(int a, int b, int c) {
  const int p = a + b - c;
  const int pa = std::abs(p - a);
  const int pb = std::abs(p - b);
  const int pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return a;
  return pb <= pc ? b : c;
}

}  // namespace

std::vector<unsigned char> EncodePng(const Image& image) {
  const size_t w = image.width > 0 ? static_cast<size_t>(image.width) : 0;
  const size_t h = image.height > 0 ? static_cast<size_t>(image.height) : 0;
  if (w == 0 || h == 0 || image.rgb.size() != 3 * w * h) return {};
  const size_t stride = 3 * w;

  // Filtered rows: a filter byte (1, Sub) and each byte less the one a pixel to its left.
  std::vector<unsigned char> raw((stride + 1) * h);
  for (size_t y = 0; y < h; ++y) {
    const unsigned char* src = image.rgb.data() + y * stride;
    unsigned char* dst = raw.data() + y * (stride + 1);
    dst[0] = 1;
    for (size_t i = 0; i < 3 && i < stride; ++i) dst[1 + i] = src[i];
    for (size_t i = 3; i < stride; ++i)
      dst[1 + i] = static_cast<unsigned char>(src[i] - src[i - 3]);
  }

  uLongf packed_size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<unsigned char> packed(packed_size);
  if (compress2(packed.data(), &packed_size, raw.data(), static_cast<uLong>(raw.size()),
                kDeflateLevel) != Z_OK) {
    return {};
  }

  std::vector<unsigned char> out(kSignature, kSignature + 8);
  out.reserve(packed_size + 64);
  unsigned char ihdr[13];
  for (int i = 0; i < 4; ++i) {
    ihdr[i] = static_cast<unsigned char>(w >> (24 - 8 * i));
    ihdr[4 + i] = static_cast<unsigned char>(h >> (24 - 8 * i));
  }
  ihdr[8] = 8;   // bit depth
  ihdr[9] = 2;   // colour type: RGB
  ihdr[10] = 0;  // deflate
  ihdr[11] = 0;  // adaptive filtering
  ihdr[12] = 0;  // not interlaced
  PutChunk(out, "IHDR", ihdr, sizeof ihdr);
  PutChunk(out, "IDAT", packed.data(), packed_size);
  PutChunk(out, "IEND", nullptr, 0);
  return out;
}

bool DecodePng(const std::vector<unsigned char>& png, Image& image) {
  if (png.size() < 8 + 25 || std::memcmp(png.data(), kSignature, 8) != 0) return false;
  size_t at = 8;
  uint32_t w = 0, h = 0;
  std::vector<unsigned char> packed;
  bool header = false, end = false;
  while (at + 12 <= png.size() && !end) {
    const uint32_t size = GetU32(&png[at]);
    if (size > png.size() - at - 12) return false;
    const unsigned char* type = &png[at + 4];
    const unsigned char* data = &png[at + 8];
    const uLong crc = crc32(0L, type, size + 4);
    if (GetU32(data + size) != static_cast<uint32_t>(crc)) return false;
    if (std::memcmp(type, "IHDR", 4) == 0) {
      if (size != 13 || data[8] != 8 || data[9] != 2 || data[10] != 0 || data[11] != 0 ||
          data[12] != 0) {
        return false;
      }
      w = GetU32(data);
      h = GetU32(data + 4);
      header = true;
    } else if (std::memcmp(type, "IDAT", 4) == 0) {
      packed.insert(packed.end(), data, data + size);
    } else if (std::memcmp(type, "IEND", 4) == 0) {
      end = true;
    }
    at += 12 + size;
  }
  if (!header || !end || w == 0 || h == 0 || w > 1u << 14 || h > 1u << 14) return false;
  const size_t stride = 3 * static_cast<size_t>(w);
  std::vector<unsigned char> raw((stride + 1) * h);
  uLongf raw_size = static_cast<uLongf>(raw.size());
  if (uncompress(raw.data(), &raw_size, packed.data(), static_cast<uLong>(packed.size())) != Z_OK ||
      raw_size != raw.size()) {
    return false;
  }
  image.width = static_cast<int>(w);
  image.height = static_cast<int>(h);
  image.rgb.assign(stride * h, 0);
  for (size_t y = 0; y < h; ++y) {
    const unsigned char* src = raw.data() + y * (stride + 1);
    unsigned char* dst = image.rgb.data() + y * stride;
    const unsigned char* up = y > 0 ? dst - stride : nullptr;
    const int filter = src[0];
    for (size_t i = 0; i < stride; ++i) {
      const int a = i >= 3 ? dst[i - 3] : 0;
      const int b = up != nullptr ? up[i] : 0;
      const int c = (up != nullptr && i >= 3) ? up[i - 3] : 0;
      int v = src[1 + i];
      switch (filter) {
        case 0:
          break;
        case 1:
          v += a;
          break;
        case 2:
          v += b;
          break;
        case 3:
          v += (a + b) / 2;
          break;
        case 4:
          v += Paeth(a, b, c);
          break;
        default:
          return false;
      }
      dst[i] = static_cast<unsigned char>(v);
    }
  }
  return true;
}

bool WritePng(const std::string& path, const Image& image, std::string& error) {
  const std::vector<unsigned char> bytes = EncodePng(image);
  if (bytes.empty()) {
    error = "cannot encode the PNG for '" + path + "'";
    return false;
  }
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) {
    error = "cannot write '" + path + "': " + std::strerror(errno);
    return false;
  }
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) {
    error = "cannot write '" + path + "': " + std::strerror(errno);
    return false;
  }
  return true;
}

}  // namespace liftplan
