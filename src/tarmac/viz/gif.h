// Animated GIF output (giflib) for replay renders. Frames are quantised to one
// fixed palette, a 6 x 6 x 6 colour cube plus 39 greys, by nearest colour
// without dithering: the same frames always give the same bytes. Frames after
// the first store only the rectangle that changed, with the unchanged pixels
// in it transparent, so that an episode over a static map stays small.
#ifndef TARMAC_VIZ_GIF_H_
#define TARMAC_VIZ_GIF_H_

#include <cstdint>
#include <string>
#include <vector>

#include "tarmac/viz/image.h"

struct GifFileType;

namespace tarmac::viz {

// Colours of the fixed palette; index kGifPaletteSize (255) is transparent.
inline constexpr int kGifPaletteSize = 255;

// Colour `index` of the fixed palette: indices 0..215 are the cube (36 r + 6
// g + b, levels 0, 51, ..., 255), 216..254 greys from dark to light.
Color gif_palette_color(int index);

// Index of the palette colour nearest to `color` (squared RGB distance;
// alpha is ignored, frames are opaque).
uint8_t gif_palette_index(Color color);

// Writes an animation frame by frame; loops forever.
class GifWriter {
 public:
  // Creates `path` for frames of `width` x `height` pixels, each shown for
  // `delay_cs` hundredths of a second; throws InputError naming the file if it
  // cannot be created.
  GifWriter(const std::string& path, int width, int height, int delay_cs);
  ~GifWriter();
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;

  // Appends `frame`, composited over white; throws std::invalid_argument if
  // its size differs, InputError if writing fails.
  void add_frame(const Image& frame);
  // Finishes the file; throws InputError if that fails. Called by the
  // destructor (which swallows errors) if not called before.
  void close();

 private:
  std::string path_;
  int width_, height_, delay_cs_;
  GifFileType* gif_ = nullptr;
  std::vector<uint8_t> previous_;  // palette indices of the last frame
};

}  // namespace tarmac::viz

#endif  // TARMAC_VIZ_GIF_H_
