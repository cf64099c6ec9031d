// The one way every environment fills its EnvRegistration (registry.h), so
// that an environment file only names itself, describes itself and gives its
// parameter table.
#ifndef TARMAC_ENVS_REGISTRATION_H_
#define TARMAC_ENVS_REGISTRATION_H_

#include <memory>
#include <string>
#include <utility>

#include "tarmac/envs/registry.h"

namespace tarmac {

// A registration named `name` whose create() builds `Env(params, num_envs)`
// and whose params() is `params_table`.
template <typename Env>
EnvRegistration registration_of(std::string name, std::string description,
                                Params (*params_table)()) {
  EnvRegistration reg;
  reg.name = std::move(name);
  reg.description = std::move(description);
  reg.params = params_table;
  reg.create = [](const Params& params,
                  int num_envs) -> std::unique_ptr<BatchedEnv> {
    return std::make_unique<Env>(params, num_envs);
  };
  return reg;
}

}  // namespace tarmac

#endif  // TARMAC_ENVS_REGISTRATION_H_
