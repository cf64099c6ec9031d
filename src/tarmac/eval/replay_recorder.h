// Records replays of evaluation episodes: runs a policy exactly as evaluate()
// does (same episode seeds, same action sampling) and captures, per step, every
// agent's position, observation summary, action and action probabilities, and
// the communication weights of every round.
#ifndef TARMAC_EVAL_REPLAY_RECORDER_H_
#define TARMAC_EVAL_REPLAY_RECORDER_H_

#include <cstdint>
#include <functional>
#include <string>

#include "tarmac/eval/replay.h"
#include "tarmac/models/policy.h"
#include "tarmac/train/config.h"

namespace tarmac {

// Which episodes to record and how.
struct ReplayRecordOptions {
  int episodes = 10;       // evaluation episodes 0 .. episodes - 1
  uint64_t seed = 12345;   // evaluation seed (as `tarmac eval --seed`)
  bool greedy = false;     // most likely action instead of sampling
  int num_envs = 100;      // episodes stepped together (no effect on results)
  std::string checkpoint;  // written into the headers
};

// Number of weight matrices per step a policy returns (tarmac, ic3net_tarmac,
// and every kind with same-step rounds: its rounds; otherwise mean, commnet,
// ic3net: 1, uniform mixing; none: 0).
int comm_weight_rounds(const PolicyOptions& policy);

// Plays the episodes with `policy` (built from `config`) without gradients and
// hands each replay to `sink` in episode order. Episode k is evaluation
// episode k of evaluate() with the same seed and greedy flag: same actions,
// rewards and metrics. Throws InputError if the environment has no replay
// adapter.
void record_replays(Policy& policy, const Config& config,
                    const ReplayRecordOptions& options,
                    const std::function<void(const Replay&)>& sink);

}  // namespace tarmac

#endif  // TARMAC_EVAL_REPLAY_RECORDER_H_
