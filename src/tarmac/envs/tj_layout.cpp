#include "tarmac/envs/tj_layout.h"

#include <stdexcept>

#include "tarmac/util/params.h"

namespace tarmac {
namespace {

// Decisions at a junction, in route-enumeration order.
constexpr int kStraight = 0;
constexpr int kRight = 1;
constexpr int kLeft = 2;
constexpr int kNumDecisions = 3;

}  // namespace

TjDifficulty parse_tj_difficulty(const std::string& name) {
  if (name == "easy") return TjDifficulty::kEasy;
  if (name == "medium") return TjDifficulty::kMedium;
  if (name == "hard") return TjDifficulty::kHard;
  throw InputError("bad value '" + name +
                   "' for traffic_junction key 'difficulty': expected one of: "
                   "easy, medium, hard");
}

const char* tj_difficulty_name(TjDifficulty difficulty) {
  switch (difficulty) {
    case TjDifficulty::kEasy:
      return "easy";
    case TjDifficulty::kMedium:
      return "medium";
    case TjDifficulty::kHard:
      return "hard";
  }
  return "?";
}

TjPreset tj_preset(TjDifficulty difficulty) {
  switch (difficulty) {
    case TjDifficulty::kEasy:
      return {7, 5, 0.30, 1, 20};
    case TjDifficulty::kMedium:
      return {14, 10, 0.20, 1, 40};
    case TjDifficulty::kHard:
      return {18, 20, 0.05, 1, 80};
  }
  return {7, 5, 0.30, 1, 20};
}

TjLayout::TjLayout(TjDifficulty difficulty) : difficulty_(difficulty) {
  size_ = tj_preset(difficulty).grid_size;
  switch (difficulty) {
    case TjDifficulty::kEasy: {
      const int m = size_ / 2;
      build({{false, m, kTjSouth}, {true, m, kTjEast}}, {0, 1},
            /*allow_turns=*/false);
      break;
    }
    case TjDifficulty::kMedium: {
      // Lanes: col 6 south, row 7 east, col 7 north, row 6 west; entries top,
      // left, bottom, right.
      build({{false, 6, kTjSouth},
             {true, 7, kTjEast},
             {false, 7, kTjNorth},
             {true, 6, kTjWest}},
            {0, 1, 2, 3}, /*allow_turns=*/true);
      break;
    }
    case TjDifficulty::kHard: {
      build({{false, 4, kTjSouth},
             {false, 12, kTjSouth},
             {true, 5, kTjEast},
             {true, 13, kTjEast},
             {false, 5, kTjNorth},
             {false, 13, kTjNorth},
             {true, 4, kTjWest},
             {true, 12, kTjWest}},
            {0, 1, 2, 3, 4, 5, 6, 7}, /*allow_turns=*/true);
      break;
    }
  }
}

bool TjLayout::is_junction(int row, int col) const {
  const uint8_t d = lane_dirs(row, col);
  const uint8_t horizontal = (1 << kTjEast) | (1 << kTjWest);
  const uint8_t vertical = (1 << kTjNorth) | (1 << kTjSouth);
  return (d & horizontal) && (d & vertical);
}

void TjLayout::build(const std::vector<Lane>& lanes,
                     const std::vector<int>& entry_lanes, bool allow_turns) {
  const int n = size_;
  lane_dirs_.assign(n * n, 0);
  for (const Lane& lane : lanes) {
    for (int k = 0; k < n; ++k) {
      const int row = lane.horizontal ? lane.index : k;
      const int col = lane.horizontal ? k : lane.index;
      lane_dirs_[row * n + col] |= static_cast<uint8_t>(1 << lane.dir);
    }
  }
  road_index_.assign(n * n, -1);
  num_road_cells_ = 0;
  for (int i = 0; i < n * n; ++i) {
    if (lane_dirs_[i]) road_index_[i] = num_road_cells_++;
  }

  for (int lane_id : entry_lanes) {
    const Lane& lane = lanes[lane_id];
    TjCell cell;
    // The entry is the border cell the lane comes from.
    if (lane.horizontal) {
      cell = {lane.index, lane.dir == kTjEast ? 0 : n - 1};
    } else {
      cell = {lane.dir == kTjSouth ? 0 : n - 1, lane.index};
    }
    entries_.push_back(cell);
    entry_dirs_.push_back(lane.dir);
  }

  entry_first_route_.assign(1, 0);
  for (int k = 0; k < num_entries(); ++k) {
    const int d1_count = allow_turns ? kNumDecisions : 1;
    for (int d1 = 0; d1 < d1_count; ++d1) {
      int junctions = 0;
      std::vector<TjCell> first =
          drive(k, d1, kStraight, allow_turns, &junctions);
      if (junctions < 2) {
        routes_.push_back(std::move(first));
        route_entry_.push_back(k);
        continue;
      }
      for (int d2 = 0; d2 < kNumDecisions; ++d2) {
        routes_.push_back(drive(k, d1, d2, allow_turns, &junctions));
        route_entry_.push_back(k);
      }
    }
    entry_first_route_.push_back(num_routes());
  }
}

// Drives from entry `entry`, taking decision d1 at the first junction met, d2
// at the second and going straight through any later one, until the next move
// would leave the grid.
std::vector<TjCell> TjLayout::drive(int entry, int d1, int d2, bool allow_turns,
                                    int* junctions) const {
  const int n = size_;
  std::vector<TjCell> cells;
  std::vector<uint8_t> visited(n * n, 0);
  TjCell pos = entries_[entry];
  int dir = entry_dirs_[entry];
  bool prev_in_junction = false;
  bool turn_left_next = false;
  *junctions = 0;
  cells.push_back(pos);
  visited[pos.row * n + pos.col] = 1;
  for (;;) {
    const bool in_junction = is_junction(pos.row, pos.col);
    if (allow_turns && in_junction && !prev_in_junction) {
      const int decision =
          *junctions == 0 ? d1 : (*junctions == 1 ? d2 : kStraight);
      ++*junctions;
      // Right-hand traffic on a 2x2 junction: a right turn leaves from the
      // first junction cell; a left turn crosses one cell straight first, then
      // turns inside the junction.
      if (decision == kRight) dir = (dir + 1) % 4;
      if (decision == kLeft) turn_left_next = true;
    } else if (turn_left_next) {
      dir = (dir + 3) % 4;
      turn_left_next = false;
    }
    const TjCell next{pos.row + tj_drow(dir), pos.col + tj_dcol(dir)};
    if (!in_grid(next.row, next.col)) break;
    // A layout bug (wrong lane direction or a loop) must never produce a
    // silently odd route.
    if (!(lane_dirs(next.row, next.col) & (1 << dir))) {
      throw std::logic_error("traffic junction route leaves its lane");
    }
    if (visited[next.row * n + next.col]) {
      throw std::logic_error("traffic junction route revisits a cell");
    }
    visited[next.row * n + next.col] = 1;
    cells.push_back(next);
    prev_in_junction = in_junction;
    pos = next;
  }
  return cells;
}

}  // namespace tarmac
