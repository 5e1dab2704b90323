// An RGB image in memory, rows top-down, and its PNG encoding through zlib (Debian's zlib1g):
// 8-bit RGB, every row with the Sub filter, deflated at a fast level. The same image gives the
// same bytes.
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

// The PNG bytes of `image`; empty for an image without pixels or whose buffer does not hold
// width x height x 3 bytes.
std::vector<unsigned char> EncodePng(const Image& image);

// The pixels of a PNG that EncodePng wrote (8-bit RGB, not interlaced, any filter); false for
// anything else. For tests and comparisons.
bool DecodePng(const std::vector<unsigned char>& png, Image& image);

}  // namespace liftplan
