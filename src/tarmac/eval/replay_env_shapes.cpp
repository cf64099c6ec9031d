#include <cmath>
#include <cstdio>
#include <string>

#include "tarmac/envs/shapes.h"
#include "tarmac/eval/replay_env.h"

namespace tarmac {
namespace {

class ShapesReplayAdapter : public ReplayEnvAdapter {
 public:
  std::vector<std::string> action_names(const BatchedEnv&) const override {
    return {"up", "down", "left", "right", "stay"};
  }

  void map_size(const BatchedEnv& env, int* rows, int* cols) const override {
    *rows = *cols = shapes(env).layout().size;
  }

  // Without an episode there is no image: only the parts every episode
  // shares.
  nlohmann::json scene(const BatchedEnv& env) const override {
    const ShapesEnv& s = shapes(env);
    nlohmann::json goals = nlohmann::json::array();
    for (int i = 0; i < s.spec().max_agents; ++i)
      goals.push_back(s.agent_goal(i).to_string());
    return {{"size", s.layout().size},
            {"cells", s.layout().cells},
            {"step_size", s.step_size()},
            {"goals", goals}};
  }

  nlohmann::json episode_scene(const BatchedEnv& env, int e) const override {
    const ShapesImage& image = shapes(env).image(e);
    nlohmann::json j = scene(env);
    // Hex text keeps a 30 x 30 image to 30 short strings; 8 bits per channel
    // is what the frames can show anyway.
    std::vector<std::string> rows;
    for (int r = 0; r < image.size(); ++r) {
      std::string row;
      for (int c = 0; c < image.size(); ++c) {
        for (int ch = 0; ch < 3; ++ch) {
          char hex[3];
          const long v = std::lround(image.pixel(r, c, ch) * 255.0);
          std::snprintf(hex, sizeof(hex), "%02lx", v);
          row += hex;
        }
      }
      rows.push_back(std::move(row));
    }
    j["image"] = rows;
    nlohmann::json list = nlohmann::json::array();
    for (const Shape& sh : image.shapes()) {
      list.push_back({{"cell", {sh.cell_row, sh.cell_col}},
                      {"kind", shape_kind_name(sh.kind)},
                      {"color", shape_color_name(sh.color)},
                      {"size", shape_size_name(sh.size)}});
    }
    j["shapes"] = list;
    return j;
  }

  nlohmann::json observation_summary(const BatchedEnv& env, int e,
                                     int i) const override {
    return {{"on_goal", shapes(env).on_goal(e, i)}};
  }

  std::string goal(const BatchedEnv& env, int, int i) const override {
    return shapes(env).agent_goal(i).to_string();
  }

 private:
  static const ShapesEnv& shapes(const BatchedEnv& env) {
    return dynamic_cast<const ShapesEnv&>(env);
  }
};

}  // namespace

std::unique_ptr<ReplayEnvAdapter> make_shapes_replay_adapter() {
  return std::make_unique<ShapesReplayAdapter>();
}

}  // namespace tarmac
