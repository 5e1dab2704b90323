#include "render/text.h"

#include <stb/stb_truetype.h>

#include <cstdio>
#include <fstream>
#include <iterator>

namespace liftplan {
namespace {

constexpr int kFirst = 32;
constexpr int kCount = 224;  // 32..255

// Decodes one UTF-8 code point at s[i] and advances i; malformed bytes give '?'.
int NextCodePoint(const std::string& s, size_t& i) {
  const unsigned char c = static_cast<unsigned char>(s[i++]);
  if (c < 0x80) return c;
  int extra = 0;
  int cp = 0;
  if ((c & 0xE0) == 0xC0) {
    extra = 1;
    cp = c & 0x1F;
  } else if ((c & 0xF0) == 0xE0) {
    extra = 2;
    cp = c & 0x0F;
  } else if ((c & 0xF8) == 0xF0) {
    extra = 3;
    cp = c & 0x07;
  } else {
    return '?';
  }
  for (int k = 0; k < extra; ++k) {
    if (i >= s.size() || (static_cast<unsigned char>(s[i]) & 0xC0) != 0x80) return '?';
    cp = (cp << 6) | (static_cast<unsigned char>(s[i++]) & 0x3F);
  }
  return cp;
}

}  // namespace

bool FontAtlas::Load(const std::string& ttf_path, float pixel_height, std::string& error) {
  std::ifstream in(ttf_path, std::ios::binary);
  if (!in) {
    error = "cannot read the font '" + ttf_path + "' (Debian package fonts-dejavu-core)";
    return false;
  }
  const std::vector<unsigned char> ttf((std::istreambuf_iterator<char>(in)),
                                       std::istreambuf_iterator<char>());
  stbtt_fontinfo info;
  if (ttf.empty() ||
      !stbtt_InitFont(&info, ttf.data(), stbtt_GetFontOffsetForIndex(ttf.data(), 0))) {
    error = "cannot read the font '" + ttf_path + "': not a TrueType font";
    return false;
  }
  int ascent = 0, descent = 0, gap = 0;
  stbtt_GetFontVMetrics(&info, &ascent, &descent, &gap);
  const float scale = stbtt_ScaleForPixelHeight(&info, pixel_height);
  ascent_ = ascent * scale;
  descent_ = -descent * scale;
  pixel_height_ = pixel_height;

  std::vector<stbtt_packedchar> packed(kCount);
  for (atlas_size_ = 256; atlas_size_ <= 4096; atlas_size_ *= 2) {
    atlas_.assign(static_cast<size_t>(atlas_size_) * atlas_size_, 0);
    stbtt_pack_context pack;
    if (!stbtt_PackBegin(&pack, atlas_.data(), atlas_size_, atlas_size_, 0, 1, nullptr)) continue;
    stbtt_PackSetOversampling(&pack, 2, 2);
    const int ok =
        stbtt_PackFontRange(&pack, ttf.data(), 0, pixel_height, kFirst, kCount, packed.data());
    stbtt_PackEnd(&pack);
    if (ok) break;
  }
  if (atlas_size_ > 4096) {
    error = "cannot fit the font '" + ttf_path + "' into an atlas";
    return false;
  }
  glyphs_.resize(kCount);
  const float inv = 1.0f / atlas_size_;
  for (int i = 0; i < kCount; ++i) {
    const stbtt_packedchar& p = packed[i];
    glyphs_[i] = {p.xoff,     p.yoff,     p.xoff2,    p.yoff2,   p.x0 * inv,
                  p.y0 * inv, p.x1 * inv, p.y1 * inv, p.xadvance};
  }
  return true;
}

float FontAtlas::Layout(const std::string& utf8, float x, float y,
                        std::vector<GlyphQuad>& quads) const {
  const float x_start = x;
  for (size_t i = 0; i < utf8.size();) {
    int cp = NextCodePoint(utf8, i);
    if (cp < kFirst || cp >= kFirst + kCount) cp = '?';
    const Glyph& g = glyphs_[cp - kFirst];
    if (g.x1 > g.x0) {
      quads.push_back({x + g.x0, y + g.y0, x + g.x1, y + g.y1, g.s0, g.t0, g.s1, g.t1});
    }
    x += g.advance;
  }
  return x - x_start;
}

float FontAtlas::Width(const std::string& utf8) const {
  std::vector<GlyphQuad> quads;
  return Layout(utf8, 0.0f, 0.0f, quads);
}

}  // namespace liftplan
