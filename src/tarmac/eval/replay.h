// Replays: what happened in one evaluation episode, step by step, so that it
// can be re-rendered or analysed without the model (paper Figure 4 is drawn
// from them). A replay file is JSON lines: a header object, one object per
// step, and a footer object; docs/replay_format.md documents every field.
//
// Step t is the decision at time t: positions and observations are those the
// agents acted on, the attention is the one computed from their states at t
// (and read as messages at t + 1), and rewards and collisions are those the
// step's actions caused. The footer holds the positions after the last step.
#ifndef TARMAC_EVAL_REPLAY_H_
#define TARMAC_EVAL_REPLAY_H_

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace tarmac {

// Version written into and required from the header's "version" field.
inline constexpr int kReplaySchemaVersion = 1;

// Value of the header's "schema" field.
inline constexpr char kReplaySchemaName[] = "tarmac-replay";

// Static information about the episode: environment, map, model and seeds.
struct ReplayHeader {
  std::string env_name;
  std::map<std::string, std::string> env_params;  // resolved values, as text
  int rows = 0;  // map size in grid cells (positions are [row, col])
  int cols = 0;
  int max_agents = 0;  // agent slots N_max
  int max_steps = 0;
  std::vector<std::string> action_names;
  nlohmann::json scene;  // environment-specific map data for drawing
  std::string comm;      // none | mean | commnet | tarmac
  int rounds = 0;        // communication rounds (weights matrices per step)
  // next_step or same_step (models/policy.h, PolicyOptions::same_step_rounds):
  // with same_step the first rounds - 1 matrices are heard within the step.
  std::string round_timing = "next_step";
  std::string checkpoint;
  uint64_t seed = 0;  // evaluation seed
  int episode = 0;    // evaluation episode index under `seed`
  bool greedy = false;
};

// One agent slot at one step.
struct ReplayAgent {
  bool alive = false;    // acts at this step
  bool spawned = false;  // a new agent entered the slot just before the step
  int row = -1;          // grid position, -1 when not alive
  int col = -1;
  int action = -1;             // -1 when not alive
  std::vector<double> probs;   // pi(a | history) over all actions
  std::optional<double> gate;  // IC3Net communication gate, when the model has
                               // one
  // The gate the agent sampled at this step (true: its message is sent), when
  // the model has one; absent in replays written before it was recorded.
  std::optional<bool> gate_open;
  double reward = 0;           // reward of this step's action
  nlohmann::json observation;  // environment-specific summary (null: none)
  std::string goal;            // short goal description ("" when none)
};

// One decision step.
struct ReplayStep {
  int t = 0;
  int n_active = 0;   // alive agents
  double reward = 0;  // sum of all slots' rewards for the step
  // Collision events caused by the step (the environment's "collisions"
  // metric, > 0 is the collision flag); empty if it reports none.
  std::optional<int> collisions;
  std::vector<ReplayAgent> agents;  // all max_agents slots, by slot id
  // Alive agent ids in ascending order: the rows (receivers) and columns
  // (senders) of every attention matrix.
  std::vector<int> attention_ids;
  // attention[round][a][b]: weight receiver attention_ids[a] gives sender
  // attention_ids[b] (rows sum to 1); no rounds without communication.
  std::vector<std::vector<std::vector<double>>> attention;
};

// How the episode ended.
struct ReplayFooter {
  int steps = 0;
  std::optional<bool> success;  // the environment's "success" metric, if any
  double total_reward = 0;      // sum over agents and steps
  std::map<std::string, double> metrics;  // every per-episode metric
  // Position of every slot after the last step ([-1, -1]: not in play).
  std::vector<std::pair<int, int>> final_positions;
};

// A whole recorded episode.
struct Replay {
  ReplayHeader header;
  std::vector<ReplayStep> steps;
  ReplayFooter footer;
};

// Index of action `name` in the header's action list, or -1.
int replay_action_index(const ReplayHeader& header, const std::string& name);

// The JSON lines of `replay` (header, steps, footer), each ending in '\n';
// probabilities, weights and rewards are rounded to 4 decimals.
std::string replay_to_jsonl(const Replay& replay);

// Parses JSON lines produced by replay_to_jsonl(); throws InputError naming
// `origin` and the 1-based line for malformed JSON, missing or mistyped
// fields, a wrong schema version or a missing footer.
Replay replay_from_jsonl(const std::string& text, const std::string& origin);

// Writes `replay` to `path` (InputError if the file cannot be written).
void write_replay_file(const std::string& path, const Replay& replay);

// Reads the replay file at `path` (InputError if missing or malformed).
Replay read_replay_file(const std::string& path);

// File name of episode `index` in a replay directory: "episode_0007.jsonl".
std::string replay_file_name(int index);

// The replay files (episode_*.jsonl) of directory `dir`, sorted by name;
// throws InputError if `dir` is not a directory or holds none.
std::vector<std::string> list_replay_files(const std::string& dir);

}  // namespace tarmac

#endif  // TARMAC_EVAL_REPLAY_H_
