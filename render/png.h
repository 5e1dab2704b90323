// An RGB image in memory, rows top-down, and PNG output through Debian's libstb (which holds the
// stb_image_write implementation; this project never defines STB_IMAGE_WRITE_IMPLEMENTATION).
#pragma once

#include <string>
#include <vector>

namespace liftplan {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> rgb;  // 3 bytes per pixel, rows from the top

  const unsigned char* At(int x, int y) const {
    return &rgb[3 * (static_cast<size_t>(y) * width + x)];
  }
};

// Writes `image` as a PNG file. On failure returns false and says why.
bool WritePng(const std::string& path, const Image& image, std::string& error);

// The PNG bytes of `image` (for comparisons in memory).
std::vector<unsigned char> EncodePng(const Image& image);

}  // namespace liftplan
