// The house navigation environment (house.h): procedural houses, the ray
// caster on hand-built scenes, moves, rewards, arrival and parameters.
#include "tarmac/envs/house.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "tarmac/envs/house_layout.h"
#include "tarmac/envs/house_nav.h"
#include "tarmac/envs/house_raycast.h"
#include "tarmac/envs/house_scene.h"
#include "tarmac/envs/registry.h"
#include "tarmac/util/params.h"
#include "tarmac/util/rng.h"

namespace tarmac {
namespace {

// A single room of type `type` inside a one-cell wall: interior cells
// [1, rows - 1) x [1, cols - 1), i.e. x and y from 0.25 m.
HouseLayout Room(int rows, int cols, RoomType type = RoomType::kLiving) {
  HouseLayout l(rows, cols);
  HouseRoom room;
  room.type = type;
  room.row0 = 1;
  room.col0 = 1;
  room.row1 = rows - 1;
  room.col1 = cols - 1;
  l.add_room(room);
  return l;
}

// A 10 m x 10 m living room with the fireplace against its east wall,
// centred on y = 5.25 (footprint x 9.75 .. 10.25, y 4.55 .. 5.95).
HouseLayout RoomWithGoal() {
  HouseLayout l = Room(42, 42);
  l.add_object(make_object(kFireplace, 10.0, 5.25, /*rotated=*/true));
  l.set_goal(0);
  return l;
}

Rgb Pixel(const std::vector<float>& frame, int width, int channels, int row,
          int col) {
  const float* p = &frame[(static_cast<size_t>(row) * width + col) * channels];
  return {p[0], p[1], p[2]};
}

bool Near(const Rgb& a, const Rgb& b, float tol = 1e-5f) {
  return std::fabs(a[0] - b[0]) < tol && std::fabs(a[1] - b[1]) < tol &&
         std::fabs(a[2] - b[2]) < tol;
}

Rgb Scaled(const Rgb& c, double s) {
  return {static_cast<float>(c[0] * s), static_cast<float>(c[1] * s),
          static_cast<float>(c[2] * s)};
}

double Fog(double d) { return 1.0 / (1.0 + kFog * d); }

const Rgb& WallOf(RoomType t) {
  return room_styles()[static_cast<int>(t)].wall;
}

// --- generation -----------------------------------------------------------

TEST(HouseLayoutTest, EveryFreeCellReachableAndOneReachableGoal) {
  for (const std::string goal : {"fireplace", "toilet", "bed"}) {
    HouseGenOptions o;
    o.goal_category = find_category(goal);
    ASSERT_GE(o.goal_category, 0);
    for (uint64_t seed = 0; seed < 40; ++seed) {
      SCOPED_TRACE(goal + " seed " + std::to_string(seed));
      Rng rng(seed);
      const HouseLayout l = generate_house(o, rng);
      const int rooms = static_cast<int>(l.rooms().size());
      EXPECT_GE(rooms, 4);
      EXPECT_LE(rooms, 12);
      EXPECT_GE(static_cast<int>(l.doors().size()), rooms - 1);
      int goals = 0;
      for (const HouseObject& ob : l.objects())
        goals += ob.category == o.goal_category ? 1 : 0;
      EXPECT_EQ(goals, 1);
      ASSERT_GE(l.goal(), 0);
      EXPECT_EQ(l.objects()[l.goal()].category, o.goal_category);
      EXPECT_GE(l.objects().size(), 5u) << "houses should be furnished";
      const OccupancyGrid g = house_occupancy(l, 0.1, 0.15);
      ASSERT_GT(g.count_free(), 0);
      EXPECT_EQ(count_reachable(g), g.count_free());
      const std::vector<float> field =
          distance_field(g, target_region(g, l.objects()[l.goal()], 0.5));
      for (size_t k = 0; k < field.size(); ++k) {
        if (g.free[k]) ASSERT_LT(field[k], kUnreachable) << "cell " << k;
      }
    }
  }
}

TEST(HouseLayoutTest, RoomGridSizesAndTypes) {
  int min_rooms = 100, max_rooms = 0;
  bool all_types = false;
  for (uint64_t seed = 0; seed < 60; ++seed) {
    Rng rng(seed);
    const HouseLayout l = generate_house(HouseGenOptions(), rng);
    const int n = static_cast<int>(l.rooms().size());
    min_rooms = std::min(min_rooms, n);
    max_rooms = std::max(max_rooms, n);
    bool seen[kNumRoomTypes] = {};
    bool living = false;
    for (const HouseRoom& r : l.rooms()) {
      seen[static_cast<int>(r.type)] = true;
      living = living || r.type == RoomType::kLiving;
      const int w = r.col1 - r.col0, h = r.row1 - r.row0;
      EXPECT_GE(w, 12);
      EXPECT_LE(w, 20);
      EXPECT_GE(h, 12);
      EXPECT_LE(h, 20);
    }
    EXPECT_TRUE(living) << "the fireplace needs a living room";
    if (n >= kNumRoomTypes) {
      bool all = true;
      for (bool s : seen) all = all && s;
      EXPECT_TRUE(all) << "seed " << seed << ": every type in big houses";
      all_types = all_types || all;
    }
  }
  EXPECT_EQ(min_rooms, 4);   // 2 x 2
  EXPECT_EQ(max_rooms, 12);  // 3 x 4
  EXPECT_TRUE(all_types);
}

TEST(HouseLayoutTest, SameSeedSameHouse) {
  Rng a(77), b(77), c(78);
  const HouseLayout la = generate_house(HouseGenOptions(), a);
  const HouseLayout lb = generate_house(HouseGenOptions(), b);
  const HouseLayout lc = generate_house(HouseGenOptions(), c);
  ASSERT_EQ(la.objects().size(), lb.objects().size());
  for (size_t k = 0; k < la.objects().size(); ++k) {
    EXPECT_EQ(la.objects()[k].cx, lb.objects()[k].cx);
    EXPECT_EQ(la.objects()[k].cy, lb.objects()[k].cy);
  }
  EXPECT_TRUE(la.rows() != lc.rows() || la.cols() != lc.cols() ||
              la.objects().size() != lc.objects().size() ||
              la.objects()[0].cx != lc.objects()[0].cx);
}

// --- rendering -------------------------------------------------------------

// Facing a wall 4 m ahead: every column shows wall between the rows of the
// ceiling edge and the floor edge, ceiling above, floor below.
TEST(HouseRenderTest, WallStraightAheadFillsExpectedRows) {
  const HouseLayout l = Room(42, 42);
  CameraOptions cam;
  cam.depth = true;
  HouseRenderer renderer(cam);
  std::vector<float> frame(renderer.frame_size());
  // The east wall's face is at x = 10.25; depth 4 m.
  renderer.render(l, {6.25, 5.25, 0.0}, {}, frame.data());
  // f = 32 / tan(30 deg) = 55.43: the ceiling edge is at row
  // 32 - 1.75 f / 4 = 7.75 and the floor edge at 32 + 0.75 f / 4 = 42.39.
  EXPECT_NEAR(renderer.row_of(kCeilingHeight, 4.0), 7.751, 1e-3);
  EXPECT_NEAR(renderer.row_of(0.0, 4.0), 42.392, 1e-3);
  const Rgb wall = Scaled(WallOf(RoomType::kLiving), Fog(4.0));
  for (int c = 0; c < 64; ++c) {
    for (int r = 0; r < 64; ++r) {
      const Rgb p = Pixel(frame, 64, 4, r, c);
      const float depth = frame[(static_cast<size_t>(r) * 64 + c) * 4 + 3];
      if (r >= 8 && r <= 41) {
        ASSERT_TRUE(Near(p, wall)) << "row " << r << " col " << c;
        ASSERT_NEAR(depth, 0.4f, 1e-5) << "row " << r << " col " << c;
      } else {
        ASSERT_FALSE(Near(p, wall, 0.02f)) << "row " << r << " col " << c;
        ASSERT_LT(depth, 0.4f) << "row " << r << " col " << c;
      }
    }
  }
  // Ceiling is off-white, the floor has the living room's floor colour.
  const Rgb floor = room_styles()[0].floor;
  const Rgb p = Pixel(frame, 64, 4, 63, 32);
  EXPECT_NEAR(p[0] / p[1], floor[0] / floor[1], 1e-4);
}

// A wall 2 m ahead with a 1 m door centred on the view: the door's columns
// show the next room's wall 6 m away, the other columns the near wall; rays
// at the door's edges may meet its jambs.
TEST(HouseRenderTest, DoorAheadShowsFarWallInItsColumns) {
  HouseLayout l(42, 42);
  HouseRoom left, right;
  left.type = RoomType::kLiving;
  left.row0 = 1, left.col0 = 1, left.row1 = 41, left.col1 = 25;
  right.type = RoomType::kKitchen;
  right.row0 = 1, right.col0 = 26, right.row1 = 41, right.col1 = 41;
  l.add_room(left);
  l.add_room(right);
  HouseDoor door;
  door.row0 = 19, door.row1 = 23, door.col0 = 25,
  door.col1 = 26;  // y 4.75..5.75
  door.room_a = 0;
  door.room_b = 1;
  l.add_door(door);
  HouseRenderer renderer{CameraOptions()};
  std::vector<float> frame(renderer.frame_size());
  renderer.render(l, {4.25, 5.25, 0.0}, {}, frame.data());
  // The door spans lateral -0.5 .. 0.5 m at depth 2: columns 18.14 .. 45.86.
  EXPECT_NEAR(renderer.col_of(-0.5, 2.0), 18.144, 1e-3);
  const Rgb near_wall = Scaled(WallOf(RoomType::kLiving), Fog(2.0));
  const Rgb far_wall = Scaled(WallOf(RoomType::kKitchen), Fog(6.0));
  for (int c = 0; c < 64; ++c) {
    if (c <= 16 || c >= 47) {
      // Near wall from the top row down to row 52 (floor edge 52.78).
      for (int r = 0; r <= 52; ++r)
        ASSERT_TRUE(Near(Pixel(frame, 64, 3, r, c), near_wall))
            << "row " << r << " col " << c;
      EXPECT_FALSE(Near(Pixel(frame, 64, 3, 53, c), near_wall, 0.02f));
    } else if (c >= 20 && c <= 43) {
      // Far wall between rows 16 and 38 (edges 15.84 and 38.93).
      for (int r = 16; r <= 38; ++r)
        ASSERT_TRUE(Near(Pixel(frame, 64, 3, r, c), far_wall))
            << "row " << r << " col " << c;
      EXPECT_FALSE(Near(Pixel(frame, 64, 3, 15, c), far_wall, 0.02f));
      EXPECT_FALSE(Near(Pixel(frame, 64, 3, 39, c), far_wall, 0.02f));
    }
  }
}

// A box of known colour 2 m ahead, 1 m wide and 1 m high, fills columns 18..45
// from row 25 (its top edge, 25.07) to row 52 (floor edge 52.78).
TEST(HouseRenderTest, BoxOfKnownColourInExpectedColumns) {
  HouseLayout l = Room(42, 42);
  HouseObject box;
  box.shape = ObjectShape::kBox;
  box.cx = 6.5, box.cy = 5.25, box.hx = 0.25, box.hy = 0.5, box.height = 1.0;
  box.color = {0.2f, 0.9f, 0.4f};
  l.add_object(box);
  HouseRenderer renderer{CameraOptions()};
  std::vector<float> frame(renderer.frame_size());
  renderer.render(l, {4.25, 5.25, 0.0}, {}, frame.data());
  const Rgb face = Scaled(box.color, Fog(2.0));
  for (int c = 0; c < 64; ++c) {
    const bool inside = c >= 18 && c <= 45;
    EXPECT_EQ(Near(Pixel(frame, 64, 3, 40, c), face), inside) << "col " << c;
    if (inside) {
      EXPECT_FALSE(Near(Pixel(frame, 64, 3, 24, c), face, 0.02f));
      EXPECT_TRUE(Near(Pixel(frame, 64, 3, 25, c), face));
      EXPECT_TRUE(Near(Pixel(frame, 64, 3, 52, c), face));
      EXPECT_FALSE(Near(Pixel(frame, 64, 3, 53, c), face, 0.02f));
    }
  }
}

// A cylinder of radius 0.5 m, 3 m ahead: its silhouette spans lateral slopes
// +-tan(asin(1/6)) = +-0.169, columns 22.63 .. 41.37.
TEST(HouseRenderTest, CylinderInExpectedColumns) {
  HouseLayout l = Room(42, 42);
  HouseObject cyl;
  cyl.shape = ObjectShape::kCylinder;
  cyl.cx = 7.25, cyl.cy = 5.25, cyl.hx = cyl.hy = 0.5, cyl.height = 2.0;
  cyl.color = {0.9f, 0.1f, 0.6f};
  l.add_object(cyl);
  HouseRenderer renderer{CameraOptions()};
  std::vector<float> frame(renderer.frame_size());
  renderer.render(l, {4.25, 5.25, 0.0}, {}, frame.data());
  for (int c = 0; c < 64; ++c) {
    const Rgb p = Pixel(frame, 64, 3, 32, c);
    // The cylinder's colour at some brightness: its channel ratios.
    const bool is_cyl = std::fabs(p[0] / p[2] - 1.5f) < 1e-3 &&
                        std::fabs(p[1] / p[2] - 1.f / 6) < 1e-3;
    EXPECT_EQ(is_cyl, c >= 23 && c <= 40) << "col " << c;
  }
}

TEST(HouseRenderTest, SameInputsSameFramesAnd224Works) {
  Params p = house_params();
  p.set("width", "224");
  p.set("height", "224");
  p.set("num_agents", "2");
  HouseEnv a(p, 1), b(p, 1);
  a.reset(0, 5);
  b.reset(0, 5);
  const int d = a.spec().dense_dim;
  EXPECT_EQ(d, 224 * 224 * 3 + 2);
  const std::vector<float> fa(a.dense_obs(), a.dense_obs() + 2 * d);
  const std::vector<float> fb(b.dense_obs(), b.dense_obs() + 2 * d);
  EXPECT_EQ(fa, fb);
  for (float v : fa) {
    ASSERT_GE(v, 0.f);
    ASSERT_LE(v, 1.f);
  }
  b.reset(0, 6);
  EXPECT_NE(fa, std::vector<float>(b.dense_obs(), b.dense_obs() + 2 * d));
}

// --- the environment -------------------------------------------------------

class HouseEnvTest : public ::testing::Test {
 protected:
  // Two agents in RoomWithGoal(), both at (5.25, 5.25) facing the goal.
  void SetUp() override { Make({}); }

  void Make(const std::vector<std::pair<std::string, std::string>>& kv) {
    Params p = house_params();
    p.set("num_agents", "2");
    p.set("width", "16");
    p.set("height", "16");
    for (const auto& [k, v] : kv) p.set(k, v);
    env_ = std::make_unique<HouseEnv>(p, 1);
    env_->set_layout(0, RoomWithGoal());
    env_->place_agent(0, 0, 5.25, 5.25, 0);
    env_->place_agent(0, 1, 5.25, 5.25, 0);
  }

  void Step(int a0, int a1) {
    const int32_t a[2] = {a0, a1};
    env_->step(a);
  }

  std::unique_ptr<HouseEnv> env_;
};

TEST_F(HouseEnvTest, ForwardMovesHalfAMetreAndTurnsAreNineDegrees) {
  Step(HouseEnv::kForward, HouseEnv::kLeft);
  EXPECT_DOUBLE_EQ(env_->pose(0, 0).x, 5.75);
  EXPECT_DOUBLE_EQ(env_->pose(0, 0).y, 5.25);
  EXPECT_EQ(env_->heading_index(0, 1), 39);
  EXPECT_NEAR(env_->pose(0, 1).heading, 351.0 * M_PI / 180, 1e-12);
  Step(HouseEnv::kRight, HouseEnv::kRight);
  EXPECT_EQ(env_->heading_index(0, 0), 1);
  EXPECT_EQ(env_->heading_index(0, 1), 0);
  // Heading 90 degrees looks along +y.
  env_->place_agent(0, 0, 5.25, 5.25, 10);
  Step(HouseEnv::kForward, HouseEnv::kStay);
  EXPECT_NEAR(env_->pose(0, 0).x, 5.25, 1e-12);
  EXPECT_NEAR(env_->pose(0, 0).y, 5.75, 1e-12);
  const double x = env_->pose(0, 1).x;
  EXPECT_EQ(x, 5.25);  // stay
}

TEST_F(HouseEnvTest, BlockedForwardDoesNotMove) {
  // Facing west 0.4 m from the west wall face (x = 0.25): the move would end
  // beyond it.
  env_->place_agent(0, 0, 0.65, 5.25, 20);
  // 0.45 m in front of the fireplace (x0 = 9.75): already arrived.
  env_->place_agent(0, 1, 9.3, 5.25, 0);
  Step(HouseEnv::kForward, HouseEnv::kForward);
  EXPECT_EQ(env_->pose(0, 0).x, 0.65);
  const int frame = env_->renderer().frame_size();
  const float* obs = env_->dense_obs();
  EXPECT_EQ(obs[frame + 1], 1.f);  // blocked flag
  // Agent 1 had already arrived (0.45 m from the goal) and is frozen.
  EXPECT_TRUE(env_->arrived(0, 1));
  EXPECT_EQ(env_->pose(0, 1).x, 9.3);
  // A free move clears the flag.
  Step(HouseEnv::kLeft, HouseEnv::kStay);
  Step(HouseEnv::kLeft, HouseEnv::kStay);
  env_->place_agent(0, 0, 5.25, 5.25, 0);
  Step(HouseEnv::kForward, HouseEnv::kStay);
  EXPECT_EQ(env_->dense_obs()[frame + 1], 0.f);
  std::vector<float> m(env_->episode_metric_names().size());
  env_->episode_metrics(0, m.data());
  EXPECT_EQ(env_->episode_metric_names()[5], "blocked_frac");
  EXPECT_FLOAT_EQ(m[5], 0.5f);  // 1 of 2 forward attempts of agent 0
}

TEST_F(HouseEnvTest, BlockedByAnObject) {
  HouseLayout l = RoomWithGoal();
  l.add_object(make_object(find_category("wardrobe"), 6.0, 2.0, false));
  env_->set_layout(0, l);
  // Wardrobe footprint y 1.7 .. 2.3; agent 0.4 m below it facing north.
  env_->place_agent(0, 0, 6.0, 2.7, 30);
  Step(HouseEnv::kForward, HouseEnv::kStay);
  EXPECT_EQ(env_->pose(0, 0).y, 2.7);
}

TEST_F(HouseEnvTest, RewardIsProgressAlongTheShortestPath) {
  // Agent 0 walks towards the goal, agent 1 away from it.
  env_->place_agent(0, 1, 5.25, 5.25, 20);
  Step(HouseEnv::kForward, HouseEnv::kForward);
  EXPECT_NEAR(env_->reward()[0], 0.5f, 0.06f);
  EXPECT_NEAR(env_->reward()[1], -0.5f, 0.06f);
  EXPECT_GT(env_->reward()[0], 0.f);
  EXPECT_LT(env_->reward()[1], 0.f);
  Step(HouseEnv::kLeft, HouseEnv::kStay);
  EXPECT_EQ(env_->reward()[0], 0.f);
  EXPECT_EQ(env_->reward()[1], 0.f);
  // Distance to the target region (x >= 9.25 on y = 5.25): 3.5 m from 5.75.
  EXPECT_NEAR(env_->distance(0, 0), 3.5, 0.1);
}

TEST_F(HouseEnvTest, RewardScaleScalesProgress) {
  Make({{"reward_scale", "3"}});
  Step(HouseEnv::kForward, HouseEnv::kStay);
  EXPECT_NEAR(env_->reward()[0], 1.5f, 0.18f);
}

TEST_F(HouseEnvTest, ArrivalBonusFreezeSuccessAndEarlyEnd) {
  env_->place_agent(0, 0, 8.85, 5.25, 0);  // 0.9 m from the goal
  env_->place_agent(0, 1, 7.85, 5.25, 0);  // 1.9 m
  Step(HouseEnv::kForward, HouseEnv::kForward);
  EXPECT_TRUE(env_->arrived(0, 0));
  EXPECT_FALSE(env_->arrived(0, 1));
  EXPECT_GT(env_->reward()[0], 5.f);  // bonus 5 plus progress
  EXPECT_LT(env_->reward()[0], 5.6f);
  EXPECT_FALSE(env_->done()[0]);
  const int frame = env_->renderer().frame_size();
  EXPECT_EQ(env_->dense_obs()[frame], 1.f);  // arrived flag of agent 0
  std::vector<float> m(env_->episode_metric_names().size());
  env_->episode_metrics(0, m.data());
  EXPECT_EQ(m[0], 0.f);
  EXPECT_FLOAT_EQ(m[2], 0.5f);
  // Arrived agents ignore their actions and get no reward.
  Step(HouseEnv::kLeft, HouseEnv::kForward);
  EXPECT_EQ(env_->heading_index(0, 0), 0);
  EXPECT_EQ(env_->reward()[0], 0.f);
  EXPECT_EQ(env_->alive()[0], 1);
  EXPECT_FALSE(env_->done()[0]);
  Step(HouseEnv::kForward, HouseEnv::kForward);
  EXPECT_TRUE(env_->arrived(0, 1));
  EXPECT_TRUE(env_->done()[0]);
  EXPECT_EQ(env_->steps(0), 3);
  env_->episode_metrics(0, m.data());
  const auto names = env_->episode_metric_names();
  EXPECT_EQ(names[0], "success");
  EXPECT_EQ(names[1], "steps_taken");
  EXPECT_EQ(m[0], 1.f);
  EXPECT_EQ(m[1], 3.f);
  EXPECT_EQ(m[2], 1.f);
  EXPECT_EQ(m[3], 0.f);
}

TEST_F(HouseEnvTest, MaxStepsEndsWithoutSuccess) {
  Make({{"max_steps", "3"}});
  for (int t = 0; t < 3; ++t) {
    EXPECT_FALSE(env_->done()[0]);
    Step(HouseEnv::kStay, HouseEnv::kLeft);
  }
  EXPECT_TRUE(env_->done()[0]);
  std::vector<float> m(env_->episode_metric_names().size());
  env_->episode_metrics(0, m.data());
  EXPECT_EQ(m[0], 0.f);
  EXPECT_EQ(m[1], 3.f);
  EXPECT_NEAR(m[3], 4.0, 0.1);  // both 4 m from the target region
}

TEST_F(HouseEnvTest, ObservationLayout) {
  const EnvSpec& s = env_->spec();
  EXPECT_EQ(s.num_actions, 4);
  EXPECT_EQ(s.dense_dim, 16 * 16 * 3 + 2);
  EXPECT_EQ(s.sparse_slots, 1);
  EXPECT_EQ(s.sparse_dim, kNumCategories);
  EXPECT_EQ(env_->sparse_index()[0], kFireplace);
  EXPECT_EQ(env_->sparse_weight()[0], 1.f);
  std::vector<float> frame(env_->renderer().frame_size());
  env_->render_agent(0, 1, frame.data());
  const float* obs = env_->dense_obs() + s.dense_dim;
  EXPECT_EQ(std::vector<float>(obs, obs + frame.size()), frame);
  int row = 0, col = 0;
  env_->agent_position(0, 1, &row, &col);
  EXPECT_EQ(row, 52);
  EXPECT_EQ(col, 52);
  Make({{"depth", "true"}, {"goal", "fireplace"}});
  EXPECT_EQ(env_->spec().dense_dim, 16 * 16 * 4 + 2);
}

TEST_F(HouseEnvTest, OtherAgentsVisibleOnlyWhenAsked) {
  for (bool show : {false, true}) {
    Make({{"show_agents", show ? "true" : "false"}});
    env_->place_agent(0, 1, 7.25, 5.25, 0);  // 2 m ahead of agent 0
    std::vector<float> frame(env_->renderer().frame_size());
    env_->render_agent(0, 0, frame.data());
    const Rgb p = Pixel(frame, 16, 3, 9, 8);
    // Agent 1 is drawn in pure-ish green.
    EXPECT_EQ(p[1] > 2 * p[0] && p[1] > 2 * p[2], show);
  }
}

// --- the spawn curriculum --------------------------------------------------

std::unique_ptr<HouseEnv> SmallHouses(
    const std::vector<std::pair<std::string, std::string>>& kv) {
  Params p = house_params();
  p.set("width", "8");
  p.set("height", "8");
  for (const auto& [k, v] : kv) p.set(k, v);
  return std::make_unique<HouseEnv>(p, 1);
}

TEST(HouseCurriculumTest, StartsNearTheTargetAndWidensLinearly) {
  auto env = SmallHouses(
      {{"spawn_dist_min", "1.5"}, {"curr_start", "10"}, {"curr_end", "110"}});
  double widest_at_half = 0;
  for (uint64_t seed = 0; seed < 20; ++seed) {
    env->set_epoch(3);
    env->reset(0, seed);
    EXPECT_DOUBLE_EQ(env->spawn_limit(0), 1.5);
    for (int i = 0; i < 4; ++i) {
      EXPECT_LE(env->distance(0, i), 1.5 + 1e-6);
      EXPECT_FALSE(env->arrived(0, i));
    }
    env->set_epoch(60);  // halfway
    env->reset(0, seed);
    const std::vector<int>& cells = env->house(0).spawn_by_dist;
    ASSERT_FALSE(cells.empty());
    const double far = env->house(0).field[cells.back()];
    ASSERT_GT(far, 3.0) << "seed " << seed;
    EXPECT_NEAR(env->spawn_limit(0), 1.5 + 0.5 * (far - 1.5), 1e-9);
    for (int i = 0; i < 4; ++i) {
      EXPECT_LE(env->distance(0, i), env->spawn_limit(0) + 1e-6);
      widest_at_half = std::max(widest_at_half, env->distance(0, i));
    }
  }
  // The limit has really widened, not just been reported.
  EXPECT_GT(widest_at_half, 1.5);
}

TEST(HouseCurriculumTest, LastStageDrawsExactlyAsWithoutACurriculum) {
  auto plain = SmallHouses({});
  auto curr = SmallHouses(
      {{"spawn_dist_min", "1"}, {"curr_start", "0"}, {"curr_end", "50"}});
  EXPECT_GE(plain->spawn_limit(0), kUnreachable);
  curr->set_epoch(0);
  curr->reset(0, 1);
  EXPECT_LT(curr->spawn_limit(0), kUnreachable);
  for (int epoch : {50, std::numeric_limits<int>::max()}) {
    curr->set_epoch(epoch);
    for (uint64_t seed = 0; seed < 5; ++seed) {
      plain->reset(0, seed);
      curr->reset(0, seed);
      EXPECT_GE(curr->spawn_limit(0), kUnreachable);
      for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(plain->pose(0, i).x, curr->pose(0, i).x);
        EXPECT_EQ(plain->pose(0, i).y, curr->pose(0, i).y);
        EXPECT_EQ(plain->heading_index(0, i), curr->heading_index(0, i));
      }
      const float* a = plain->dense_obs();
      const float* b = curr->dense_obs();
      const size_t n = 4 * static_cast<size_t>(plain->spec().dense_dim);
      EXPECT_EQ(std::vector<float>(a, a + n), std::vector<float>(b, b + n));
    }
  }
}

TEST(HouseParamsTest, BadValuesAreInputErrorsNamingTheKey) {
  auto expect_error = [](const std::string& key, const std::string& value,
                         const std::string& mention) {
    Params p = house_params();
    try {
      p.set(key, value);
      make_env("house", p, 1);
      ADD_FAILURE() << key << "=" << value << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(mention), std::string::npos)
          << e.what();
    }
  };
  expect_error("goal", "unicorn", "unicorn");
  expect_error("width", "4", "width");
  expect_error("hfov", "200", "hfov");
  expect_error("num_agents", "0", "num_agents");
  expect_error("arrive_dist", "-1", "arrive_dist");
  // A curriculum needs a length.
  try {
    Params p = house_params();
    p.set("spawn_dist_min", "2");
    p.set("curr_start", "5");
    make_env("house", p, 1);
    ADD_FAILURE() << "a spawn curriculum without curr_end was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("curr_end"), std::string::npos)
        << e.what();
  }
  expect_error("depth", "maybe", "depth");
  expect_error("spawn_dist_min", "0", "spawn_dist_min");
  expect_error("spawn_dist_min", "-0.5", "-1 (no curriculum)");
}

TEST(HouseParamsTest, RegisteredAndSpawnsOutsideTheTarget) {
  Params p = house_params();
  p.set("width", "16");
  p.set("height", "16");
  auto env = make_env("house", p, 2);
  EXPECT_EQ(env->spec().name, "house");
  EXPECT_EQ(env->spec().max_agents, 4);
  EXPECT_EQ(env->spec().max_steps, 500);
  auto* h = dynamic_cast<HouseEnv*>(env.get());
  ASSERT_NE(h, nullptr);
  for (uint64_t seed = 0; seed < 10; ++seed) {
    h->reset(1, seed);
    for (int i = 0; i < 4; ++i) {
      EXPECT_FALSE(h->arrived(1, i));
      EXPECT_GT(h->distance(1, i), 0.0);
      const Pose ps = h->pose(1, i);
      EXPECT_TRUE(h->house(1).layout.disc_free(ps.x, ps.y, 0.15));
    }
  }
}

}  // namespace
}  // namespace tarmac
