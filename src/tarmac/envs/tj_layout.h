// Road grids and car routes of the Traffic Junction task (Sukhbaatar et al.
// 2016, as implemented in IC3Net's ic3net-envs), in its three presets:
//   easy   7x7,   two one-way roads crossing at one cell, 2 entries, 2 routes
//   (straight only); medium 14x14, one two-lane road per axis, one 2x2
//   junction, 4 entries, 12 routes; hard   18x18, two two-lane roads per axis,
//   four 2x2 junctions, 8 entries, 56 routes.
// Traffic drives on the right. A route starts at its entry cell on the grid
// border and ends at the border cell where it leaves the grid; a car gassing on
// that last cell leaves the grid. Entry order: easy (0,3) (3,0); medium (0,6)
// (7,0) (13,7) (6,13); hard (0,4) (0,12) (5,0) (13,0) (17,5) (17,13) (4,17)
// (12,17). Routes are numbered entry-major; within an entry by the decision at
// the first junction met (straight, right, left), then, if the route meets a
// second junction, by the decision there (straight, right, left); later
// junctions are crossed straight.
#ifndef TARMAC_ENVS_TJ_LAYOUT_H_
#define TARMAC_ENVS_TJ_LAYOUT_H_

#include <cstdint>
#include <string>
#include <vector>

namespace tarmac {

// Preset of the Traffic Junction task.
enum class TjDifficulty { kEasy, kMedium, kHard };

// Parses "easy", "medium" or "hard"; throws InputError naming the key
// `difficulty` otherwise.
TjDifficulty parse_tj_difficulty(const std::string& name);

// Lower-case name of a preset ("easy", "medium", "hard").
const char* tj_difficulty_name(TjDifficulty difficulty);

// Default episode settings of a preset (grid size is fixed by the layout).
struct TjPreset {
  int grid_size;    // h == w
  int max_agents;   // N_max
  double p_arrive;  // per-entry arrival probability per step
  int vision;       // observation radius
  int max_steps;    // episode length
};

// The preset table: easy 7/5/0.30/1/20, medium 14/10/0.20/1/40, hard
// 18/20/0.05/1/80.
TjPreset tj_preset(TjDifficulty difficulty);

// A grid cell.
struct TjCell {
  int row = 0;
  int col = 0;
  bool operator==(const TjCell& o) const {
    return row == o.row && col == o.col;
  }
  bool operator!=(const TjCell& o) const { return !(*this == o); }
};

// Driving directions, clockwise, so that turning right is +1 and turning left
// is +3 (mod 4).
enum TjDir : int { kTjNorth = 0, kTjEast = 1, kTjSouth = 2, kTjWest = 3 };

// Row and column step of a direction.
inline int tj_drow(int dir) {
  return dir == kTjSouth ? 1 : (dir == kTjNorth ? -1 : 0);
}
inline int tj_dcol(int dir) {
  return dir == kTjEast ? 1 : (dir == kTjWest ? -1 : 0);
}

// Immutable road grid plus the enumerated routes of one preset.
class TjLayout {
 public:
  // Builds the layout of `difficulty` and enumerates its routes.
  explicit TjLayout(TjDifficulty difficulty);

  TjDifficulty difficulty() const { return difficulty_; }
  // Grid side length (the grid is square).
  int size() const { return size_; }
  bool in_grid(int row, int col) const {
    return row >= 0 && col >= 0 && row < size_ && col < size_;
  }

  // Number of road cells R (easy 13, medium 52, hard 128).
  int num_road_cells() const { return num_road_cells_; }
  // Index 0..R-1 of a road cell in row-major order, or -1 for an off-road or
  // off-grid cell.
  int road_index(int row, int col) const {
    return in_grid(row, col) ? road_index_[row * size_ + col] : -1;
  }
  // Bit mask (1 << TjDir) of the lane directions through a cell; 0 off-road.
  // Junction cells carry one horizontal and one vertical direction.
  uint8_t lane_dirs(int row, int col) const {
    return in_grid(row, col) ? lane_dirs_[row * size_ + col] : 0;
  }
  // True for cells where a horizontal and a vertical lane cross.
  bool is_junction(int row, int col) const;

  // Entry points, in the preset's fixed order, and the direction cars drive
  // when entering.
  int num_entries() const { return static_cast<int>(entries_.size()); }
  TjCell entry(int k) const { return entries_[k]; }
  int entry_dir(int k) const { return entry_dirs_[k]; }
  // Routes of entry k are ids first_route(k) .. first_route(k) +
  // routes_of_entry(k) - 1.
  int first_route(int k) const { return entry_first_route_[k]; }
  int routes_of_entry(int k) const {
    return entry_first_route_[k + 1] - entry_first_route_[k];
  }

  // Routes, entry-major; each lists its cells from the entry cell to the exit
  // border cell.
  int num_routes() const { return static_cast<int>(routes_.size()); }
  const std::vector<TjCell>& route(int id) const { return routes_[id]; }
  // Entry index of route `id`.
  int route_entry(int id) const { return route_entry_[id]; }

 private:
  // A straight one-way lane along a whole row (horizontal) or column.
  struct Lane {
    bool horizontal;
    int index;
    int dir;
  };
  void build(const std::vector<Lane>& lanes,
             const std::vector<int>& entry_lanes, bool allow_turns);
  std::vector<TjCell> drive(int entry, int d1, int d2, bool allow_turns,
                            int* junctions) const;

  TjDifficulty difficulty_;
  int size_ = 0;
  int num_road_cells_ = 0;
  std::vector<int> road_index_;     // [size*size]
  std::vector<uint8_t> lane_dirs_;  // [size*size]
  std::vector<TjCell> entries_;
  std::vector<int> entry_dirs_;
  std::vector<int> entry_first_route_;  // [num_entries + 1]
  std::vector<std::vector<TjCell>> routes_;
  std::vector<int> route_entry_;
};

}  // namespace tarmac

#endif  // TARMAC_ENVS_TJ_LAYOUT_H_
