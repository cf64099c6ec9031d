// The batched environment interface that every tarmac environment implements
// and that models and trainers see (envpool style). One object simulates E
// independent environments, each with up to N_max agents, in fixed-shape
// contiguous buffers laid out [env][agent][feature]. Agents that are not in
// play are marked in an alive mask; their observations are zero and their
// actions ignored.
//
// Observations are the concatenation of a dense part (`dense_dim` floats) and a
// sparse part, a vector of `sparse_dim` entries given as `sparse_slots` (index,
// weight) pairs per agent (unused slots carry weight 0). Sparse one-hots stay
// sparse all the way into the encoder, which gathers embedding rows instead of
// multiplying a mostly-zero dense vector.
//
// Environments never depend on LibTorch.
#ifndef TARMAC_ENVS_ENV_H_
#define TARMAC_ENVS_ENV_H_

#include <cstdint>
#include <string>
#include <vector>

namespace tarmac {

// Static shape of a batched environment.
struct EnvSpec {
  std::string name;      // registry name, e.g. "traffic_junction"
  int num_envs = 0;      // E
  int max_agents = 0;    // N_max
  int num_actions = 0;   // size of every agent's discrete action space
  int dense_dim = 0;     // dense observation features per agent
  int sparse_slots = 0;  // (index, weight) pairs per agent
  int sparse_dim = 0;    // size of the sparse part of the observation vector
  int max_steps = 0;     // episode length limit
  // Full observation size: dense_dim + sparse_dim.
  int obs_dim() const { return dense_dim + sparse_dim; }
};

// A batch of E environments stepped in lockstep.
class BatchedEnv {
 public:
  virtual ~BatchedEnv() = default;

  // Shape of this batch.
  virtual const EnvSpec& spec() const = 0;

  // Starts a new episode in environment `e`, seeded by `seed`: the same seed
  // always gives the same episode for the same actions, whatever happens in the
  // other environments.
  virtual void reset(int e, uint64_t seed) = 0;

  // Applies `actions` (E*N_max ints, one per agent slot; entries of inactive
  // agents and of finished environments are ignored) and advances every
  // unfinished environment by one step; finished environments are left
  // untouched. An action outside 0 .. num_actions - 1 of an agent that acts
  // throws std::out_of_range before any environment has changed. After the
  // step, the reward of a slot that is not alive is 0.
  virtual void step(const int32_t* actions) = 0;

  // Curriculum hook: called by the trainer at the start of each epoch (default:
  // nothing).
  virtual void set_epoch(int /*epoch*/) {}

  // Buffers of the current state, valid until the next reset or step.
  const float* dense_obs() const {
    return dense_obs_.data();
  }  // [E][N][dense_dim]
  const int64_t* sparse_index() const {
    return sparse_index_.data();
  }  // [E][N][slots]
  const float* sparse_weight() const {
    return sparse_weight_.data();
  }                                                       // [E][N][slots]
  const uint8_t* alive() const { return alive_.data(); }  // [E][N]: acts now
  const float* reward() const {
    return reward_.data();
  }                                                     // [E][N]: of last step
  const uint8_t* done() const { return done_.data(); }  // [E]: episode over
  // [E][N]: the slot holds an agent that entered at the last reset or step (a
  // new agent, even if the slot was alive before); recurrent state and returns
  // must not cross this boundary.
  const uint8_t* spawned() const { return spawned_.data(); }
  int steps(int e) const { return steps_[e]; }  // steps taken in env e

  // Names of the per-episode metrics this environment reports (e.g. "success").
  virtual std::vector<std::string> episode_metric_names() const = 0;
  // Writes episode_metric_names().size() values describing the current episode
  // of env `e`.
  virtual void episode_metrics(int e, float* out) const = 0;

  // Grid position (row, col) of agent `i` in env `e`, or (-1, -1) when not
  // applicable; used by replays and interpretation figures.
  virtual void agent_position(int e, int i, int* row, int* col) const = 0;

 protected:
  // Sizes the shared buffers from spec(); call once the spec is known.
  void allocate_buffers() {
    const EnvSpec& s = spec();
    const size_t agents = static_cast<size_t>(s.num_envs) * s.max_agents;
    dense_obs_.assign(agents * s.dense_dim, 0.f);
    sparse_index_.assign(agents * s.sparse_slots, 0);
    sparse_weight_.assign(agents * s.sparse_slots, 0.f);
    alive_.assign(agents, 0);
    spawned_.assign(agents, 0);
    reward_.assign(agents, 0.f);
    done_.assign(s.num_envs, 0);
    steps_.assign(s.num_envs, 0);
  }

  std::vector<float> dense_obs_;
  std::vector<int64_t> sparse_index_;
  std::vector<float> sparse_weight_;
  std::vector<uint8_t> alive_;
  std::vector<uint8_t> spawned_;
  std::vector<float> reward_;
  std::vector<uint8_t> done_;
  std::vector<int> steps_;
};

}  // namespace tarmac

#endif  // TARMAC_ENVS_ENV_H_
