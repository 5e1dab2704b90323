// Text for images: a TrueType font (DejaVu Sans from Debian's fonts-dejavu-core) rasterised by
// stb_truetype into a one-channel atlas, and the layout of strings into textured quads in pixel
// coordinates (x right, y down from the top-left of the image).
#pragma once

#include <string>
#include <vector>

namespace liftplan {

inline constexpr const char* kDefaultFontFile = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
inline constexpr const char* kDefaultBoldFontFile =
    "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

// One glyph quad: screen rectangle (pixels) and atlas texture coordinates (0..1).
struct GlyphQuad {
  float x0, y0, x1, y1;
  float s0, t0, s1, t1;
};

class FontAtlas {
 public:
  // Rasterises Latin-1 (code points 32..255) of the font file at `pixel_height` (the em height).
  // On failure returns false and says why.
  bool Load(const std::string& ttf_path, float pixel_height, std::string& error);

  // Quads of a UTF-8 string with its baseline starting at (x, y); returns the advance width.
  // Code points outside Latin-1 are drawn as '?'.
  float Layout(const std::string& utf8, float x, float y, std::vector<GlyphQuad>& quads) const;
  float Width(const std::string& utf8) const;

  float pixel_height() const { return pixel_height_; }
  float ascent() const { return ascent_; }    // pixels above the baseline
  float descent() const { return descent_; }  // pixels below the baseline (positive)
  int atlas_size() const { return atlas_size_; }
  const std::vector<unsigned char>& atlas() const { return atlas_; }  // atlas_size^2 bytes

 private:
  struct Glyph {
    float x0, y0, x1, y1;  // offsets from the pen position, pixels
    float s0, t0, s1, t1;
    float advance;
  };
  std::vector<Glyph> glyphs_;  // code points 32..255
  std::vector<unsigned char> atlas_;
  int atlas_size_ = 0;
  float pixel_height_ = 0.0f;
  float ascent_ = 0.0f;
  float descent_ = 0.0f;
};

}  // namespace liftplan
