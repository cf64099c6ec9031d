// Validation of a batch of actions before an environment applies any of them,
// so that a bad action leaves the whole batch as it was.
#ifndef TARMAC_ENVS_ACTION_CHECK_H_
#define TARMAC_ENVS_ACTION_CHECK_H_

#include <cstdint>
#include <stdexcept>
#include <string>

#include "tarmac/envs/env.h"

namespace tarmac {

// Throws std::out_of_range, naming the environment, the agent and the value,
// if an agent slot below `acting_agents` that is alive in an unfinished
// environment holds an action outside 0 .. spec.num_actions - 1. Entries that
// the environment ignores (inactive slots, finished environments, slots at or
// above `acting_agents`) are not checked.
inline void check_actions(const EnvSpec& spec, const uint8_t* alive,
                          const uint8_t* done, const int32_t* actions,
                          int acting_agents) {
  for (int e = 0; e < spec.num_envs; ++e) {
    if (done[e]) continue;
    for (int i = 0; i < acting_agents; ++i) {
      const size_t s = static_cast<size_t>(e) * spec.max_agents + i;
      if (!alive[s]) continue;
      if (actions[s] < 0 || actions[s] >= spec.num_actions) {
        throw std::out_of_range(
            spec.name + ": action " + std::to_string(actions[s]) +
            " of agent " + std::to_string(i) + " in env " + std::to_string(e) +
            " is not in 0.." + std::to_string(spec.num_actions - 1) +
            "; nothing was applied");
      }
    }
  }
}

}  // namespace tarmac

#endif  // TARMAC_ENVS_ACTION_CHECK_H_
