// `tarmac shapes-image --seed S --size 50 --out F.png`: draws one SHAPES image
// as a PNG, upscaled with nearest-neighbour sampling so that a person can look
// at it.
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "tarmac/envs/shapes.h"
#include "tarmac/envs/shapes_goal.h"
#include "tarmac/envs/shapes_image.h"
#include "tarmac/util/params.h"
#include "tarmac/util/rng.h"
#include "tarmac/viz/image.h"

namespace tarmac::cli {
namespace {

struct ShapesImageOptions {
  uint64_t seed = 1;
  int size = 30;
  int cells = 0;
  double empty_prob = 0.2;
  std::string goals;
  int scale = 8;
  std::string out;
};

uint8_t to_byte(float v) { return static_cast<uint8_t>(v * 255.f + 0.5f); }

}  // namespace

void add_shapes_image_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "shapes-image",
      "Draw the SHAPES image of an episode seed as an upscaled PNG");
  auto o = std::make_shared<ShapesImageOptions>();
  cmd->add_option("--seed", o->seed,
                  "episode seed (the image of `shapes` reset with this seed)")
      ->capture_default_str();
  cmd->add_option("--size", o->size, "image side in pixels (30 or 50)")
      ->check(CLI::Range(10, 1000))
      ->capture_default_str();
  cmd->add_option("--cells", o->cells, "cells per side (0: size / 10)")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  cmd->add_option("--empty-prob", o->empty_prob,
                  "probability that a cell is empty")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--goals", o->goals,
                  "goal list (e.g. red,red,green,blue): redraw until every "
                  "goal is present, as an episode does (default: the first "
                  "image drawn)");
  cmd->add_option("--scale", o->scale, "output pixels per image pixel")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--out", o->out, "PNG file to write")->required();
  cmd->callback([o] {
    ShapesImageLayout layout;
    layout.size = o->size;
    layout.cells = o->cells > 0 ? o->cells : o->size / 10;
    check_shapes_layout(layout);
    std::vector<ShapeGoal> goals;
    if (!o->goals.empty()) goals = parse_shape_goals(o->goals);
    Rng rng(o->seed);
    int draws = 0;
    const ShapesImage image = draw_image_with_goals(
        layout, o->empty_prob, goals, ShapesEnv::kMaxImageDraws, rng, &draws);
    const int n = image.size(), k = o->scale;
    viz::Image png(n * k, n * k, viz::kBlack);
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < n; ++c) {
        const viz::Color color{to_byte(image.pixel(r, c, 0)),
                               to_byte(image.pixel(r, c, 1)),
                               to_byte(image.pixel(r, c, 2)), 255};
        for (int y = r * k; y < (r + 1) * k; ++y) {
          for (int x = c * k; x < (c + 1) * k; ++x) png.set_pixel(x, y, color);
        }
      }
    }
    png.write_png(o->out);
    std::fprintf(
        stderr, "[shapes-image] %dx%d image (%d shapes, %d draws) -> %s\n", n,
        n, static_cast<int>(image.shapes().size()), draws, o->out.c_str());
    for (const Shape& s : image.shapes()) {
      std::printf(
          "cell (%d, %d): %s %s %s, radius %.3f, rgb (%.3f, %.3f, %.3f)\n",
          s.cell_row, s.cell_col, shape_size_name(s.size),
          shape_color_name(s.color), shape_kind_name(s.kind), s.radius,
          s.rgb[0], s.rgb[1], s.rgb[2]);
    }
  });
}

}  // namespace tarmac::cli
