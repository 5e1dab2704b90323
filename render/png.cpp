#include "render/png.h"

#include <stb/stb_image_write.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace liftplan {
namespace {

void Append(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<unsigned char>*>(context);
  const auto* bytes = static_cast<const unsigned char*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

std::vector<unsigned char> EncodePng(const Image& image) {
  std::vector<unsigned char> out;
  // Both settings are global in stb, so they are set on every call: our images are top-down,
  // and level 4 writes a 1280x720 snapshot about twice as fast as the default 8 for a few
  // percent more bytes.
  stbi_flip_vertically_on_write(0);
  stbi_write_png_compression_level = 4;
  stbi_write_png_to_func(&Append, &out, image.width, image.height, 3, image.rgb.data(),
                         3 * image.width);
  return out;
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
