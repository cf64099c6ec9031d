// Every shipped config (configs/**.yaml) and every run of every shipped sweep
// spec (experiments/*.yaml with `runs`) is valid: the config with the run's
// overrides loads, and its environment and policy can be built. A typo in a
// key of a spec would otherwise surface only when its sweep reaches that run,
// possibly hours in.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "tarmac/envs/registry.h"
#include "tarmac/models/policy.h"
#include "tarmac/train/config.h"
#include "test_util.h"

namespace tarmac {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> YamlFiles(const std::string& sub, bool recursive) {
  const fs::path dir = fs::path(testing_util::kSourceDir) / sub;
  std::vector<fs::path> files;
  auto add = [&files](const fs::directory_entry& e) {
    if (e.is_regular_file() && e.path().extension() == ".yaml")
      files.push_back(e.path());
  };
  if (recursive) {
    for (const auto& e : fs::recursive_directory_iterator(dir)) add(e);
  } else {
    for (const auto& e : fs::directory_iterator(dir)) add(e);
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Loads `path` with `overrides` and builds its environment and policy.
void ExpectBuilds(const std::string& path,
                  const std::vector<std::string>& overrides) {
  try {
    const Config config = Config::load(path, overrides);
    auto env = make_env(config.env_name(), config.env(), 1);
    Policy policy(config.policy_options(env->spec()));
    EXPECT_GT(policy->parameters().size(), 0u);
  } catch (const std::exception& e) {
    ADD_FAILURE() << e.what();
  }
}

TEST(ShippedConfigs, EveryConfigLoadsAndBuilds) {
  const std::vector<fs::path> files = YamlFiles("configs", true);
  ASSERT_GE(files.size(), 10u);
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    ExpectBuilds(f.string(), {});
  }
}

TEST(ShippedSpecs, EveryRunOfEverySweepSpecLoadsAndBuilds) {
  int specs = 0;
  for (const fs::path& f : YamlFiles("experiments", false)) {
    const YAML::Node spec = YAML::LoadFile(f.string());
    if (!spec["runs"]) continue;  // a paper-numbers file
    SCOPED_TRACE(f.string());
    ++specs;
    ASSERT_TRUE(spec["out"]);
    // Run directories are committed under results/runs (.gitignore keeps
    // their checkpoints out).
    EXPECT_EQ(spec["out"].as<std::string>().rfind("results/runs/", 0), 0u);
    ASSERT_TRUE(spec["seeds"] && spec["seeds"].size() > 0);
    for (const YAML::Node& run : spec["runs"]) {
      const std::string name = run["name"].as<std::string>();
      SCOPED_TRACE(name);
      std::vector<std::string> overrides;
      if (run["overrides"]) {
        for (const YAML::Node& o : run["overrides"])
          overrides.push_back(o.as<std::string>());
      }
      ExpectBuilds(std::string(testing_util::kSourceDir) + "/" +
                       run["config"].as<std::string>(),
                   overrides);
    }
  }
  EXPECT_GE(specs, 5);
}

}  // namespace
}  // namespace tarmac
