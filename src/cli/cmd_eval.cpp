#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/commands.h"
#include "cli/validators.h"
#include "tarmac/eval/evaluate.h"
#include "tarmac/train/config.h"
#include "tarmac/util/system_info.h"

namespace tarmac::cli {

void add_eval_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "eval", "Evaluate a checkpoint (decentralized execution)");
  auto ckpt = std::make_shared<std::string>();
  auto episodes = std::make_shared<int>(1000);
  auto seed = std::make_shared<int64_t>(12345);
  auto json = std::make_shared<bool>(false);
  auto greedy = std::make_shared<bool>(false);
  auto num_envs = std::make_shared<int>(100);
  auto threads = std::make_shared<int>(2);
  auto ablation = std::make_shared<std::string>("none");
  cmd->add_option("--checkpoint", *ckpt, "checkpoint file (carries its config)")
      ->required();
  cmd->add_option("--episodes", *episodes, "number of episodes")
      ->check(positive_int());
  cmd->add_option("--seed", *seed, "evaluation seed")
      ->check(non_negative_int());
  cmd->add_flag("--json", *json, "print one JSON object");
  cmd->add_flag("--greedy", *greedy,
                "take the most likely action instead of sampling");
  cmd->add_option("--num-envs", *num_envs, "parallel environments")
      ->check(positive_int());
  cmd->add_option("--threads", *threads,
                  "batches evaluated at once (results do not depend on it)")
      ->check(positive_int());
  cmd->add_option("--ablate-messages", *ablation,
                  "none | zero (every received message is zeros) | shuffle "
                  "(each environment reads the next environment's messages; "
                  "depends on --num-envs): what communication contributes")
      ->check(CLI::IsMember({"none", "zero", "shuffle"}));
  cmd->callback([=] {
    set_compute_threads(1);
    Config config;
    Policy policy = load_checkpoint_policy(*ckpt, &config);
    policy->set_message_ablation(parse_message_ablation(*ablation));
    EvalResult r =
        evaluate(policy, config, *episodes, static_cast<uint64_t>(*seed),
                 *greedy, *num_envs, *threads);
    if (*json) {
      nlohmann::ordered_json j =
          nlohmann::ordered_json::parse(eval_result_json(r));
      if (*ablation != "none") j["message_ablation"] = *ablation;
      std::printf("%s\n", j.dump().c_str());
    } else {
      std::printf("episodes             %d\n", r.episodes);
      if (*ablation != "none")
        std::printf("message_ablation     %s\n", ablation->c_str());
      std::printf("success_rate         %.4f\n", r.success_rate);
      std::printf("mean_reward          %.4f\n", r.mean_reward);
      std::printf("mean_episode_length  %.2f\n", r.mean_episode_length);
      for (const auto& kv : r.env_metrics) {
        if (kv.first != "success")
          std::printf("%-20s %.4f\n", kv.first.c_str(), kv.second);
      }
    }
  });
}

}  // namespace tarmac::cli
