// Run configuration: a YAML file with sections `env`, `model`, `train`, `eval`
// (plus a top-level `seed`), overridden by `section.key=value` arguments on the
// command line. Every key is declared with its type, default and range; an
// unknown key or a bad value is an InputError naming it, raised before anything
// runs. Environment keys are checked against the chosen environment's own
// parameter table.
#ifndef TARMAC_TRAIN_CONFIG_H_
#define TARMAC_TRAIN_CONFIG_H_

#include <string>
#include <vector>

#include "tarmac/envs/env.h"
#include "tarmac/models/policy.h"
#include "tarmac/util/params.h"

namespace tarmac {

class Config {
 public:
  // All defaults (environment `traffic_junction` with its defaults).
  Config();

  // Parses YAML `text` (`origin` names it in errors), then applies `overrides`
  // ("a.b=value").
  static Config from_yaml(const std::string& text, const std::string& origin,
                          const std::vector<std::string>& overrides = {});
  // Reads the YAML file at `path` (InputError if missing or unreadable), then
  // applies overrides.
  static Config load(const std::string& path,
                     const std::vector<std::string>& overrides = {});

  // Sets one dotted key ("train.lr", "env.difficulty", "seed"); `env.name`
  // resets the environment parameters to the new environment's defaults.
  void set(const std::string& key, const std::string& value);
  // Applies "key=value" strings in order.
  void apply_overrides(const std::vector<std::string>& overrides);

  // The fully resolved configuration as YAML (every key, defaults included).
  std::string to_yaml() const;

  const Params& main() const { return main_; }
  const std::string& env_name() const { return env_name_; }
  const Params& env() const { return env_; }

  int get_int(const std::string& key) const { return main_.get_int(key); }
  double get_double(const std::string& key) const {
    return main_.get_double(key);
  }
  bool get_bool(const std::string& key) const { return main_.get_bool(key); }
  const std::string& get_string(const std::string& key) const {
    return main_.get_string(key);
  }

  // Policy architecture for an environment of shape `spec`.
  PolicyOptions policy_options(const EnvSpec& spec) const;

 private:
  Params main_;
  std::string env_name_;
  Params env_;
};

}  // namespace tarmac

#endif  // TARMAC_TRAIN_CONFIG_H_
