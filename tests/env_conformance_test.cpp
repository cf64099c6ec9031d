// Conformance suite shared by every environment (like open_spiel's tests that
// every game must pass): the BatchedEnv contract of env.h, checked on random
// play with E = 3 for every name in env_names() with its defaults and for a few
// named parameter variants of the registered environments. A newly registered
// environment is covered automatically with its defaults.
//
// Out-of-range actions of agents in play are not tested here: neither env.h
// nor the environments' headers document what happens to them. What env.h
// does document, that entries of inactive agents and of finished environments
// are ignored (whatever their value), is tested, as are slots an
// environment's header documents as ignored (the predator_prey prey slot).
#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <ostream>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "tarmac/envs/env.h"
#include "tarmac/envs/predator_prey.h"
#include "tarmac/envs/registry.h"
#include "tarmac/envs/shapes.h"
#include "tarmac/envs/traffic_junction.h"
#include "tarmac/util/params.h"
#include "tarmac/util/rng.h"

namespace tarmac {
namespace {

constexpr int kNumEnvs = 3;
constexpr int kEpisodesPerEnv = 3;

using Kv = std::vector<std::pair<std::string, std::string>>;

// One environment configuration under test.
struct EnvVariant {
  std::string label;  // test-name suffix
  std::string name;   // registry name
  Kv overrides;       // applied to env_params(name)
  // The header documents the actions of the last agent slot as ignored even
  // while it is alive (predator_prey with prey_comm: the prey's slot).
  bool last_slot_ignored = false;
};

void PrintTo(const EnvVariant& v, std::ostream* os) { *os << v.label; }

// Every registered name with its defaults, then the named variants of the
// registered environments (the defaults are traffic_junction easy, shapes
// 30x30 with goal "red", predator_prey easy, house 64x64 with 500 steps).
// Only strings are stored here: parameters are applied inside the tests, so a
// renamed key fails a test instead of aborting at start-up.
std::vector<EnvVariant> AllVariants() {
  std::vector<EnvVariant> out;
  const std::vector<std::string> names = env_names();
  const std::set<std::string> registered(names.begin(), names.end());
  for (const std::string& name : names) out.push_back({name, name, {}});
  auto add = [&](EnvVariant v) {
    if (registered.count(v.name)) out.push_back(std::move(v));
  };
  add({"traffic_junction_medium",
       "traffic_junction",
       {{"difficulty", "medium"}}});
  add({"traffic_junction_hard", "traffic_junction", {{"difficulty", "hard"}}});
  // A full grid: cars arrive at every entry, leave and re-enter all the time.
  add({"traffic_junction_busy",
       "traffic_junction",
       {{"max_agents", "3"}, {"p_arrive", "1"}}});
  add({"shapes_50", "shapes", {{"size", "50"}}});
  add({"shapes_multigoal", "shapes", {{"goals", "red,red,green,blue"}}});
  add({"shapes_50_multigoal",
       "shapes",
       {{"size", "50"},
        {"num_agents", "3"},
        {"goals", "small red circle,blue square,green"}}});
  add({"predator_prey_medium", "predator_prey", {{"difficulty", "medium"}}});
  add({"predator_prey_hard", "predator_prey", {{"difficulty", "hard"}}});
  add({"predator_prey_prey_comm",
       "predator_prey",
       {{"difficulty", "medium"},
        {"prey_comm", "true"},
        {"mode", "competitive"}},
       true});
  add({"house_small",
       "house",
       {{"width", "16"},
        {"height", "16"},
        {"num_agents", "3"},
        {"max_steps", "40"}}});
  add({"house_depth_agents",
       "house",
       {{"width", "24"},
        {"height", "16"},
        {"hfov", "90"},
        {"depth", "true"},
        {"show_agents", "true"},
        {"max_steps", "30"}}});
  // Agents arrive (and freeze) often and episodes end early.
  add({"house_early_end",
       "house",
       {{"width", "8"},
        {"height", "8"},
        {"num_agents", "2"},
        {"arrive_dist", "3"},
        {"max_steps", "60"}}});
  return out;
}

std::unique_ptr<BatchedEnv> MakeVariant(const EnvVariant& v,
                                        int num_envs = kNumEnvs) {
  Params p = env_params(v.name);
  for (const auto& [key, value] : v.overrides) p.set(key, value);
  return make_env(v.name, p, num_envs);
}

// Sizes of the buffers of a BatchedEnv.
struct BufferSizes {
  size_t dense, index, weight, alive, spawned, reward, done, steps;
};

// BatchedEnv keeps its buffers protected; a pointer to member formed in a
// derived class may be applied to any BatchedEnv, so their sizes can be read
// without a hook in env.h. Never instantiated.
struct BufferAccess : BatchedEnv {
  static BufferSizes Of(const BatchedEnv& env) {
    BufferSizes s;
    s.dense = (env.*&BufferAccess::dense_obs_).size();
    s.index = (env.*&BufferAccess::sparse_index_).size();
    s.weight = (env.*&BufferAccess::sparse_weight_).size();
    s.alive = (env.*&BufferAccess::alive_).size();
    s.spawned = (env.*&BufferAccess::spawned_).size();
    s.reward = (env.*&BufferAccess::reward_).size();
    s.done = (env.*&BufferAccess::done_).size();
    s.steps = (env.*&BufferAccess::steps_).size();
    return s;
  }
};

// Grid side of the known environments (agent positions lie in [0, side)), or
// 0 when unknown.
int GridSide(const BatchedEnv& env) {
  if (auto* tj = dynamic_cast<const TrafficJunctionEnv*>(&env))
    return tj->layout().size();
  if (auto* sh = dynamic_cast<const ShapesEnv*>(&env)) return sh->layout().size;
  if (auto* pp = dynamic_cast<const PredatorPreyEnv*>(&env)) return pp->dim();
  return 0;
}

// Everything observable about env e of a batch.
struct EnvSlice {
  std::vector<float> dense;
  std::vector<int64_t> index;
  std::vector<float> weight;
  std::vector<uint8_t> alive, spawned;
  std::vector<float> reward;
  uint8_t done = 0;
  int steps = 0;
  std::vector<float> metrics;
  std::vector<int> positions;  // row, col per agent
};

template <typename T>
std::vector<T> Rows(const T* data, int e, size_t per_env) {
  return std::vector<T>(data + e * per_env, data + (e + 1) * per_env);
}

EnvSlice Take(const BatchedEnv& env, int e) {
  const EnvSpec& s = env.spec();
  const size_t n = s.max_agents;
  EnvSlice out;
  out.dense = Rows(env.dense_obs(), e, n * s.dense_dim);
  out.index = Rows(env.sparse_index(), e, n * s.sparse_slots);
  out.weight = Rows(env.sparse_weight(), e, n * s.sparse_slots);
  out.alive = Rows(env.alive(), e, n);
  out.spawned = Rows(env.spawned(), e, n);
  out.reward = Rows(env.reward(), e, n);
  out.done = env.done()[e];
  out.steps = env.steps(e);
  out.metrics.resize(env.episode_metric_names().size());
  env.episode_metrics(e, out.metrics.data());
  for (int i = 0; i < s.max_agents; ++i) {
    int r = 0, c = 0;
    env.agent_position(e, i, &r, &c);
    out.positions.push_back(r);
    out.positions.push_back(c);
  }
  return out;
}

template <typename T>
bool SameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() ||
          std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// Succeeds when both slices are byte-identical; otherwise names the first
// field that differs.
::testing::AssertionResult SameSlice(const EnvSlice& a, const EnvSlice& b) {
  const char* field = nullptr;
  if (!SameBytes(a.dense, b.dense))
    field = "dense_obs";
  else if (!SameBytes(a.index, b.index))
    field = "sparse_index";
  else if (!SameBytes(a.weight, b.weight))
    field = "sparse_weight";
  else if (!SameBytes(a.alive, b.alive))
    field = "alive";
  else if (!SameBytes(a.spawned, b.spawned))
    field = "spawned";
  else if (!SameBytes(a.reward, b.reward))
    field = "reward";
  else if (a.done != b.done)
    field = "done";
  else if (a.steps != b.steps)
    field = "steps";
  else if (!SameBytes(a.metrics, b.metrics))
    field = "episode_metrics";
  else if (a.positions != b.positions)
    field = "agent_position";
  if (field == nullptr) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << field << " differs";
}

::testing::AssertionResult SameBatch(const BatchedEnv& a, const BatchedEnv& b) {
  for (int e = 0; e < a.spec().num_envs; ++e) {
    auto same = SameSlice(Take(a, e), Take(b, e));
    if (!same) return same << " in env " << e;
  }
  return ::testing::AssertionSuccess();
}

// The per-state rules of env.h for every env and agent of the batch.
::testing::AssertionResult CheckState(const BatchedEnv& env) {
  const EnvSpec& s = env.spec();
  const int side = GridSide(env);
  const size_t num_metrics = env.episode_metric_names().size();
  for (int e = 0; e < s.num_envs; ++e) {
    auto fail = [&](int i) {
      auto f = ::testing::AssertionFailure();
      f << "env " << e;
      if (i >= 0) f << " agent " << i;
      return f << " (step " << env.steps(e) << "): ";
    };
    if (env.done()[e] > 1) return fail(-1) << "done is not 0/1";
    if (env.steps(e) < 0 || env.steps(e) > s.max_steps)
      return fail(-1) << "steps outside [0, max_steps]";
    if (env.steps(e) == s.max_steps && !env.done()[e])
      return fail(-1) << "not done after max_steps steps";
    // episode_metrics writes exactly num_metrics finite values.
    std::vector<float> m(num_metrics + 4, -12345.f);
    env.episode_metrics(e, m.data());
    for (size_t k = 0; k < m.size(); ++k) {
      if (k < num_metrics && !std::isfinite(m[k]))
        return fail(-1) << "metric " << k << " is not finite";
      if (k >= num_metrics && m[k] != -12345.f)
        return fail(-1) << "episode_metrics wrote past its " << num_metrics
                        << " values";
    }
    for (int i = 0; i < s.max_agents; ++i) {
      const size_t a = static_cast<size_t>(e) * s.max_agents + i;
      const bool alive = env.alive()[a] != 0;
      if (env.alive()[a] > 1 || env.spawned()[a] > 1)
        return fail(i) << "alive/spawned is not 0/1";
      if (env.spawned()[a] && !alive) return fail(i) << "spawned but not alive";
      if (!std::isfinite(env.reward()[a]))
        return fail(i) << "reward is not finite";
      if (!alive && env.reward()[a] != 0.f)
        return fail(i) << "not alive but reward " << env.reward()[a];
      for (int k = 0; k < s.dense_dim; ++k) {
        const float x = env.dense_obs()[a * s.dense_dim + k];
        if (!std::isfinite(x)) return fail(i) << "dense " << k << " not finite";
        if (!alive && x != 0.f)
          return fail(i) << "not alive but dense " << k << " = " << x;
      }
      for (int k = 0; k < s.sparse_slots; ++k) {
        const float w = env.sparse_weight()[a * s.sparse_slots + k];
        const int64_t idx = env.sparse_index()[a * s.sparse_slots + k];
        if (!std::isfinite(w))
          return fail(i) << "weight " << k << " not finite";
        if (!alive && w != 0.f)
          return fail(i) << "not alive but sparse weight " << k << " = " << w;
        if (w != 0.f && (idx < 0 || idx >= s.sparse_dim))
          return fail(i) << "sparse slot " << k << " index " << idx
                         << " outside [0, " << s.sparse_dim << ")";
      }
      if (alive) {
        int r = -2, c = -2;
        env.agent_position(e, i, &r, &c);
        const bool none = r == -1 && c == -1;
        const bool inside =
            r >= 0 && c >= 0 && (side == 0 || (r < side && c < side));
        if (side > 0 ? !inside : !(inside || none))
          return fail(i) << "agent_position (" << r << ", " << c
                         << ") outside the grid of side " << side;
      }
    }
  }
  return ::testing::AssertionSuccess();
}

// Random play: every step resets each env that has been done for e steps
// (so that finished envs also receive steps), with the seed of its next
// episode, then steps the batch with random valid actions.
class Player {
 public:
  Player(const EnvVariant& variant, uint64_t seed, int num_envs)
      : variant_(variant),
        seed_(seed),
        rng_(derive_seed(seed, 1000)),
        idle_(num_envs, 0),
        episodes_(num_envs, 0) {}

  // Resets every env with the seed of its first episode.
  void Start(BatchedEnv& env) {
    for (int e = 0; e < env.spec().num_envs; ++e) Reset(env, e);
  }

  // Resets the envs that are due; returns their indices.
  std::vector<int> ResetDue(BatchedEnv& env) {
    std::vector<int> reset;
    for (int e = 0; e < env.spec().num_envs; ++e) {
      if (!env.done()[e]) continue;
      if (idle_[e]++ < e) continue;
      Reset(env, e);
      reset.push_back(e);
    }
    return reset;
  }

  // Random valid actions for every entry; with `garble`, every entry the
  // contract says is ignored holds an out-of-range value instead.
  std::vector<int32_t> Actions(const BatchedEnv& env, bool garble) {
    const EnvSpec& s = env.spec();
    std::vector<int32_t> a(static_cast<size_t>(s.num_envs) * s.max_agents);
    for (auto& x : a)
      x = static_cast<int32_t>(
          rng_.below(static_cast<uint32_t>(s.num_actions)));
    if (!garble) return a;
    const int32_t bad[] = {-1, s.num_actions, s.num_actions + 7, INT32_MIN,
                           INT32_MAX};
    for (size_t k = 0; k < a.size(); ++k) {
      const int e = static_cast<int>(k / s.max_agents);
      const int i = static_cast<int>(k % s.max_agents);
      const bool ignored =
          env.done()[e] || !env.alive()[k] ||
          (variant_.last_slot_ignored && i == s.max_agents - 1);
      if (ignored) {
        a[k] = bad[garbled_ % 5];
        ++garbled_;
      }
    }
    return a;
  }

  // Episodes started in env e (including the current one).
  int episodes(int e) const { return episodes_[e]; }
  // Ignored entries filled with out-of-range values so far.
  int garbled() const { return garbled_; }

 private:
  void Reset(BatchedEnv& env, int e) {
    env.reset(e, derive_seed(seed_, 100 * e + episodes_[e]++));
    idle_[e] = 0;
  }

  EnvVariant variant_;
  uint64_t seed_;
  Rng rng_;
  std::vector<int> idle_, episodes_;
  int garbled_ = 0;
};

class EnvConformanceTest : public ::testing::TestWithParam<EnvVariant> {
 protected:
  std::unique_ptr<BatchedEnv> Make(int num_envs = kNumEnvs) const {
    return MakeVariant(GetParam(), num_envs);
  }
};

TEST_P(EnvConformanceTest, SpecAndBufferSizes) {
  auto env = Make();
  const EnvSpec& s = env->spec();
  EXPECT_EQ(s.name, GetParam().name);
  EXPECT_EQ(s.num_envs, kNumEnvs);
  EXPECT_GE(s.max_agents, 1);
  EXPECT_GE(s.num_actions, 2);
  EXPECT_GE(s.dense_dim, 0);
  EXPECT_GE(s.sparse_slots, 0);
  EXPECT_GE(s.sparse_dim, 0);
  EXPECT_GT(s.obs_dim(), 0);
  EXPECT_EQ(s.obs_dim(), s.dense_dim + s.sparse_dim);
  if (s.sparse_slots > 0) EXPECT_GT(s.sparse_dim, 0);
  EXPECT_GT(s.max_steps, 0);
  const size_t agents = static_cast<size_t>(s.num_envs) * s.max_agents;
  const BufferSizes b = BufferAccess::Of(*env);
  EXPECT_EQ(b.dense, agents * s.dense_dim);
  EXPECT_EQ(b.index, agents * s.sparse_slots);
  EXPECT_EQ(b.weight, agents * s.sparse_slots);
  EXPECT_EQ(b.alive, agents);
  EXPECT_EQ(b.spawned, agents);
  EXPECT_EQ(b.reward, agents);
  EXPECT_EQ(b.done, static_cast<size_t>(s.num_envs));
  EXPECT_EQ(b.steps, static_cast<size_t>(s.num_envs));
  // Metric names are distinct and non-empty (trainers use them as columns).
  const auto names = env->episode_metric_names();
  const std::set<std::string> distinct(names.begin(), names.end());
  EXPECT_EQ(distinct.size(), names.size());
  EXPECT_EQ(distinct.count(""), 0u);
  // Trainers write metric NAME as column env_NAME, beside env_steps and
  // env_steps_per_s.
  EXPECT_EQ(distinct.count("steps"), 0u);
  EXPECT_EQ(distinct.count("steps_per_s"), 0u);
  // The freshly built batch already satisfies the per-state rules.
  EXPECT_TRUE(CheckState(*env));
}

// Random play over several episodes per env: the per-state rules after every
// step and reset, one step per unfinished env, finished envs untouched by
// step, a reset starting at step 0 with every alive agent spawned, a slot
// coming alive marked spawned.
TEST_P(EnvConformanceTest, RandomPlayKeepsTheContract) {
  auto env = Make();
  const EnvSpec& s = env->spec();
  Player player(GetParam(), 7, kNumEnvs);
  player.Start(*env);
  ASSERT_TRUE(CheckState(*env)) << "after the first resets";
  std::vector<int> completed(kNumEnvs, 0);
  const int limit = (kEpisodesPerEnv + 1) * (s.max_steps + kNumEnvs) + 10;
  int t = 0;
  for (; t < limit; ++t) {
    const std::vector<int> reset = player.ResetDue(*env);
    for (int e : reset) {
      EXPECT_EQ(env->steps(e), 0) << "env " << e;
      EXPECT_FALSE(env->done()[e]) << "env " << e;
      for (int i = 0; i < s.max_agents; ++i) {
        const size_t a = static_cast<size_t>(e) * s.max_agents + i;
        EXPECT_EQ(env->spawned()[a], env->alive()[a])
            << "env " << e << " agent " << i
            << ": after a reset every alive agent is new";
      }
    }
    if (!reset.empty()) ASSERT_TRUE(CheckState(*env)) << "after a reset";
    std::vector<EnvSlice> before;
    for (int e = 0; e < kNumEnvs; ++e) before.push_back(Take(*env, e));
    const std::vector<int32_t> a = player.Actions(*env, false);
    env->step(a.data());
    ASSERT_TRUE(CheckState(*env)) << "after step " << t;
    for (int e = 0; e < kNumEnvs; ++e) {
      if (before[e].done) {
        ASSERT_TRUE(SameSlice(before[e], Take(*env, e)))
            << "step " << t << " changed finished env " << e;
      } else {
        ASSERT_EQ(env->steps(e), before[e].steps + 1) << "env " << e;
        completed[e] += env->done()[e];
        // A slot that comes alive holds an agent that entered at this step.
        for (int i = 0; i < s.max_agents; ++i) {
          const size_t k = static_cast<size_t>(e) * s.max_agents + i;
          if (!before[e].alive[i] && env->alive()[k])
            ASSERT_TRUE(env->spawned()[k])
                << "env " << e << " agent " << i << " came alive at step " << t
                << " but is not marked spawned";
        }
      }
    }
    bool all = true;
    for (int e = 0; e < kNumEnvs; ++e)
      all = all && completed[e] >= kEpisodesPerEnv;
    if (all) break;
  }
  ASSERT_LT(t, limit) << "episodes did not finish";
}

// Same seeds and actions give byte-identical buffers at every step, across
// several episodes.
TEST_P(EnvConformanceTest, Deterministic) {
  auto a = Make(), b = Make();
  Player pa(GetParam(), 21, kNumEnvs), pb(GetParam(), 21, kNumEnvs);
  pa.Start(*a);
  pb.Start(*b);
  const EnvSpec& s = a->spec();
  const int steps = kEpisodesPerEnv * (s.max_steps + kNumEnvs);
  ASSERT_TRUE(SameBatch(*a, *b)) << "after the first resets";
  for (int t = 0; t < steps; ++t) {
    pa.ResetDue(*a);
    pb.ResetDue(*b);
    ASSERT_TRUE(SameBatch(*a, *b)) << "after the resets before step " << t;
    const auto actions = pa.Actions(*a, false);
    ASSERT_EQ(actions, pb.Actions(*b, false));
    a->step(actions.data());
    b->step(actions.data());
    ASSERT_TRUE(SameBatch(*a, *b)) << "after step " << t;
  }
}

// reset(e, seed) leaves the other envs' buffers alone, and gives the same
// state as resetting a fresh batch with that seed.
TEST_P(EnvConformanceTest, ResetTouchesOnlyItsEnv) {
  auto env = Make(), fresh = Make();
  Player player(GetParam(), 33, kNumEnvs);
  player.Start(*env);
  Rng actions(34);
  const EnvSpec& s = env->spec();
  std::vector<int32_t> a(static_cast<size_t>(kNumEnvs) * s.max_agents);
  for (int t = 0; t < 2 * s.max_steps + 6; ++t) {
    player.ResetDue(*env);
    if (t % 3 == 1) {
      const int k = (t / 3) % kNumEnvs;
      const uint64_t seed = derive_seed(35, t);
      std::vector<EnvSlice> before;
      for (int e = 0; e < kNumEnvs; ++e) before.push_back(Take(*env, e));
      env->reset(k, seed);
      for (int e = 0; e < kNumEnvs; ++e) {
        if (e == k) continue;
        ASSERT_TRUE(SameSlice(before[e], Take(*env, e)))
            << "reset of env " << k << " at step " << t << " changed env " << e;
      }
      const int other = (k + 1) % kNumEnvs;
      fresh->reset(other, seed);
      ASSERT_TRUE(SameSlice(Take(*fresh, other), Take(*env, k)))
          << "reset(" << k << ") after play differs from reset(" << other
          << ") of a fresh batch, step " << t;
    }
    for (auto& x : a)
      x = static_cast<int32_t>(
          actions.below(static_cast<uint32_t>(s.num_actions)));
    env->step(a.data());
  }
}

// An env's episode does not depend on its neighbours: env 0's seeds and
// actions replayed in slot 2 of another batch, whose other envs have other
// seeds, actions and reset times, give byte-identical slices.
TEST_P(EnvConformanceTest, IndependentOfOtherEnvsInTheBatch) {
  auto a = Make(), b = Make();
  const EnvSpec& s = a->spec();
  const int n = s.max_agents;
  Rng target_rng(51), rng_a(52), rng_b(53);
  auto random = [&](Rng& rng) {
    return static_cast<int32_t>(
        rng.below(static_cast<uint32_t>(s.num_actions)));
  };
  int seeds_a = 0, seeds_b = 0;
  a->reset(1, derive_seed(54, seeds_a++));
  a->reset(2, derive_seed(54, seeds_a++));
  b->reset(0, derive_seed(55, seeds_b++));
  b->reset(1, derive_seed(55, seeds_b++));
  std::vector<int32_t> act_a(static_cast<size_t>(kNumEnvs) * n),
      act_b(act_a.size());
  for (int episode = 0; episode < kEpisodesPerEnv; ++episode) {
    const uint64_t seed = derive_seed(56, episode);
    a->reset(0, seed);
    b->reset(2, seed);
    ASSERT_TRUE(SameSlice(Take(*a, 0), Take(*b, 2))) << "after reset";
    for (int t = 0; !a->done()[0]; ++t) {
      ASSERT_LE(t, s.max_steps);
      for (int e : {1, 2})
        if (a->done()[e]) a->reset(e, derive_seed(54, seeds_a++));
      for (int e : {0, 1}) {
        if (b->done()[e] || (t % 7 == 3 && e == 0))
          b->reset(e, derive_seed(55, seeds_b++));
      }
      for (int i = 0; i < n; ++i) {
        act_a[i] = act_b[2 * n + i] = random(target_rng);
        act_a[n + i] = random(rng_a);
        act_a[2 * n + i] = random(rng_a);
        act_b[i] = random(rng_b);
        act_b[n + i] = random(rng_b);
      }
      a->step(act_a.data());
      b->step(act_b.data());
      ASSERT_TRUE(SameSlice(Take(*a, 0), Take(*b, 2)))
          << "episode " << episode << " step " << t;
    }
    ASSERT_TRUE(b->done()[2]);
  }
}

// env.h: entries of inactive agents and of finished environments are ignored;
// so are those the environment's header documents as ignored. Out-of-range
// values there change nothing.
TEST_P(EnvConformanceTest, IgnoredActionEntriesAreIgnored) {
  auto clean = Make(), garbled = Make();
  Player pc(GetParam(), 61, kNumEnvs), pg(GetParam(), 61, kNumEnvs);
  pc.Start(*clean);
  pg.Start(*garbled);
  const int steps = kEpisodesPerEnv * (clean->spec().max_steps + kNumEnvs);
  for (int t = 0; t < steps; ++t) {
    pc.ResetDue(*clean);
    pg.ResetDue(*garbled);
    // The same valid actions, but the garbled batch has out-of-range values
    // in every ignored entry.
    const auto valid = pc.Actions(*clean, false);
    const auto bad = pg.Actions(*garbled, true);
    clean->step(valid.data());
    garbled->step(bad.data());
    ASSERT_TRUE(SameBatch(*clean, *garbled)) << "after step " << t;
  }
  EXPECT_GT(pg.garbled(), 0);
}

TEST_P(EnvConformanceTest, BadActionOfAnActingAgentThrowsAndChangesNothing) {
  auto stepped = Make(), twin = Make();
  Player ps(GetParam(), 67, kNumEnvs), pt(GetParam(), 67, kNumEnvs);
  ps.Start(*stepped);
  pt.Start(*twin);
  const EnvSpec& s = stepped->spec();
  int checked = 0;
  for (int t = 0; t < 3 * s.max_steps && checked < 5; ++t) {
    ps.ResetDue(*stepped);
    pt.ResetDue(*twin);
    auto actions = ps.Actions(*stepped, false);
    const auto same = pt.Actions(*twin, false);
    // The acting slot of the highest unfinished env: if the check came late,
    // the envs before it would already have moved.
    int bad_slot = -1;
    for (int e = 0; e < s.num_envs; ++e) {
      if (stepped->done()[e]) continue;
      for (int i = 0; i < s.max_agents; ++i) {
        const size_t k = static_cast<size_t>(e) * s.max_agents + i;
        const bool ignored =
            GetParam().last_slot_ignored && i == s.max_agents - 1;
        if (stepped->alive()[k] && !ignored) bad_slot = static_cast<int>(k);
      }
    }
    if (bad_slot >= 0 && t % 7 == 3) {
      std::vector<int32_t> bad = actions;
      bad[bad_slot] = s.num_actions;
      EXPECT_THROW(stepped->step(bad.data()), std::out_of_range);
      ASSERT_TRUE(SameBatch(*stepped, *twin))
          << "a rejected step changed the batch";
      ++checked;
    }
    stepped->step(actions.data());
    twin->step(same.data());
  }
  EXPECT_GT(checked, 0);
}

std::string VariantName(const ::testing::TestParamInfo<EnvVariant>& info) {
  return info.param.label;
}

INSTANTIATE_TEST_SUITE_P(AllEnvs, EnvConformanceTest,
                         ::testing::ValuesIn(AllVariants()), VariantName);

}  // namespace
}  // namespace tarmac
