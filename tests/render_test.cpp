// Replay rendering on hand-built cases: frame size, the pixels of an
// attention arrow between two agents, discs, action rings, collision marks
// and the success state; GIF output read back with giflib and its fixed
// palette; heatmap cells coloured by value.
#include <gif_lib.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "image_test_util.h"
#include "replay_test_util.h"
#include "tarmac/viz/agent_glyphs.h"
#include "tarmac/viz/colormap.h"
#include "tarmac/viz/font.h"
#include "tarmac/viz/gif.h"
#include "tarmac/viz/heatmap.h"
#include "tarmac/viz/replay_frame.h"
#include "test_util.h"

namespace tarmac::viz {
namespace {

using testing_util::Alive;
using testing_util::CountColor;
using testing_util::Finish;
using testing_util::ScratchDir;
using testing_util::Step;
using testing_util::TjHeader;

constexpr Color kSuccessGreen{30, 140, 40, 255};
constexpr Color kFailRed{210, 30, 30, 255};
constexpr Color kCollisionRed{225, 25, 25, 255};

// Two cars on the easy map's east-bound road, (3, 1) gassing and (3, 5)
// braking; car 1 attends to car 0 with weight 1, car 0 to itself. After the
// step both end up on (3, 2): a shared cell.
Replay TwoCars(bool success) {
  Replay r;
  r.header = TjHeader("easy");
  r.steps.push_back(Step(0, 5,
                         {{0, Alive(3, 1, 0, 0.1)}, {1, Alive(3, 5, 1, 0.8)}},
                         {{1.0, 0.0}, {1.0, 0.0}}));
  Finish(&r, success);
  r.footer.final_positions[0] = {3, 2};
  r.footer.final_positions[1] = {3, 2};
  return r;
}

Point PixelNear(const Point& p) { return {std::round(p.x), std::round(p.y)}; }

Color At(const Image& image, const Point& p) {
  return image.pixel(static_cast<int>(p.x), static_cast<int>(p.y));
}

TEST(RenderFrame, SizeFollowsTheCellSizeAndIsTheSameForEveryFrame) {
  const Replay r = TwoCars(true);
  FrameOptions options;
  options.cell = 40;
  const ReplayRenderer renderer(r, options);
  // Margin 16, 7 cells of 40, gap 24, legend 372, margin 16, or wider for
  // the title line (scale 2) and its margins.
  const std::string title =
      "traffic_junction easy   tarmac 1 round   episode 0, seed 3";
  EXPECT_EQ(renderer.width(), std::max(16 + 7 * 40 + 24 + 372 + 16,
                                       2 * 16 + text_width(title, 2)));
  EXPECT_GE(renderer.height(), renderer.grid().y0 + 7 * 40 + 16);
  ASSERT_EQ(renderer.frame_count(), 2);
  for (int k = 0; k < 2; ++k) {
    const Image frame = renderer.frame(k);
    EXPECT_EQ(frame.width(), renderer.width());
    EXPECT_EQ(frame.height(), renderer.height());
  }
  options.cell = 0;  // default: 720 / 7 clamped to 64
  EXPECT_EQ(ReplayRenderer(r, options).grid().cell, 64);
  EXPECT_EQ(ReplayRenderer(r, options).width(), 16 + 7 * 64 + 24 + 372 + 16);
}

TEST(RenderFrame, AttentionOfWeightOneIsAnOpaqueArrowFromSenderToReceiver) {
  const Replay r = TwoCars(true);
  FrameOptions options;
  options.cell = 40;
  const ReplayRenderer renderer(r, options);
  const GridFrame& g = renderer.grid();
  const Point sender = g.center(3, 1), receiver = g.center(3, 5);
  const Image frame = renderer.frame(0);
  const auto path = attention_arrow_path(sender, receiver, 0.34 * 40 + 1);
  ASSERT_FALSE(path.empty());
  const Point mid = PixelNear(path[path.size() / 2]);
  // The arrow bends to the right of its direction (east: down, y grows).
  EXPECT_GT(mid.y, sender.y + 10);
  EXPECT_EQ(At(frame, mid), kAttentionColor);
  // Receiver 0's self-attention and the zero weight from 1 to 0 draw nothing
  // on the other side.
  const auto back = attention_arrow_path(receiver, sender, 0.34 * 40 + 1);
  EXPECT_NE(At(frame, PixelNear(back[back.size() / 2])), kAttentionColor);
  EXPECT_EQ(CountColor(frame, kAttentionColor) > 20, true);

  // Weights must exceed the threshold: at 1 nothing is drawn.
  options.threshold = 1.0;
  const Image none = ReplayRenderer(r, options).frame(0);
  EXPECT_NE(At(none, mid), kAttentionColor);
}

TEST(RenderFrame, DiscsRingsCollisionsAndOutcome) {
  FrameOptions options;
  options.cell = 40;
  const Replay ok = TwoCars(true);
  const ReplayRenderer renderer(ok, options);
  const GridFrame& g = renderer.grid();
  const Image frame = renderer.frame(0);
  const Point c0 = g.center(3, 1), c1 = g.center(3, 5);
  // Disc fill away from the id label; car 1 brakes: a thick red ring.
  EXPECT_EQ(frame.pixel(static_cast<int>(c0.x + 7), static_cast<int>(c0.y)),
            agent_color(0));
  EXPECT_EQ(frame.pixel(static_cast<int>(c1.x + 7), static_cast<int>(c1.y)),
            agent_color(1));
  const int row = static_cast<int>(c0.y);
  EXPECT_EQ(frame.pixel(static_cast<int>(c1.x - 10.5), row), action_color(1));
  // Gas: a thin ring, so the fill reaches further out.
  EXPECT_EQ(frame.pixel(static_cast<int>(c0.x - 9), row), agent_color(0));
  EXPECT_GT(CountColor(frame, kSuccessGreen), 50);
  EXPECT_EQ(CountColor(frame, kFailRed), 0);

  // Final state: both cars on (3, 2), whose border is outlined in red; cars
  // on different cells are not.
  const int x = g.x0 + 2 * g.cell + 1, y = g.y0 + 3 * g.cell + g.cell / 2;
  EXPECT_EQ(renderer.frame(1).pixel(x, y), kCollisionRed);
  Replay apart = ok;
  apart.footer.final_positions[1] = {3, 6};
  EXPECT_NE(ReplayRenderer(apart, options).frame(1).pixel(x, y), kCollisionRed);

  const Image failed = ReplayRenderer(TwoCars(false), options).frame(0);
  EXPECT_GT(CountColor(failed, kFailRed), 50);
  EXPECT_EQ(CountColor(failed, kSuccessGreen), 0);
}

TEST(RenderFrame, RejectsMissingRoundsAndUnknownEnvironments) {
  Replay r = TwoCars(true);
  FrameOptions options;
  options.round = 1;
  EXPECT_TRUE(testing_util::ThrowsInputError(
      [&] { ReplayRenderer(r, options); }, "communication round"));
  // A Traffic Junction scene is not a SHAPES one.
  r.header.env_name = "shapes";
  EXPECT_TRUE(testing_util::ThrowsInputError(
      [&] { ReplayRenderer(r, FrameOptions{}); }, "shapes replay scene"));
  r.header.env_name = "no_such_env";
  EXPECT_TRUE(testing_util::ThrowsInputError(
      [&] { ReplayRenderer(r, FrameOptions{}); }, "'no_such_env'"));
}

TEST(Gif, PaletteIsFixedAndNearest) {
  for (int i = 0; i < kGifPaletteSize; ++i) {
    EXPECT_EQ(gif_palette_index(gif_palette_color(i)), i) << i;
  }
  // Against a brute-force search over the palette, on a grid of colours.
  auto distance = [](Color a, Color b) {
    return (a.r - b.r) * (a.r - b.r) + (a.g - b.g) * (a.g - b.g) +
           (a.b - b.b) * (a.b - b.b);
  };
  for (int r = 0; r < 256; r += 15) {
    for (int g = 0; g < 256; g += 17) {
      for (int b = 0; b < 256; b += 13) {
        const Color c{static_cast<uint8_t>(r), static_cast<uint8_t>(g),
                      static_cast<uint8_t>(b), 255};
        int best = 1 << 30;
        for (int i = 0; i < kGifPaletteSize; ++i) {
          best = std::min(best, distance(c, gif_palette_color(i)));
        }
        ASSERT_EQ(distance(c, gif_palette_color(gif_palette_index(c))), best)
            << r << " " << g << " " << b;
      }
    }
  }
  EXPECT_EQ(gif_palette_color(gif_palette_index({250, 250, 250, 255})),
            (Color{252, 252, 252, 255}));
}

TEST(Gif, FramesReadBackWithGiflib) {
  ScratchDir scratch;
  const Replay r = TwoCars(true);
  FrameOptions options;
  options.cell = 40;
  const ReplayRenderer renderer(r, options);
  const std::string path = scratch.Sub("ep.gif");
  {
    GifWriter gif(path, renderer.width(), renderer.height(), 50);
    gif.add_frame(renderer.frame(0));
    gif.add_frame(renderer.frame(1));
    EXPECT_THROW(gif.add_frame(Image(3, 3)), std::invalid_argument);
    gif.close();
  }
  int error = 0;
  GifFileType* gif = DGifOpenFileName(path.c_str(), &error);
  ASSERT_NE(gif, nullptr);
  ASSERT_EQ(DGifSlurp(gif), GIF_OK);
  EXPECT_EQ(gif->ImageCount, 2);
  EXPECT_EQ(gif->SWidth, renderer.width());
  EXPECT_EQ(gif->SHeight, renderer.height());
  GraphicsControlBlock gcb;
  ASSERT_EQ(DGifSavedExtensionToGCB(gif, 1, &gcb), GIF_OK);
  EXPECT_EQ(gcb.DelayTime, 50);
  // The arrow's middle pixel in the first frame, through the palette.
  const auto path_pts = attention_arrow_path(renderer.grid().center(3, 1),
                                             renderer.grid().center(3, 5), 13);
  const Point mid = PixelNear(path_pts[path_pts.size() / 2]);
  const SavedImage& first = gif->SavedImages[0];
  ASSERT_EQ(first.ImageDesc.Width, renderer.width());
  const int index =
      first.RasterBits[static_cast<int>(mid.y) * renderer.width() +
                       static_cast<int>(mid.x)];
  const GifColorType c = gif->SColorMap->Colors[index];
  const Color expected = gif_palette_color(gif_palette_index(kAttentionColor));
  EXPECT_EQ((Color{c.Red, c.Green, c.Blue, 255}), expected);
  // The second frame is stored as a changed rectangle over the first, with
  // unchanged pixels transparent; put together they are the second frame,
  // pixel for pixel.
  GraphicsControlBlock second_gcb;
  ASSERT_EQ(DGifSavedExtensionToGCB(gif, 1, &second_gcb), GIF_OK);
  EXPECT_EQ(second_gcb.TransparentColor, kGifPaletteSize);
  const SavedImage& second = gif->SavedImages[1];
  const GifImageDesc& d = second.ImageDesc;
  EXPECT_LT(d.Width * d.Height, renderer.width() * renderer.height());
  std::vector<GifByteType> composed(
      first.RasterBits,
      first.RasterBits + renderer.width() * renderer.height());
  for (int y = 0; y < d.Height; ++y) {
    for (int x = 0; x < d.Width; ++x) {
      const GifByteType index = second.RasterBits[y * d.Width + x];
      if (index != kGifPaletteSize) {
        composed[(d.Top + y) * renderer.width() + d.Left + x] = index;
      }
    }
  }
  const Image frame1 = renderer.frame(1);
  int mismatches = 0;
  for (int y = 0; y < frame1.height(); ++y) {
    for (int x = 0; x < frame1.width(); ++x) {
      mismatches += composed[y * frame1.width() + x] !=
                    gif_palette_index(frame1.pixel(x, y));
    }
  }
  EXPECT_EQ(mismatches, 0);
  DGifCloseFile(gif, &error);
  EXPECT_TRUE(testing_util::ThrowsInputError(
      [] { GifWriter("/nonexistent/dir/x.gif", 4, 4, 10); },
      "/nonexistent/dir/x.gif"));
}

TEST(Heatmap, CellsAreColouredByValueOverTheMap) {
  const ReplayHeader h = TjHeader("easy");
  const auto scene = make_scene_drawer(h);
  HeatmapSpec spec{"t", "", "v", 7, 7, std::vector<double>(49, std::nan(""))};
  spec.values[3 * 7 + 1] = 0.5;
  spec.values[3 * 7 + 5] = 1.0;
  GridFrame g;
  const Image image = render_heatmap(spec, *scene, 40, &g);
  EXPECT_EQ(g.cell, 40);
  // Cell corners are clear of the value labels.
  EXPECT_EQ(image.pixel(g.x0 + 40 + 2, g.y0 + 120 + 2), viridis(0.5));
  EXPECT_EQ(image.pixel(g.x0 + 200 + 2, g.y0 + 120 + 2), viridis(1.0));
  // No data: the map shows (off-road is not on the colour scale).
  const Color off_road = image.pixel(g.x0 + 2, g.y0 + 2);
  EXPECT_NE(off_road, viridis(0.0));
  EXPECT_EQ(off_road, image.pixel(g.x0 + 42, g.y0 + 2));
  spec.values.pop_back();
  EXPECT_THROW(render_heatmap(spec, *scene), std::invalid_argument);
}

}  // namespace
}  // namespace tarmac::viz
