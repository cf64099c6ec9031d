// Every model shipped in models/ reproduces its recorded final evaluation
// exactly: `tarmac eval` with the episodes and seed of NAME.final_eval.json
// (or of the smaller NAME.check_eval.json, where one is shipped) and
// NAME.config.yaml gives the same numbers, so the figures in models/README.md
// stay true as the code changes.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tarmac/train/config.h"
#include "test_util.h"

namespace tarmac {
namespace {

std::vector<std::string> ShippedModels() {
  std::vector<std::string> names;
  const std::string dir = std::string(testing_util::kSourceDir) + "/models";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::filesystem::path p = entry.path();
    if (p.extension() == ".pt") names.push_back(p.stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

TEST(ShippedModels, EachHasItsFilesAndReproducesItsFinalEvaluation) {
  const std::vector<std::string> names = ShippedModels();
  ASSERT_FALSE(names.empty());
  testing_util::ScratchDir scratch;
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    const std::string base =
        std::string(testing_util::kSourceDir) + "/models/" + name;
    for (const char* ext : {".config.yaml", ".metrics.csv", ".final_eval.json"})
      ASSERT_TRUE(std::filesystem::exists(base + ext)) << base << ext;
    // A model whose final evaluation takes minutes (the house: 500-step
    // episodes of rendered frames) ships a smaller one of the same seed as
    // NAME.check_eval.json, which the test reproduces instead.
    const std::string check = std::filesystem::exists(base + ".check_eval.json")
                                  ? base + ".check_eval.json"
                                  : base + ".final_eval.json";
    const nlohmann::json recorded =
        nlohmann::json::parse(testing_util::ReadFile(check));
    const Config config = Config::load(base + ".config.yaml");
    const testing_util::CommandResult r = testing_util::RunCli(
        "eval --checkpoint models/" + name + ".pt --json --episodes " +
            std::to_string(recorded["episodes"].get<int>()) + " --seed " +
            std::to_string(config.get_int("eval.seed")),
        scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json now = nlohmann::json::parse(r.out);
    EXPECT_EQ(now["success_rate"], recorded["success_rate"]);
    EXPECT_EQ(now["mean_reward"], recorded["mean_reward"]);
    EXPECT_EQ(now, recorded);
  }
}

}  // namespace
}  // namespace tarmac
