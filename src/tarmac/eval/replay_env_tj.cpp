#include <string>

#include "tarmac/envs/traffic_junction.h"
#include "tarmac/eval/replay_env.h"

namespace tarmac {
namespace {

char cell_code(const TjLayout& layout, int row, int col) {
  if (layout.road_index(row, col) < 0) return '.';
  if (layout.is_junction(row, col)) return 'J';
  const uint8_t dirs = layout.lane_dirs(row, col);
  static constexpr char kCodes[4] = {'N', 'E', 'S', 'W'};
  for (int d = 0; d < 4; ++d) {
    if (dirs & (1 << d)) return kCodes[d];
  }
  return '.';
}

// Direction of the move from cell a to the adjacent cell b.
int move_dir(const TjCell& a, const TjCell& b) {
  if (b.row < a.row) return kTjNorth;
  if (b.col > a.col) return kTjEast;
  if (b.row > a.row) return kTjSouth;
  return kTjWest;
}

class TrafficJunctionReplayAdapter : public ReplayEnvAdapter {
 public:
  std::vector<std::string> action_names(const BatchedEnv&) const override {
    return {"gas", "brake"};
  }

  void map_size(const BatchedEnv& env, int* rows, int* cols) const override {
    *rows = *cols = tj(env).layout().size();
  }

  nlohmann::json scene(const BatchedEnv& env) const override {
    const TjLayout& layout = tj(env).layout();
    std::vector<std::string> cells(layout.size(),
                                   std::string(layout.size(), '.'));
    for (int r = 0; r < layout.size(); ++r) {
      for (int c = 0; c < layout.size(); ++c)
        cells[r][c] = cell_code(layout, r, c);
    }
    nlohmann::json entries = nlohmann::json::array();
    for (int k = 0; k < layout.num_entries(); ++k) {
      entries.push_back({layout.entry(k).row, layout.entry(k).col});
    }
    return {{"difficulty", tj_difficulty_name(layout.difficulty())},
            {"cells", cells},
            {"entries", entries}};
  }

  nlohmann::json observation_summary(const BatchedEnv& env, int e,
                                     int i) const override {
    const TrafficJunctionEnv& t = tj(env);
    return {{"route", t.car_route(e, i)},
            {"route_pos", t.car_route_position(e, i)}};
  }

  std::string goal(const BatchedEnv& env, int e, int i) const override {
    const TrafficJunctionEnv& t = tj(env);
    const int route = t.car_route(e, i);
    if (route < 0) return "";
    const std::vector<TjCell>& cells = t.layout().route(route);
    std::string turns;
    for (size_t k = 2; k < cells.size(); ++k) {
      const int before = move_dir(cells[k - 2], cells[k - 1]);
      const int after = move_dir(cells[k - 1], cells[k]);
      // Directions are clockwise: +1 is a right turn, +3 a left turn.
      if (after == (before + 1) % 4) turns += 'R';
      if (after == (before + 3) % 4) turns += 'L';
    }
    return turns.empty() ? "S" : turns;
  }

 private:
  static const TrafficJunctionEnv& tj(const BatchedEnv& env) {
    return dynamic_cast<const TrafficJunctionEnv&>(env);
  }
};

}  // namespace

std::unique_ptr<ReplayEnvAdapter> make_traffic_junction_replay_adapter() {
  return std::make_unique<TrafficJunctionReplayAdapter>();
}

}  // namespace tarmac
