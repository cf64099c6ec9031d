#include "tarmac/viz/gif.h"

#include <fcntl.h>
#include <gif_lib.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "tarmac/util/params.h"

namespace tarmac::viz {
namespace {

constexpr int kCubeLevels = 6;
constexpr int kCubeSize = kCubeLevels * kCubeLevels * kCubeLevels;  // 216
constexpr int kGreys = kGifPaletteSize - kCubeSize;                 // 39
constexpr int kTransparent = kGifPaletteSize;

int cube_level(int q) { return q * 51; }

// Greys at the centres of kGreys equal slices of 0..255: none is black,
// white or another grey of the cube.
int grey_level(int i) {
  return static_cast<int>(std::lround(255.0 * (i + 0.5) / kGreys));
}

int squared_distance(Color a, Color b) {
  const int dr = a.r - b.r, dg = a.g - b.g, db = a.b - b.b;
  return dr * dr + dg * dg + db * db;
}

Color over_white(Color c) {
  auto mix = [&](uint8_t v) {
    return static_cast<uint8_t>(
        std::lround((v * c.a + 255.0 * (255 - c.a)) / 255.0));
  };
  return {mix(c.r), mix(c.g), mix(c.b), 255};
}

}  // namespace

Color gif_palette_color(int index) {
  if (index < kCubeSize) {
    return {static_cast<uint8_t>(cube_level(index / 36)),
            static_cast<uint8_t>(cube_level(index / 6 % 6)),
            static_cast<uint8_t>(cube_level(index % 6)), 255};
  }
  const auto g = static_cast<uint8_t>(grey_level(index - kCubeSize));
  return {g, g, g, 255};
}

uint8_t gif_palette_index(Color color) {
  auto q = [](uint8_t v) { return (v + 25) / 51; };
  int best = 36 * q(color.r) + 6 * q(color.g) + q(color.b);
  int best_d = squared_distance(color, gif_palette_color(best));
  // The nearest grey has the level nearest to the channel mean; its
  // neighbours are checked against rounding.
  const double mean = (color.r + color.g + color.b) / 3.0;
  const int guess = static_cast<int>(std::lround(mean * kGreys / 255.0 - 0.5));
  for (int i = std::max(0, guess - 1); i <= std::min(kGreys - 1, guess + 1);
       ++i) {
    const int d = squared_distance(color, gif_palette_color(kCubeSize + i));
    if (d < best_d) {
      best_d = d;
      best = kCubeSize + i;
    }
  }
  return static_cast<uint8_t>(best);
}

GifWriter::GifWriter(const std::string& path, int width, int height,
                     int delay_cs)
    : path_(path), width_(width), height_(height), delay_cs_(delay_cs) {
  int error = 0;
  // EGifOpenFileName() would create the file readable by its owner only.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
  if (fd >= 0) {
    gif_ = EGifOpenFileHandle(fd, &error);
    if (gif_ == nullptr) ::close(fd);
  } else {
    error = E_GIF_ERR_OPEN_FAILED;
  }
  if (gif_ == nullptr) {
    throw InputError("cannot create GIF file '" + path +
                     "': " + GifErrorString(error));
  }
  // The transparent entry's colour is never shown; white keeps it harmless.
  std::vector<GifColorType> colors(kGifPaletteSize + 1, {255, 255, 255});
  for (int i = 0; i < kGifPaletteSize; ++i) {
    const Color c = gif_palette_color(i);
    colors[i] = {c.r, c.g, c.b};
  }
  ColorMapObject* map = GifMakeMapObject(kGifPaletteSize + 1, colors.data());
  // Extensions (frame delays, looping) need GIF89a.
  EGifSetGifVersion(gif_, true);
  bool ok = map != nullptr &&
            EGifPutScreenDesc(gif_, width, height, 8, 0, map) == GIF_OK;
  GifFreeMapObject(map);
  // NETSCAPE2.0 application block: loop forever.
  static const uint8_t kLoop[3] = {1, 0, 0};
  ok = ok &&
       EGifPutExtensionLeader(gif_, APPLICATION_EXT_FUNC_CODE) == GIF_OK &&
       EGifPutExtensionBlock(gif_, 11, "NETSCAPE2.0") == GIF_OK &&
       EGifPutExtensionBlock(gif_, 3, kLoop) == GIF_OK &&
       EGifPutExtensionTrailer(gif_) == GIF_OK;
  if (!ok) {
    EGifCloseFile(gif_, &error);
    gif_ = nullptr;
    throw InputError("cannot write GIF file '" + path + "'");
  }
}

GifWriter::~GifWriter() {
  try {
    close();
  } catch (const std::exception&) {
    // A destructor must not throw; callers that care call close() first.
  }
}

void GifWriter::add_frame(const Image& frame) {
  if (frame.width() != width_ || frame.height() != height_) {
    throw std::invalid_argument("GIF frame size differs from the animation's");
  }
  if (gif_ == nullptr) throw InputError("GIF file '" + path_ + "' is closed");
  std::vector<GifPixelType> pixels(static_cast<size_t>(width_) * height_);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      pixels[static_cast<size_t>(y) * width_ + x] =
          gif_palette_index(over_white(frame.pixel(x, y)));
    }
  }
  // Frames after the first store only the rectangle that changed, its
  // unchanged pixels transparent: the previous frame shows through, and long
  // runs of one index compress well.
  int x0 = 0, y0 = 0, x1 = width_, y1 = height_;
  if (!previous_.empty()) {
    x0 = width_, y0 = height_, x1 = 0, y1 = 0;
    for (int y = 0; y < height_; ++y) {
      for (int x = 0; x < width_; ++x) {
        const size_t k = static_cast<size_t>(y) * width_ + x;
        if (pixels[k] == previous_[k]) continue;
        x0 = std::min(x0, x);
        y0 = std::min(y0, y);
        x1 = std::max(x1, x + 1);
        y1 = std::max(y1, y + 1);
      }
    }
    if (x0 >= x1) x0 = y0 = 0, x1 = y1 = 1;  // unchanged: one pixel
  }
  std::vector<GifPixelType> out = pixels;
  if (!previous_.empty()) {
    for (size_t k = 0; k < out.size(); ++k) {
      if (out[k] == previous_[k]) out[k] = kTransparent;
    }
  }
  GraphicsControlBlock gcb{};
  gcb.DisposalMode = DISPOSE_DO_NOT;
  gcb.DelayTime = delay_cs_;
  gcb.TransparentColor =
      previous_.empty() ? NO_TRANSPARENT_COLOR : kTransparent;
  GifByteType ext[4];
  const size_t ext_len = EGifGCBToExtension(&gcb, ext);
  bool ok = EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE,
                             static_cast<int>(ext_len), ext) == GIF_OK &&
            EGifPutImageDesc(gif_, x0, y0, x1 - x0, y1 - y0, false, nullptr) ==
                GIF_OK;
  for (int y = y0; ok && y < y1; ++y) {
    ok = EGifPutLine(gif_, &out[static_cast<size_t>(y) * width_ + x0],
                     x1 - x0) == GIF_OK;
  }
  if (!ok) throw InputError("cannot write GIF file '" + path_ + "'");
  previous_ = std::move(pixels);
}

void GifWriter::close() {
  if (gif_ == nullptr) return;
  int error = 0;
  const int result = EGifCloseFile(gif_, &error);
  gif_ = nullptr;
  if (result != GIF_OK) {
    throw InputError("cannot write GIF file '" + path_ +
                     "': " + GifErrorString(error));
  }
}

}  // namespace tarmac::viz
