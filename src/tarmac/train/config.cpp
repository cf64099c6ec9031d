#include "tarmac/train/config.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

#include "tarmac/envs/registry.h"

namespace tarmac {
namespace {

constexpr double kMaxInt = 2147483647.0;

std::vector<ParamDef> main_defs() {
  using T = ParamType;
  return {
      {"seed", T::kInt, "1",
       "seed of model initialisation, episodes and action sampling", 0,
       kMaxInt},
      {"model.comm",
       T::kString,
       "tarmac",
       "communication module",
       0,
       0,
       {"none", "mean", "commnet", "tarmac", "ic3net", "ic3net_tarmac"}},
      {"model.hidden", T::kInt, "128", "recurrent hidden size", 1, 4096},
      {"model.rnn",
       T::kString,
       "gru",
       "recurrent cell: gru (the paper's section 4) or lstm (IC3Net's, which "
       "the paper keeps for IC3Net + TarMAC; its memory cell is carried "
       "between steps)",
       0,
       0,
       {"gru", "lstm"}},
      {"model.key_dim", T::kInt, "16", "TarMAC signature/query size d_k", 1,
       1024},
      {"model.value_dim", T::kInt, "32",
       "message value size d_v (mean, tarmac)", 1, 4096},
      {"model.rounds", T::kInt, "1", "TarMAC communication rounds per step", 1,
       16},
      {"model.round_timing",
       T::kString,
       "next_step",
       "model.rounds > 1: all rounds of step t read at t + 1 (next_step, the "
       "paper's eq. 4) or rounds 2..R heard within step t, the GRU stepping "
       "again on the same observation (same_step, IC3Net's comm passes)",
       0,
       0,
       {"next_step", "same_step"}},
      {"model.critic_hidden", T::kInt, "128", "centralized critic hidden size",
       1, 4096},
      {"model.gate",
       T::kString,
       "both",
       "gated kinds (ic3net, ic3net_tarmac): a closed gate stops the agent "
       "sending and receiving (both, IC3Net) or only sending (send)",
       0,
       0,
       {"both", "send"}},
      {"model.encoder",
       T::kString,
       "linear",
       "observation encoder: linear (one layer over the whole observation) or "
       "conv (convolutions over the image at the start of the observation, "
       "model.image)",
       0,
       0,
       {"linear", "conv"}},
      {"model.image", T::kString, "",
       "conv encoder: shape HxWxC of the image stored [row][col][channel] at "
       "the start of the dense observation (shapes: 5x5x3)"},
      {"model.conv_layers", T::kString, "16:3:1",
       "conv encoder: comma list of channels:kernel:stride convolutions, each "
       "followed by a ReLU"},
      {"train.algo",
       T::kString,
       "a2c",
       "a2c (actor-critic with the centralized critic) or ic3net (IC3Net's "
       "REINFORCE with a per-agent baseline on its own hidden state)",
       0,
       0,
       {"a2c", "ic3net"}},
      {"train.mean_ratio", T::kDouble, "0",
       "ic3net: weight of the mean over agents in each agent's return (0: "
       "individual returns, IC3Net; 1: shared, IC3Net's CommNet)",
       0, 1},
      {"train.team_reward", T::kBool, "false",
       "a2c: train every agent on the team's return, the discounted sum of "
       "all agents' rewards (the paper's global reward); false: each agent's "
       "own return"},
      {"train.num_envs", T::kInt, "16",
       "batch size B: parallel environments per update", 1, 65536},
      {"train.updates", T::kInt, "2000",
       "number of updates (one batch of B episodes each)", 1, kMaxInt},
      {"train.lr", T::kDouble, "0.0007", "RMSProp learning rate", 0, 10},
      {"train.lr_final", T::kDouble, "-1",
       "learning rate at the last update, reached linearly (-1: constant)", -1,
       10},
      {"train.rmsprop_alpha", T::kDouble, "0.99", "RMSProp smoothing constant",
       0, 1},
      {"train.rmsprop_eps", T::kDouble, "1e-05", "RMSProp epsilon", 0, 1},
      {"train.gamma", T::kDouble, "0.99", "discount factor", 0, 1},
      {"train.entropy_coef", T::kDouble, "0.01",
       "entropy regularisation coefficient", 0, 100},
      {"train.entropy_coef_final", T::kDouble, "-1",
       "entropy coefficient at the last update, reached linearly (-1: "
       "constant)",
       -1, 100},
      {"train.entropy_coef_updates", T::kInt, "0",
       "updates over which the entropy coefficient reaches "
       "train.entropy_coef_final, constant after (0: the whole run)",
       0, kMaxInt},
      {"train.value_coef", T::kDouble, "0.5", "weight of the critic loss", 0,
       100},
      {"train.critic_detach", T::kBool, "true",
       "the critic reads the agents' hidden states without sending gradients "
       "into the policy"},
      {"train.gae_lambda", T::kDouble, "1",
       "a2c: lambda of generalised advantage estimation (1: discounted return "
       "minus the critic's value)",
       0, 1},
      {"train.normalize_advantages", T::kBool, "false",
       "scale advantages to zero mean and unit variance over the alive "
       "agent-steps of a batch"},
      {"train.max_grad_norm", T::kDouble, "0.5",
       "gradient-norm clipping threshold (0: none)", 0, 1e9},
      {"train.gate_warmup", T::kInt, "0",
       "gated kinds: updates at the start during which every gate is held "
       "open and not trained, so the messages become useful before an agent "
       "can learn to close its gate",
       0, kMaxInt},
      {"train.init_from", T::kString, "",
       "checkpoint whose weights (and optimizer state, if it has one) start "
       "this run, to go on training a trained model with a schedule of its "
       "own; its model must have the same parameters (empty: fresh weights)"},
      {"train.bptt", T::kInt, "0",
       "truncated BPTT length in steps (0: whole episode)", 0, kMaxInt},
      {"train.shards", T::kInt, "2",
       "fixed slices of the batch whose gradients are summed in order (part of "
       "the result)",
       1, 4096},
      {"train.threads", T::kInt, "2",
       "slices processed at once (results do not depend on it)", 1, 256},
      {"train.log_interval", T::kInt, "50", "updates between metric rows", 1,
       kMaxInt},
      {"train.checkpoint_interval", T::kInt, "200",
       "updates between checkpoints", 1, kMaxInt},
      {"eval.episodes", T::kInt, "1000",
       "episodes of the final evaluation after training (0: skip)", 0, kMaxInt},
      {"eval.seed", T::kInt, "1000003", "seed of the final evaluation episodes",
       0, kMaxInt},
      {"eval.num_envs", T::kInt, "100",
       "parallel environments during evaluation", 1, 65536},
      {"eval.greedy", T::kBool, "false",
       "evaluate with the most likely action instead of sampling"},
  };
}

std::string scalar_text(const YAML::Node& node, const std::string& key,
                        const std::string& origin) {
  if (!node.IsScalar())
    throw InputError(origin + ": key '" + key + "' must be a scalar value");
  return node.Scalar();
}

}  // namespace

Config::Config() : main_(main_defs(), "config"), env_name_("traffic_junction") {
  env_ = env_params(env_name_);
}

void Config::set(const std::string& key, const std::string& value) {
  if (key == "env.name") {
    env_ = env_params(value);  // throws for an unknown environment
    env_name_ = value;
    return;
  }
  if (key.rfind("env.", 0) == 0) {
    try {
      env_.set(key.substr(4), value);
    } catch (const InputError& e) {
      throw InputError("config key '" + key + "': " + e.what());
    }
    return;
  }
  main_.set(key, value);
}

void Config::apply_overrides(const std::vector<std::string>& overrides) {
  // env.name first, so that other env.* overrides are checked against the right
  // table.
  for (const auto& o : overrides) {
    if (o.rfind("env.name=", 0) == 0) set("env.name", o.substr(9));
  }
  for (const auto& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError("bad override '" + o +
                       "': expected key=value, e.g. train.lr=0.001");
    }
    if (o.rfind("env.name=", 0) == 0) continue;
    set(o.substr(0, eq), o.substr(eq + 1));
  }
}

Config Config::from_yaml(const std::string& text, const std::string& origin,
                         const std::vector<std::string>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(origin + ": invalid YAML: " + e.what());
  }
  Config config;
  if (root.IsNull()) {
    config.apply_overrides(overrides);
    return config;
  }
  if (!root.IsMap()) throw InputError(origin + ": top level must be a mapping");
  // The environment's name decides which env keys exist, so read it first.
  if (root["env"] && root["env"].IsMap() && root["env"]["name"]) {
    try {
      config.set("env.name",
                 scalar_text(root["env"]["name"], "env.name", origin));
    } catch (const InputError& e) {
      throw InputError(origin + ": " + e.what());
    }
  }
  for (const auto& top : root) {
    const std::string section = top.first.as<std::string>();
    if (top.second.IsMap()) {
      for (const auto& kv : top.second) {
        const std::string key = section + "." + kv.first.as<std::string>();
        if (key == "env.name") continue;
        try {
          config.set(key, scalar_text(kv.second, key, origin));
        } catch (const InputError& e) {
          throw InputError(origin + ": " + e.what());
        }
      }
    } else {
      try {
        config.set(section, scalar_text(top.second, section, origin));
      } catch (const InputError& e) {
        throw InputError(origin + ": " + e.what());
      }
    }
  }
  config.apply_overrides(overrides);
  return config;
}

Config Config::load(const std::string& path,
                    const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read config file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return from_yaml(ss.str(), path, overrides);
}

std::string Config::to_yaml() const {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "seed" << YAML::Value << main_.raw("seed");
  out << YAML::Key << "env" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << env_name_;
  for (const auto& d : env_.defs())
    out << YAML::Key << d.name << YAML::Value << env_.raw(d.name);
  out << YAML::EndMap;
  std::string open_section;
  for (const auto& d : main_.defs()) {
    const auto dot = d.name.find('.');
    if (dot == std::string::npos) continue;
    const std::string section = d.name.substr(0, dot);
    if (section != open_section) {
      if (!open_section.empty()) out << YAML::EndMap;
      out << YAML::Key << section << YAML::Value << YAML::BeginMap;
      open_section = section;
    }
    out << YAML::Key << d.name.substr(dot + 1) << YAML::Value
        << main_.raw(d.name);
  }
  if (!open_section.empty()) out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

PolicyOptions Config::policy_options(const EnvSpec& spec) const {
  PolicyOptions o;
  o.dense_dim = spec.dense_dim;
  o.sparse_dim = spec.sparse_dim;
  o.sparse_slots = spec.sparse_slots;
  o.num_actions = spec.num_actions;
  o.critic_hidden = get_int("model.critic_hidden");
  o.comm.kind = get_string("model.comm");
  o.comm.hidden = get_int("model.hidden");
  o.comm.key_dim = get_int("model.key_dim");
  o.comm.value_dim = get_int("model.value_dim");
  o.comm.rounds = get_int("model.rounds");
  o.same_step_rounds = get_string("model.round_timing") == "same_step";
  o.lstm = get_string("model.rnn") == "lstm";
  o.comm.gate_blocks_receiving = get_string("model.gate") == "both";
  o.own_value = get_string("train.algo") == "ic3net";
  const std::string image = get_string("model.image");
  if (get_string("model.encoder") == "conv") {
    if (image.empty())
      throw InputError("model.image: model.encoder conv needs an image shape");
    o.image = parse_image_shape(image, "model.image");
    // Whether the image and the convolutions fit the observation is checked
    // by ImageEncoderImpl, which names the key.
    o.image.layers =
        parse_conv_layers(get_string("model.conv_layers"), "model.conv_layers");
  } else if (!image.empty()) {
    throw InputError("model.image: set only with model.encoder conv");
  }
  return o;
}

}  // namespace tarmac
