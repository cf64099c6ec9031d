#include "tarmac/envs/shapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "tarmac/envs/registry.h"
#include "tarmac/envs/shapes_goal.h"
#include "tarmac/envs/shapes_image.h"
#include "tarmac/util/params.h"
#include "tarmac/util/rng.h"
#include "test_util.h"

namespace tarmac {
namespace {

using testing_util::ThrowsInputError;

using Kv = std::vector<std::pair<std::string, std::string>>;

Params shapes_kv(const Kv& kv) {
  Params p = shapes_params();
  for (const auto& [k, v] : kv) p.set(k, v);
  return p;
}

std::unique_ptr<ShapesEnv> make_shapes(const Kv& kv, int num_envs = 1) {
  return std::make_unique<ShapesEnv>(shapes_kv(kv), num_envs);
}

const ShapesImageLayout kLayout30{30, 3};
const ShapesImageLayout kLayout50{50, 5};
constexpr std::array<float, 3> kRed{1.f, 0.f, 0.f};
constexpr std::array<float, 3> kGreen{0.f, 1.f, 0.f};
constexpr std::array<float, 3> kBlue{0.f, 0.f, 1.f};

Shape shape_at(int cell_row, int cell_col, ShapeKind kind, ShapeColor color,
               ShapeSize size, std::array<float, 3> rgb) {
  return make_shape(kLayout30, cell_row, cell_col, kind, color, size, 1.0, rgb);
}

// The pixels (row, col) labelled `index` in `image`.
std::set<std::pair<int, int>> pixels_of(const ShapesImage& image, int index) {
  std::set<std::pair<int, int>> out;
  for (int r = 0; r < image.size(); ++r) {
    for (int c = 0; c < image.size(); ++c) {
      if (image.label(r, c) == index) out.insert({r, c});
    }
  }
  return out;
}

// --- Rasterisation on hand-worked cases (cell (0, 0) has centre (5, 5), so
// pixel centres sit at half-integer offsets from it).

TEST(ShapesImageTest, SmallCircleIsTheFourByFourBlock) {
  // Offsets +-0.5, +-1.5 pass (1.5^2 + 1.5^2 = 4.5 <= 6.25); 2.5 with 0.5
  // gives 6.5 > 6.25.
  const ShapesImage image(kLayout30,
                          {shape_at(0, 0, ShapeKind::kCircle, ShapeColor::kRed,
                                    ShapeSize::kSmall, kRed)});
  std::set<std::pair<int, int>> want;
  for (int r = 3; r <= 6; ++r) {
    for (int c = 3; c <= 6; ++c) want.insert({r, c});
  }
  EXPECT_EQ(pixels_of(image, 0), want);
  EXPECT_EQ(image.pixel_count(0), 16);
  EXPECT_EQ(image.pixel(4, 4, 0), 1.f);
  EXPECT_EQ(image.pixel(2, 5, 0), 0.f);
  EXPECT_EQ(image.label(2, 5), -1);
}

TEST(ShapesImageTest, SmallSquareHasSideFiveAndClosedBoundary) {
  // |offset| <= 2.5 includes the pixel centres at +-2.5: rows/cols 2..7.
  const ShapesImage image(
      kLayout30, {shape_at(0, 0, ShapeKind::kSquare, ShapeColor::kGreen,
                           ShapeSize::kSmall, kGreen)});
  std::set<std::pair<int, int>> want;
  for (int r = 2; r <= 7; ++r) {
    for (int c = 2; c <= 7; ++c) want.insert({r, c});
  }
  EXPECT_EQ(pixels_of(image, 0), want);
  EXPECT_EQ(image.pixel(7, 7, 1), 1.f);
  EXPECT_EQ(image.pixel(8, 7, 1), 0.f);
}

TEST(ShapesImageTest, SmallTrianglePointsUp) {
  // Row offsets -2.5..2.5 allow |dx| <= (dy + 2.5) / 2: 0, 1, 1, 2, 2, 3
  // half-integer columns each side.
  const ShapesImage image(
      kLayout30, {shape_at(0, 0, ShapeKind::kTriangle, ShapeColor::kBlue,
                           ShapeSize::kSmall, kBlue)});
  const std::set<std::pair<int, int>> want = {
      {3, 4}, {3, 5}, {4, 4}, {4, 5}, {5, 3}, {5, 4}, {5, 5}, {5, 6}, {6, 3},
      {6, 4}, {6, 5}, {6, 6}, {7, 2}, {7, 3}, {7, 4}, {7, 5}, {7, 6}, {7, 7}};
  EXPECT_EQ(pixels_of(image, 0), want);
}

TEST(ShapesImageTest, BigCircleAndOtherCells) {
  // Radius 3.75: per quadrant 4 + 3 + 3 + 1 half-integer offset pairs.
  const ShapesImage image(kLayout30,
                          {shape_at(1, 2, ShapeKind::kCircle, ShapeColor::kRed,
                                    ShapeSize::kBig, kRed),
                           shape_at(2, 0, ShapeKind::kSquare, ShapeColor::kBlue,
                                    ShapeSize::kBig, kBlue)});
  EXPECT_EQ(image.pixel_count(0), 44);
  // Cell (1, 2) is centred on (15, 25).
  EXPECT_EQ(image.label(14, 24), 0);
  EXPECT_EQ(image.label(11, 25), 0);   // offset -3.5, 0.5: 12.5 <= 14.06
  EXPECT_EQ(image.label(11, 23), -1);  // offset -3.5, -1.5: 14.5 > 14.06
  // Big square: |offset| <= 3.75, i.e. rows 21..28, cols 1..8.
  EXPECT_EQ(image.pixel_count(1), 64);
  EXPECT_EQ(image.label(21, 1), 1);
  EXPECT_EQ(image.label(20, 1), -1);
  EXPECT_EQ(image.label(28, 9), -1);
}

TEST(ShapesImageTest, ContainsMatchesHandPoints) {
  const Shape tri = shape_at(0, 0, ShapeKind::kTriangle, ShapeColor::kRed,
                             ShapeSize::kSmall, kRed);
  EXPECT_TRUE(shape_contains(tri, 2.5, 5.0));   // apex
  EXPECT_TRUE(shape_contains(tri, 7.5, 2.5));   // base corner
  EXPECT_FALSE(shape_contains(tri, 7.6, 5.0));  // below the base
  EXPECT_FALSE(shape_contains(tri, 5.0, 3.6));  // beyond the left edge
}

TEST(ShapesImageTest, LayoutChecks) {
  EXPECT_TRUE(ThrowsInputError(
      [] {
        check_shapes_layout({35, 3});
      },
      "multiple"));
  EXPECT_TRUE(ThrowsInputError(
      [] {
        check_shapes_layout({30, 5});
      },
      "too small"));
  Rng rng(1);
  EXPECT_TRUE(ThrowsInputError(
      [&] { generate_shapes_image(kLayout30, 1.5, rng); }, "empty"));
}

// --- Generator statistics.

TEST(ShapesImageTest, GeneratorStatistics) {
  Rng rng(123);
  const int images = 2000;
  int cells = 0, shapes = 0;
  std::array<int, 3> kinds{}, colors{};
  std::array<int, 2> sizes{};
  int other_zero = 0, other_total = 0, own_one = 0;
  float own_min = 1.f, other_max = 0.f;
  for (int k = 0; k < images; ++k) {
    const ShapesImage image = generate_shapes_image(kLayout50, 0.2, rng);
    cells += 25;
    shapes += static_cast<int>(image.shapes().size());
    std::set<std::pair<int, int>> used_cells;
    for (size_t s = 0; s < image.shapes().size(); ++s) {
      const Shape& sh = image.shapes()[s];
      ++kinds[static_cast<int>(sh.kind)];
      ++colors[static_cast<int>(sh.color)];
      ++sizes[static_cast<int>(sh.size)];
      ASSERT_TRUE(used_cells.insert({sh.cell_row, sh.cell_col}).second);
      const double base =
          sh.size == ShapeSize::kSmall ? kSmallRadius : kBigRadius;
      ASSERT_GE(sh.radius, 0.9 * base - 1e-12);
      ASSERT_LE(sh.radius, 1.1 * base + 1e-12);
      for (int ch = 0; ch < 3; ++ch) {
        const float v = sh.rgb[ch];
        if (ch == static_cast<int>(sh.color)) {
          ASSERT_GE(v, 0.8f - 1e-6f);
          ASSERT_LE(v, 1.f);
          own_min = std::min(own_min, v);
          own_one += v == 1.f;
        } else {
          ASSERT_GE(v, 0.f);
          ASSERT_LE(v, 0.2f + 1e-6f);
          other_max = std::max(other_max, v);
          other_zero += v == 0.f;
          ++other_total;
        }
      }
      // Every pixel of the shape lies in its own cell and has its colour.
      const auto pix = pixels_of(image, static_cast<int>(s));
      ASSERT_GE(pix.size(), 1u);  // smallest: a 2.25 px triangle, 8 px
      for (const auto& [r, c] : pix) {
        ASSERT_EQ(r / 10, sh.cell_row);
        ASSERT_EQ(c / 10, sh.cell_col);
        ASSERT_EQ(image.pixel(r, c, 0), sh.rgb[0]);
      }
    }
  }
  const double empty = 1.0 - static_cast<double>(shapes) / cells;
  EXPECT_NEAR(empty, 0.2, 0.01);  // sd 0.0018 over 50000 cells
  for (int v : kinds)
    EXPECT_NEAR(v / static_cast<double>(shapes), 1 / 3.0, 0.02);
  for (int v : colors)
    EXPECT_NEAR(v / static_cast<double>(shapes), 1 / 3.0, 0.02);
  for (int v : sizes) EXPECT_NEAR(v / static_cast<double>(shapes), 0.5, 0.02);
  // The jitter spans its range; half of it is clipped at 0 or 1.
  EXPECT_LT(own_min, 0.81f);
  EXPECT_GT(other_max, 0.19f);
  EXPECT_NEAR(other_zero / static_cast<double>(other_total), 0.5, 0.02);
  EXPECT_NEAR(own_one / static_cast<double>(shapes), 0.5, 0.02);
}

TEST(ShapesImageTest, SameSeedSameImage) {
  Rng a(99), b(99), c(100);
  const ShapesImage ia = generate_shapes_image(kLayout50, 0.2, a);
  const ShapesImage ib = generate_shapes_image(kLayout50, 0.2, b);
  const ShapesImage ic = generate_shapes_image(kLayout50, 0.2, c);
  EXPECT_EQ(ia.rgb(), ib.rgb());
  EXPECT_NE(ia.rgb(), ic.rgb());
}

// --- Goals.

TEST(ShapesGoalTest, ParsesAttributeSets) {
  EXPECT_EQ(parse_shape_goal("red"), (ShapeGoal{0, -1, -1}));
  EXPECT_EQ(parse_shape_goal("blue square"), (ShapeGoal{2, 1, -1}));
  EXPECT_EQ(parse_shape_goal(" circle  green small "), (ShapeGoal{1, 0, 0}));
  EXPECT_EQ(parse_shape_goal("big triangle"), (ShapeGoal{-1, 2, 1}));
  EXPECT_EQ(parse_shape_goal("circle green small").to_string(),
            "small green circle");
  const auto list = parse_shape_goals("red,red,green,blue");
  ASSERT_EQ(list.size(), 4u);
  EXPECT_EQ(list[2], (ShapeGoal{1, -1, -1}));
  EXPECT_EQ(list[3].to_string(), "blue");
}

TEST(ShapesGoalTest, RejectsBadGoals) {
  EXPECT_TRUE(ThrowsInputError([] { parse_shape_goal("pink"); }, "'pink'"));
  EXPECT_TRUE(ThrowsInputError([] { parse_shape_goal("red blue"); }, "colour"));
  EXPECT_TRUE(ThrowsInputError([] { parse_shape_goal("small big"); }, "size"));
  EXPECT_TRUE(ThrowsInputError([] { parse_shape_goal("  "); }, "no attribute"));
  EXPECT_TRUE(
      ThrowsInputError([] { parse_shape_goals("red,,blue"); }, "no attribute"));
  EXPECT_TRUE(ThrowsInputError([] { parse_shape_goals("red,Red"); }, "'Red'"));
  // The environment names the key and the bad goal.
  EXPECT_TRUE(ThrowsInputError(
      [] {
        make_shapes({{"goals", "red,green squares"}});
      },
      "squares"));
  EXPECT_TRUE(ThrowsInputError(
      [] {
        make_shapes({{"goals", "red,green squares"}});
      },
      "'goals'"));
}

TEST(ShapesGoalTest, MatchesOnlyNamedAttributes) {
  const Shape s = shape_at(0, 0, ShapeKind::kSquare, ShapeColor::kBlue,
                           ShapeSize::kBig, kBlue);
  EXPECT_TRUE(parse_shape_goal("blue").matches(s));
  EXPECT_TRUE(parse_shape_goal("big blue square").matches(s));
  EXPECT_FALSE(parse_shape_goal("small blue").matches(s));
  EXPECT_FALSE(parse_shape_goal("blue circle").matches(s));
  EXPECT_FALSE(parse_shape_goal("red").matches(s));
}

// --- Environment.

TEST(ShapesEnvTest, SpecAndDefaults) {
  auto env = make_shapes({}, 2);
  const EnvSpec& s = env->spec();
  EXPECT_EQ(s.name, "shapes");
  EXPECT_EQ(s.max_agents, 4);
  EXPECT_EQ(s.num_actions, 5);
  EXPECT_EQ(s.dense_dim, 77);
  EXPECT_EQ(s.sparse_dim, 11);
  EXPECT_EQ(s.sparse_slots, 3);
  EXPECT_EQ(s.max_steps, 30);
  EXPECT_EQ(env->layout().cells, 3);
  auto big = make_shapes({{"size", "50"}});
  EXPECT_EQ(big->spec().max_steps, 50);
  EXPECT_EQ(big->layout().cells, 5);
  auto by_name = make_env("shapes", shapes_kv({{"max_steps", "7"}}), 1);
  EXPECT_EQ(by_name->spec().max_steps, 7);
  EXPECT_TRUE(ThrowsInputError(
      [] {
        make_shapes({{"size", "35"}});
      },
      "'cells'"));
  EXPECT_TRUE(ThrowsInputError(
      [] {
        make_shapes({{"empty_prob", "1"}});
      },
      "'empty_prob'"));
}

TEST(ShapesEnvTest, ObservationPatchCoordinatesAndGoal) {
  auto env = make_shapes({{"goals", "small green circle,red"}});
  env->set_image(
      0, ShapesImage(kLayout30,
                     {shape_at(0, 0, ShapeKind::kSquare, ShapeColor::kRed,
                               ShapeSize::kSmall, {0.9f, 0.1f, 0.f})}));
  env->place_agent(0, 0, 0, 0);
  env->place_agent(0, 1, 29, 3);
  const float* d0 = env->dense_obs();
  // Patch [dr][dc][ch], dr, dc in -2..2: only dr, dc >= 0 are inside; pixel
  // (2, 2) (dr = dc = 2) is the square's corner.
  for (int dr = -2; dr <= 2; ++dr) {
    for (int dc = -2; dc <= 2; ++dc) {
      const float* px = d0 + ((dr + 2) * 5 + (dc + 2)) * 3;
      const bool red = dr == 2 && dc == 2;
      EXPECT_EQ(px[0], red ? 0.9f : 0.f) << dr << "," << dc;
      EXPECT_EQ(px[1], red ? 0.1f : 0.f);
    }
  }
  EXPECT_EQ(d0[75], 0.f);
  EXPECT_EQ(d0[76], 0.f);
  const float* d1 = d0 + 77;
  EXPECT_FLOAT_EQ(d1[75], 1.f);
  EXPECT_FLOAT_EQ(d1[76], 3.f / 29.f);
  // Agent 3 has goal 3 mod 2 = 1 ("red").
  const int64_t* idx = env->sparse_index();
  EXPECT_EQ(std::vector<int64_t>(idx, idx + 3),
            (std::vector<int64_t>{1, 4, 8}));
  EXPECT_EQ(std::vector<int64_t>(idx + 9, idx + 12),
            (std::vector<int64_t>{0, 7, 10}));
  EXPECT_EQ(env->sparse_weight()[11], 1.f);
}

TEST(ShapesEnvTest, MovesByStepSizeAndClamps) {
  auto env = make_shapes({{"num_agents", "1"}, {"step_size", "3"}});
  env->place_agent(0, 0, 1, 28);
  auto pos = [&] {
    int r, c;
    env->agent_position(0, 0, &r, &c);
    return std::make_pair(r, c);
  };
  std::vector<int32_t> a = {ShapesEnv::kUp};
  env->step(a.data());
  EXPECT_EQ(pos(), std::make_pair(0, 28));  // clamped at the top
  a[0] = ShapesEnv::kRight;
  env->step(a.data());
  EXPECT_EQ(pos(), std::make_pair(0, 29));  // clamped at the right
  a[0] = ShapesEnv::kDown;
  env->step(a.data());
  EXPECT_EQ(pos(), std::make_pair(3, 29));
  a[0] = ShapesEnv::kLeft;
  env->step(a.data());
  EXPECT_EQ(pos(), std::make_pair(3, 26));
  a[0] = ShapesEnv::kStay;
  env->step(a.data());
  EXPECT_EQ(pos(), std::make_pair(3, 26));
  a[0] = 5;
  EXPECT_THROW(env->step(a.data()), std::out_of_range);
}

// A red small square in cell (0, 0) (pixels 2..7) and a blue big circle in
// cell (2, 2) (centre (25, 25)).
ShapesImage two_shapes() {
  return ShapesImage(kLayout30,
                     {shape_at(0, 0, ShapeKind::kSquare, ShapeColor::kRed,
                               ShapeSize::kSmall, kRed),
                      shape_at(2, 2, ShapeKind::kCircle, ShapeColor::kBlue,
                               ShapeSize::kBig, kBlue)});
}

TEST(ShapesEnvTest, TeamRewardAndSuccessAtTheLastStep) {
  auto env = make_shapes({{"goals", "red,red,blue"}, {"max_steps", "3"}});
  env->set_image(0, two_shapes());
  // Agents 0, 1, 3 look for red, agent 2 for blue.
  env->place_agent(0, 0, 5, 5);    // on red
  env->place_agent(0, 1, 1, 5);    // just above the square
  env->place_agent(0, 2, 25, 25);  // on blue
  env->place_agent(0, 3, 25, 25);  // on blue, wants red
  EXPECT_TRUE(env->on_goal(0, 0));
  EXPECT_FALSE(env->on_goal(0, 1));
  EXPECT_TRUE(env->on_goal(0, 2));
  EXPECT_FALSE(env->on_goal(0, 3));
  const int32_t S = ShapesEnv::kStay, D = ShapesEnv::kDown, U = ShapesEnv::kUp;
  // Step 1: agent 1 moves down to row 3 (on red): 3 of 4 on goal.
  std::vector<int32_t> a = {S, D, S, S};
  env->step(a.data());
  for (int i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(env->reward()[i], 0.75f);
  env->place_agent(0, 3, 6, 6);  // teleport agent 3 onto red
  // Step 2: all on goal.
  a = {S, S, S, S};
  env->step(a.data());
  EXPECT_FLOAT_EQ(env->reward()[0], 1.f);
  EXPECT_FALSE(env->done()[0]);
  // Step 3 (the last): agent 0 moves up to row 3, still on red; agent 1 moves
  // up to row 1, off the square.
  a = {U, U, S, S};
  env->step(a.data());
  EXPECT_FLOAT_EQ(env->reward()[0], 0.75f);
  EXPECT_TRUE(env->done()[0]);
  std::vector<float> m(env->episode_metric_names().size());
  env->episode_metrics(0, m.data());
  EXPECT_EQ(env->episode_metric_names()[0], "success");
  EXPECT_EQ(m[0], 0.f);          // not all on goal at the end
  EXPECT_FLOAT_EQ(m[1], 0.75f);  // on_goal_final
  EXPECT_FLOAT_EQ(m[2], (0.75f + 1.f + 0.75f) / 3);  // on_goal_mean
  EXPECT_EQ(m[3], 1.f);                              // all_on_goal_ever
  // A finished episode ignores further steps.
  env->step(a.data());
  EXPECT_EQ(env->steps(0), 3);
}

TEST(ShapesEnvTest, CellGoalRegionCountsEveryPixelOfTheCell) {
  auto env = make_shapes(
      {{"goals", "red,blue"}, {"num_agents", "2"}, {"goal_region", "cell"}});
  env->set_image(0, two_shapes());
  // Cell (0, 0) (pixels 0..9) holds the red square, (0, 1) is empty, (2, 2)
  // (pixels 20..29) holds the blue circle.
  const std::vector<std::pair<int, int>> red_cell = {{1, 5}, {0, 0}, {9, 9}};
  for (const auto& [r, c] : red_cell) {
    env->place_agent(0, 0, r, c);
    EXPECT_TRUE(env->on_goal(0, 0)) << r << "," << c;
  }
  env->place_agent(0, 0, 0, 10);  // first pixel of the empty cell (0, 1)
  EXPECT_FALSE(env->on_goal(0, 0));
  env->place_agent(0, 0, 20, 20);  // the blue cell, agent 0 wants red
  EXPECT_FALSE(env->on_goal(0, 0));
  env->place_agent(0, 1, 20, 20);  // corner of the blue cell, off the circle
  EXPECT_TRUE(env->on_goal(0, 1));
  // The same pixels under the default rule: off the shapes.
  auto shape_env = make_shapes({{"goals", "red,blue"}, {"num_agents", "2"}});
  shape_env->set_image(0, two_shapes());
  shape_env->place_agent(0, 0, 1, 5);
  shape_env->place_agent(0, 1, 20, 20);
  EXPECT_FALSE(shape_env->on_goal(0, 0));
  EXPECT_FALSE(shape_env->on_goal(0, 1));
}

TEST(ShapesEnvTest, BadGoalRegionIsAnError) {
  try {
    make_shapes({{"goal_region", "pixel"}});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("goal_region"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("pixel"), std::string::npos);
  }
}

TEST(ShapesEnvTest, SuccessWhenAllOnGoalAfterTheLastStep) {
  auto env = make_shapes({{"num_agents", "2"}, {"max_steps", "2"}});
  env->set_image(0, two_shapes());
  env->place_agent(0, 0, 8, 5);  // below the square
  env->place_agent(0, 1, 2, 2);  // its corner
  const int32_t S = ShapesEnv::kStay, U = ShapesEnv::kUp;
  std::vector<int32_t> a = {S, S};
  env->step(a.data());
  EXPECT_FLOAT_EQ(env->reward()[1], 0.5f);
  a = {U, S};
  env->step(a.data());
  EXPECT_FLOAT_EQ(env->reward()[0], 1.f);
  ASSERT_TRUE(env->done()[0]);
  std::vector<float> m(5);
  env->episode_metrics(0, m.data());
  EXPECT_EQ(m[0], 1.f);
  EXPECT_EQ(m[1], 1.f);
  EXPECT_FLOAT_EQ(m[2], 0.75f);
}

TEST(ShapesEnvTest, EveryEpisodeIsSolvable) {
  auto env = make_shapes(
      {{"goals", "small red circle,big blue triangle,green square"}}, 1);
  const auto goals = env->goals();
  int redrawn = 0;
  for (uint64_t seed = 0; seed < 300; ++seed) {
    env->reset(0, seed);
    for (const ShapeGoal& g : goals)
      ASSERT_TRUE(goal_present(env->image(0), g));
    std::vector<float> m(5);
    env->episode_metrics(0, m.data());
    ASSERT_GE(m[4], 1.f);
    redrawn += m[4] > 1.f;
  }
  EXPECT_GT(redrawn, 200);  // P(all three present in 9 cells) is small
  // With a single agent only its own goal needs to be present.
  auto one = make_shapes(
      {{"goals", "small red circle,big blue triangle"}, {"num_agents", "1"}});
  for (uint64_t seed = 0; seed < 50; ++seed) {
    one->reset(0, seed);
    ASSERT_TRUE(goal_present(one->image(0), one->goals()[0]));
  }
}

// Dense observations and rewards of env e of `env`.
std::vector<float> env_state(const ShapesEnv& env, int e) {
  const int n = env.spec().max_agents, d = env.spec().dense_dim;
  std::vector<float> out(env.dense_obs() + static_cast<size_t>(e) * n * d,
                         env.dense_obs() + static_cast<size_t>(e + 1) * n * d);
  out.insert(out.end(), env.reward() + e * n, env.reward() + (e + 1) * n);
  return out;
}

TEST(ShapesEnvTest, DeterministicAndIndependentOfOtherEnvs) {
  auto alone = make_shapes({{"size", "50"}, {"goals", "red,green"}}, 1);
  auto batch = make_shapes({{"size", "50"}, {"goals", "red,green"}}, 3);
  alone->reset(0, 42);
  batch->reset(1, 42);
  batch->reset(0, 7);
  batch->reset(2, 8);
  EXPECT_EQ(alone->image(0).rgb(), batch->image(1).rgb());
  Rng actions(5);
  for (int t = 0; t < 50; ++t) {
    ASSERT_EQ(env_state(*alone, 0), env_state(*batch, 1)) << "step " << t;
    std::vector<int32_t> a1(4), a3(12);
    for (int i = 0; i < 4; ++i) a1[i] = a3[4 + i] = actions.below(5);
    for (int i : {0, 1, 2, 3, 8, 9, 10, 11}) a3[i] = actions.below(5);
    alone->step(a1.data());
    batch->step(a3.data());
    if (t == 20) batch->reset(0, 9);
  }
  EXPECT_TRUE(alone->done()[0]);
  EXPECT_TRUE(batch->done()[1]);
  std::vector<float> ma(5), mb(5);
  alone->episode_metrics(0, ma.data());
  batch->episode_metrics(1, mb.data());
  EXPECT_EQ(ma, mb);
  // A different seed gives a different episode.
  alone->reset(0, 43);
  EXPECT_NE(alone->image(0).rgb(), batch->image(1).rgb());
}

TEST(ShapesEnvTest, SpawnsAtRandomPixels) {
  auto env = make_shapes({{"num_agents", "1"}});
  std::set<std::pair<int, int>> seen;
  for (uint64_t seed = 0; seed < 400; ++seed) {
    env->reset(0, seed);
    int r, c;
    env->agent_position(0, 0, &r, &c);
    ASSERT_TRUE(r >= 0 && r < 30 && c >= 0 && c < 30);
    seen.insert({r, c});
    ASSERT_TRUE(env->spawned()[0]);
    ASSERT_TRUE(env->alive()[0]);
  }
  EXPECT_GT(seen.size(), 280u);  // 400 draws over 900 pixels: ~323 distinct
}

// SHAPES-specific rules on random play (the generic BatchedEnv contract is in
// env_conformance_test.cpp): all agents stay active and no agent enters after
// the reset, rewards are team fractions in [0, 1], patch values and
// coordinates lie in [0, 1].
TEST(ShapesEnvTest, RandomPlayRanges) {
  for (const char* size : {"30", "50"}) {
    auto env =
        make_shapes({{"size", size}, {"goals", "red,red,green,blue"}}, 4);
    const EnvSpec& s = env->spec();
    for (int e = 0; e < s.num_envs; ++e) env->reset(e, derive_seed(3, e));
    Rng rng(11);
    std::vector<int32_t> a(static_cast<size_t>(s.num_envs) * s.max_agents);
    const size_t dense = a.size() * s.dense_dim;
    for (int t = 0; t < s.max_steps; ++t) {
      for (auto& x : a) x = static_cast<int32_t>(rng.below(s.num_actions));
      env->step(a.data());
      for (size_t k = 0; k < a.size(); ++k) {
        ASSERT_TRUE(env->alive()[k]);
        ASSERT_FALSE(env->spawned()[k]);
        ASSERT_GE(env->reward()[k], 0.f);
        ASSERT_LE(env->reward()[k], 1.f);
        // r_t = (#agents on goal) / 4.
        ASSERT_EQ(env->reward()[k] * 4, std::round(env->reward()[k] * 4));
      }
      for (size_t k = 0; k < dense; ++k) {
        ASSERT_GE(env->dense_obs()[k], 0.f);
        ASSERT_LE(env->dense_obs()[k], 1.f);
      }
    }
  }
}

TEST(ShapesImageCliTest, WritesUpscaledPng) {
  testing_util::ScratchDir scratch;
  const std::string out = scratch.Sub("img.png");
  const auto r = testing_util::RunCli(
      "shapes-image --seed 5 --size 50 --scale 8 --out " + out, scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string png = testing_util::ReadFile(out);
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  // IHDR width and height, big-endian, at bytes 16..23: 50 * 8 = 400.
  auto be32 = [&](size_t at) {
    uint32_t v = 0;
    for (size_t k = 0; k < 4; ++k)
      v = (v << 8) | static_cast<unsigned char>(png[at + k]);
    return v;
  };
  EXPECT_EQ(be32(16), 400u);
  EXPECT_EQ(be32(20), 400u);
  // It lists the shapes of the seed's first image.
  Rng rng(5);
  const ShapesImage image = generate_shapes_image(kLayout50, 0.2, rng);
  size_t lines = std::count(r.out.begin(), r.out.end(), '\n');
  EXPECT_EQ(lines, image.shapes().size());
  const auto bad = testing_util::RunCli(
      "shapes-image --goals 'red,purple' --out " + out, scratch);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(testing_util::Contains(bad.err, "purple"));
}

}  // namespace
}  // namespace tarmac
