// Environments are created by name with a parameter table, like open_spiel
// games.
#ifndef TARMAC_ENVS_REGISTRY_H_
#define TARMAC_ENVS_REGISTRY_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "tarmac/envs/env.h"
#include "tarmac/util/params.h"

namespace tarmac {

// How to build one registered environment.
struct EnvRegistration {
  std::string name;
  std::string description;
  std::function<Params()> params;  // the parameter table with defaults
  std::function<std::unique_ptr<BatchedEnv>(const Params&, int num_envs)>
      create;
};

// Registers an environment; called by each environment's registerer object at
// start-up.
void register_env(EnvRegistration registration);

// Names of all registered environments.
std::vector<std::string> env_names();

// Parameter table (with defaults) of environment `name`; throws InputError if
// unknown.
Params env_params(const std::string& name);

// Creates `num_envs` copies of environment `name` with validated `params`;
// throws InputError for an unknown name or inconsistent parameters.
std::unique_ptr<BatchedEnv> make_env(const std::string& name,
                                     const Params& params, int num_envs);

}  // namespace tarmac

#endif  // TARMAC_ENVS_REGISTRY_H_
