// The PNG plotting layer: exact pixels of lines, arrows, glyphs and blending,
// PNG files read back with libpng, tick values and labels, and plot clipping.
#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "image_test_util.h"
#include "tarmac/viz/font.h"
#include "tarmac/viz/image.h"
#include "tarmac/viz/plot.h"
#include "tarmac/viz/ticks.h"
#include "test_util.h"

namespace tarmac::viz {
namespace {

using testing_util::CountColor;
using testing_util::ScratchDir;
using testing_util::ThrowsInputError;

// Distance from (px, py) to the segment (ax, ay)-(bx, by).
double distance_to_segment(double px, double py, double ax, double ay,
                           double bx, double by) {
  const double dx = bx - ax, dy = by - ay;
  double t = ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy);
  t = std::fmax(0, std::fmin(1, t));
  return std::hypot(px - (ax + t * dx), py - (ay + t * dy));
}

// Asserts that the pixels of `image` are black exactly where `art` has '#'
// (and white elsewhere), for art rows starting at (x0, y0).
void expect_art(const Image& image, int x0, int y0,
                const std::vector<std::string>& art) {
  for (int y = 0; y < static_cast<int>(art.size()); ++y) {
    for (int x = 0; x < static_cast<int>(art[y].size()); ++x) {
      const Color expected = art[y][x] == '#' ? kBlack : kWhite;
      EXPECT_EQ(image.pixel(x0 + x, y0 + y), expected)
          << "pixel (" << x0 + x << ", " << y0 + y << ")";
    }
  }
}

TEST(VizImage, HorizontalLineSetsExactlyItsPixels) {
  Image image(12, 3);
  image.draw_line(0, 0, 9, 0, 1, kBlack);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 12; ++x) {
      const Color expected = (y == 0 && x <= 9) ? kBlack : kWhite;
      EXPECT_EQ(image.pixel(x, y), expected) << x << "," << y;
    }
  }
}

TEST(VizImage, ThickVerticalLineCoversItsWidth) {
  Image image(7, 10);
  image.draw_line(3, 2, 3, 6, 3, kBlack);  // x 1.5..4.5, y 0.5..7.5
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 7; ++x) {
      const bool inside = x >= 2 && x <= 4 && y >= 1 && y <= 7;
      EXPECT_EQ(image.pixel(x, y), inside ? kBlack : kWhite) << x << "," << y;
    }
  }
}

TEST(VizImage, BlendPixelCompositesSourceOver) {
  Image image(2, 1);
  image.blend_pixel(0, 0, Color{255, 0, 0, 255}, 0.5);
  EXPECT_EQ(image.pixel(0, 0), (Color{255, 128, 128, 255}));
  image.blend_pixel(1, 0, Color{0, 0, 255, 0});  // fully transparent
  EXPECT_EQ(image.pixel(1, 0), kWhite);
  image.blend_pixel(5, 5, kBlack);  // outside: ignored
}

TEST(VizImage, ClipRectangleLimitsDrawing) {
  Image image(10, 10);
  image.set_clip(2, 2, 5, 5);
  image.fill_rect(0, 0, 10, 10, kBlack);
  image.reset_clip();
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 10; ++x) {
      const bool inside = x >= 2 && x < 5 && y >= 2 && y < 5;
      EXPECT_EQ(image.pixel(x, y), inside ? kBlack : kWhite) << x << "," << y;
    }
  }
}

TEST(VizImage, ArrowCoversItsSegmentAndNothingFarFromIt) {
  Image image(100, 100);
  const double x0 = 10, y0 = 15, x1 = 80, y1 = 75, width = 4;
  image.draw_arrow(x0, y0, x1, y1, width, kBlack);
  // Along the shaft and into the head the pixels are fully covered.
  for (double t = 0.05; t <= 0.95; t += 0.05) {
    const int x = static_cast<int>(std::lround(x0 + t * (x1 - x0)));
    const int y = static_cast<int>(std::lround(y0 + t * (y1 - y0)));
    EXPECT_EQ(image.pixel(x, y), kBlack) << "t=" << t;
  }
  // Nothing beyond the head's half-width (1.5 * width) plus a pixel.
  for (int y = 0; y < 100; ++y) {
    for (int x = 0; x < 100; ++x) {
      if (distance_to_segment(x, y, x0, y0, x1, y1) > 1.5 * width + 1.5) {
        EXPECT_EQ(image.pixel(x, y), kWhite) << x << "," << y;
      }
    }
  }
}

TEST(VizImage, TranslucentPolylineIsBlendedOnceAtItsJoins) {
  Image image(60, 60);
  const Color ink{0, 0, 200, 128};
  image.draw_polyline({{10, 10}, {50, 10}, {50, 50}}, 6, ink);
  const Color middle = image.pixel(30, 10);
  EXPECT_NE(middle, kWhite);
  EXPECT_EQ(image.pixel(50, 10), middle);  // the join
  EXPECT_EQ(image.pixel(50, 30), middle);
  EXPECT_EQ(image.pixel(30, 30), kWhite);
}

TEST(VizImage, FilledCircleIsRound) {
  Image image(41, 41);
  image.fill_circle(20, 20, 10, kBlack);
  EXPECT_EQ(image.pixel(20, 20), kBlack);
  EXPECT_EQ(image.pixel(20, 12), kBlack);
  EXPECT_EQ(image.pixel(14, 26), kBlack);  // distance 8.5 at 45 degrees
  EXPECT_EQ(image.pixel(12, 12), kWhite);  // distance 11.3
  EXPECT_EQ(image.pixel(20, 32), kWhite);
}

TEST(VizImage, PngReadsBackWithTheSameSizeAndBytes) {
  ScratchDir scratch;
  Image image(7, 5, Color{10, 20, 30, 255});
  image.set_pixel(0, 0, Color{255, 0, 0, 255});
  image.set_pixel(6, 4, Color{0, 255, 0, 128});
  image.draw_line(1, 2, 5, 2, 1, Color{1, 2, 3, 255});
  const std::string path = scratch.Sub("image.png");
  image.write_png(path);

  png_image read{};
  read.version = PNG_IMAGE_VERSION;
  ASSERT_NE(png_image_begin_read_from_file(&read, path.c_str()), 0)
      << read.message;
  EXPECT_EQ(read.width, 7u);
  EXPECT_EQ(read.height, 5u);
  read.format = PNG_FORMAT_RGBA;
  std::vector<uint8_t> pixels(PNG_IMAGE_SIZE(read));
  ASSERT_NE(png_image_finish_read(&read, nullptr, pixels.data(), 0, nullptr), 0)
      << read.message;
  EXPECT_EQ(pixels, image.data());
  EXPECT_EQ(pixels[0], 255);
  EXPECT_EQ(pixels[(4 * 7 + 6) * 4 + 3], 128);
}

TEST(VizImage, PngWriteFailureNamesTheFile) {
  ScratchDir scratch;
  const std::string path = scratch.Sub("missing_dir/out.png");
  EXPECT_TRUE(ThrowsInputError([&] { Image(4, 4).write_png(path); }, path));
}

TEST(VizFont, GlyphRendersItsBitmap) {
  Image image(8, 11);
  draw_text(image, 1, 1, "A", kBlack, 1);
  expect_art(
      image, 0, 0,
      {"........", "..###...", ".#...#..", ".#...#..", ".#####..", ".#...#..",
       ".#...#..", ".#...#..", "........", "........", "........"});
}

TEST(VizFont, DescenderAndScaleTwo) {
  Image image(10, 18);
  draw_text(image, 0, 0, "g", kBlack, 2);
  const std::vector<std::string> g = {".....", ".....", ".####",
                                      "#...#", "#...#", "#...#",
                                      ".####", "....#", ".###."};
  std::vector<std::string> doubled;
  for (const auto& row : g) {
    std::string wide;
    for (char c : row) wide += std::string(2, c);
    doubled.push_back(wide);
    doubled.push_back(wide);
  }
  expect_art(image, 0, 0, doubled);
}

TEST(VizFont, VerticalTextIsRotatedCounterClockwise) {
  Image image(kGlyphHeight, kGlyphWidth);
  draw_text_up(image, 0, 0, "L", kBlack, 1);
  // 'L' read upwards: its left stroke becomes the bottom row, its foot the
  // right column.
  expect_art(image, 0, 0,
             {"......#..", "......#..", "......#..", "......#..", "#######.."});
}

TEST(VizFont, TextMetrics) {
  EXPECT_EQ(text_width("", 2), 0);
  EXPECT_EQ(text_width("a", 1), 5);
  EXPECT_EQ(text_width("abc", 2), 34);  // (3 * 6 - 1) * 2
  EXPECT_EQ(text_height(2), 18);
  EXPECT_EQ(glyph_rows('\x01'), glyph_rows('?'));
}

TEST(VizTicks, NiceTicksUseOneTwoFiveSteps) {
  const Ticks steps = nice_ticks(16000, 960000);
  EXPECT_DOUBLE_EQ(steps.step, 200000);
  EXPECT_EQ(steps.values, (std::vector<double>{0, 2e5, 4e5, 6e5, 8e5, 1e6}));
  const Ticks unit = nice_ticks(0, 1);
  EXPECT_NEAR(unit.step, 0.2, 1e-12);
  ASSERT_EQ(unit.values.size(), 6u);
  EXPECT_NEAR(unit.values.back(), 1.0, 1e-12);
  const Ticks percent = nice_ticks(0, 100, 5);
  EXPECT_DOUBLE_EQ(percent.step, 20);
}

TEST(VizTicks, LabelsUseSiSuffixesForLargeValues) {
  EXPECT_EQ(format_ticks({0, 4e5, 8e5, 1.2e6}, 4e5),
            (std::vector<std::string>{"0", "400k", "800k", "1.2M"}));
  EXPECT_EQ(format_ticks({0, 0.25, 0.5, 1}, 0.25),
            (std::vector<std::string>{"0", "0.25", "0.5", "1"}));
  EXPECT_EQ(format_ticks({-2000, 0, 2000}, 2000),
            (std::vector<std::string>{"-2000", "0", "2000"}));
  EXPECT_EQ(format_si(960000), "960k");
  EXPECT_EQ(format_si(1.5e6), "1.5M");
  EXPECT_EQ(format_si(42), "42");
}

TEST(VizPlot, DrawsSeriesInsideTheFixedRangeOnly) {
  const Color red{220, 20, 20, 255}, green{20, 180, 20, 255};
  LinePlot plot("title", "x", "y");
  plot.add_series({"", red, {0, 1, 2}, {0.2, 0.5, 0.8}, {}, {}});
  plot.add_series({"", green, {0, 1, 2}, {1.5, 1.6, 1.7}, {}, {}});
  plot.set_y_range(0, 1);
  const Image image = plot.render(640, 480);
  EXPECT_EQ(image.width(), 640);
  EXPECT_EQ(image.height(), 480);
  EXPECT_GT(CountColor(image, red), 500);  // a 3-pixel line across the plot
  EXPECT_EQ(CountColor(image, green), 0);  // above the range: clipped
}

TEST(VizPlot, RejectsBadInput) {
  LinePlot plot("t", "x", "y");
  EXPECT_THROW(plot.add_series({"s", kBlack, {1, 2}, {1}, {}, {}}),
               std::invalid_argument);
  plot.add_series({"s", kBlack, {0, 1}, {1, 2}, {}, {}});
  plot.set_x_scale(AxisScale::kLog2);
  EXPECT_THROW(plot.render(), std::invalid_argument);
  EXPECT_THROW(LinePlot("t", "x", "y").render(100, 100), std::invalid_argument);
}

}  // namespace
}  // namespace tarmac::viz
