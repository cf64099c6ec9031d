#include "tarmac/eval/interpret_strip.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "tarmac/util/params.h"
#include "tarmac/viz/agent_glyphs.h"
#include "tarmac/viz/font.h"
#include "tarmac/viz/scene.h"

namespace tarmac {
namespace {

constexpr int kPad = 16;
constexpr int kGap = 12;
constexpr int kTitle = 24;    // title line height at scale 2
constexpr int kCaption = 22;  // panel caption line height
constexpr viz::Color kText{30, 30, 30, 255};
constexpr viz::Color kSuccess{30, 140, 40, 255};
constexpr viz::Color kFail{210, 30, 30, 255};

int drawn_round(const Replay& replay, const StripOptions& options) {
  const int rounds = replay.header.rounds;
  if (rounds == 0) return -1;
  const int round = options.round < 0 ? rounds - 1 : options.round;
  if (round >= rounds) {
    throw InputError("--round " + std::to_string(options.round) +
                     ": the replay has " + std::to_string(rounds) +
                     " communication round(s), numbered from 0");
  }
  return round;
}

std::string outcome(const Replay& replay) {
  if (!replay.footer.success) return "";
  return *replay.footer.success ? "SUCCESS" : "FAIL";
}

}  // namespace

std::vector<int> strip_steps(int steps, int frames) {
  std::vector<int> out;
  if (steps <= 0 || frames <= 0) return out;
  if (frames == 1) return {0};
  if (steps <= frames) {
    for (int t = 0; t < steps; ++t) out.push_back(t);
    return out;
  }
  for (int k = 0; k < frames; ++k) {
    const int t = static_cast<int>(
        std::lround(static_cast<double>(k) * (steps - 1) / (frames - 1)));
    if (out.empty() || out.back() != t) out.push_back(t);
  }
  return out;
}

int pick_strip_episode(const std::vector<Replay>& replays, int agents) {
  int first = -1;
  for (size_t k = 0; k < replays.size(); ++k) {
    const ReplayHeader& h = replays[k].header;
    if (h.env_name != "shapes") {
      throw InputError("figure shapes_strip needs SHAPES replays, not '" +
                       h.env_name + "'");
    }
    if (h.max_agents != agents || replays[k].steps.empty()) continue;
    if (replays[k].footer.success.value_or(false)) return static_cast<int>(k);
    if (first < 0) first = static_cast<int>(k);
  }
  if (first < 0) {
    throw InputError("figure shapes_strip: no replay has " +
                     std::to_string(agents) + " agents");
  }
  return first;
}

nlohmann::json shapes_strip_json(const Replay& replay,
                                 const StripOptions& options) {
  const int round = drawn_round(replay, options);
  nlohmann::json j;
  j["figure"] = kShapesStripFigure;
  j["paper"] = "Figure 2";
  j["episode"] = replay.header.episode;
  j["seed"] = replay.header.seed;
  j["checkpoint"] = replay.header.checkpoint;
  j["steps"] = replay.steps.size();
  j["success"] = replay.footer.success ? nlohmann::json(*replay.footer.success)
                                       : nlohmann::json(nullptr);
  j["round"] = round;
  j["threshold"] = options.threshold;
  nlohmann::json panels = nlohmann::json::array();
  for (int t :
       strip_steps(static_cast<int>(replay.steps.size()), options.frames)) {
    const ReplayStep& step = replay.steps[t];
    nlohmann::json agents = nlohmann::json::array();
    for (int id : step.attention_ids) {
      const ReplayAgent& a = step.agents[id];
      nlohmann::json aj = {{"id", id},
                           {"pos", {a.row, a.col}},
                           {"goal", a.goal},
                           {"action", replay.header.action_names[a.action]}};
      if (a.observation.is_object() && a.observation.contains("on_goal"))
        aj["on_goal"] = a.observation["on_goal"];
      if (a.gate) aj["gate"] = *a.gate;
      agents.push_back(std::move(aj));
    }
    nlohmann::json panel = {
        {"t", t}, {"attention_ids", step.attention_ids}, {"agents", agents}};
    panel["attention"] = round >= 0 ? nlohmann::json(step.attention[round])
                                    : nlohmann::json::array();
    panels.push_back(std::move(panel));
  }
  j["panels"] = std::move(panels);
  return j;
}

viz::Image render_shapes_strip(const Replay& replay,
                               const StripOptions& options) {
  using viz::Point;
  const ReplayHeader& h = replay.header;
  const int round = drawn_round(replay, options);
  if (options.cell < 4 || options.cell > 64) {
    throw InputError("strip cell size " + std::to_string(options.cell) +
                     ": must be between 4 and 64 pixels");
  }
  const std::unique_ptr<viz::SceneDrawer> scene = viz::make_scene_drawer(h);
  const std::vector<int> steps =
      strip_steps(static_cast<int>(replay.steps.size()), options.frames);
  const int panel_w = h.cols * options.cell, panel_h = h.rows * options.cell;
  const int n = static_cast<int>(steps.size());
  const int top = kPad + kTitle + 8;
  const int key_y = top + kCaption + panel_h + kGap;
  const int width =
      std::max(2 * kPad + n * panel_w + (n - 1) * kGap, 2 * kPad + 600);
  const int height = key_y + kCaption * ((h.max_agents + 3) / 4) + kPad;
  viz::Image image(width, height, viz::kWhite);
  const std::string result = outcome(replay);
  viz::draw_text(image, kPad, kPad,
                 scene->title() + "  " + h.comm + "  episode " +
                     std::to_string(h.episode) + "  arrows: attention > " +
                     std::to_string(options.threshold).substr(0, 4) +
                     ", sender -> receiver",
                 kText, 2);
  if (!result.empty()) {
    viz::draw_text(image, width - kPad - viz::text_width(result, 2), kPad,
                   result, result == "SUCCESS" ? kSuccess : kFail, 2);
  }
  const double radius = std::max(4.0, 0.9 * options.cell);
  for (int p = 0; p < n; ++p) {
    const ReplayStep& step = replay.steps[steps[p]];
    const int x0 = kPad + p * (panel_w + kGap);
    viz::draw_text(image, x0, top, "t = " + std::to_string(step.t), kText, 2);
    const viz::GridFrame grid{x0, top + kCaption, options.cell, h.rows, h.cols};
    scene->draw_map(image, grid);
    std::vector<Point> centers(h.max_agents);
    for (int id : step.attention_ids) {
      centers[id] = grid.center(step.agents[id].row, step.agents[id].col);
    }
    if (round >= 0) {
      std::vector<std::tuple<double, int, int>> arrows;
      const auto& matrix = step.attention[round];
      for (size_t a = 0; a < matrix.size(); ++a) {
        for (size_t b = 0; b < matrix[a].size(); ++b) {
          const int sender = step.attention_ids[b];
          if (a == b || step.agents[sender].gate_open == false) continue;
          if (matrix[a][b] > options.threshold) {
            arrows.emplace_back(matrix[a][b], sender, step.attention_ids[a]);
          }
        }
      }
      std::sort(arrows.begin(), arrows.end());  // strongest on top
      image.set_clip(grid.x0, grid.y0, grid.x0 + panel_w, grid.y0 + panel_h);
      for (const auto& [weight, sender, receiver] : arrows) {
        const auto path = viz::attention_arrow_path(
            centers[sender], centers[receiver], radius + 1);
        if (!path.empty()) {
          viz::draw_attention_arrow(image, path, weight, options.cell / 12.0);
        }
      }
      image.reset_clip();
    }
    for (int id : step.attention_ids) {
      viz::draw_agent(image, centers[id], radius, id, step.agents[id].action,
                      1);
    }
  }
  // Key: agent colour, id and goal.
  for (int i = 0; i < h.max_agents; ++i) {
    const int x = kPad + (i % 4) * 160, y = key_y + (i / 4) * kCaption;
    image.fill_circle(x + 7, y + 7, 7, viz::agent_color(i));
    std::string goal;
    for (const ReplayStep& s : replay.steps) {
      if (s.agents[i].alive) {
        goal = s.agents[i].goal;
        break;
      }
    }
    viz::draw_text(image, x + 20, y, std::to_string(i) + ": " + goal, kText, 2);
  }
  return image;
}

}  // namespace tarmac
