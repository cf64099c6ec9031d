// Checkpoints: parameters, optimizer state and metadata survive a save/load
// round trip; missing, corrupt and mismatched files are InputErrors naming the
// file; writes leave no temporary file.
#include "tarmac/train/checkpoint.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "tarmac/envs/registry.h"
#include "tarmac/eval/evaluate.h"
#include "tarmac/train/config.h"
#include "tarmac/train/rollout.h"
#include "test_util.h"

namespace tarmac {
namespace {

namespace fs = std::filesystem;

using testing_util::Contains;
using testing_util::InputErrorMessage;
using testing_util::MakePolicy;
using testing_util::ReadFile;
using testing_util::SameParameters;
using testing_util::ScratchDir;
using testing_util::ThrowsInputError;
using testing_util::TinyConfig;
using testing_util::WriteFile;

// A newly initialised policy for `config`, its weights drawn from `seed`.
Policy make_policy(const Config& config, uint64_t seed) {
  torch::manual_seed(seed);
  return MakePolicy(config);
}

std::unique_ptr<torch::optim::RMSprop> make_optimizer(Policy& policy) {
  return std::make_unique<torch::optim::RMSprop>(
      policy->parameters(),
      torch::optim::RMSpropOptions(0.01).alpha(0.9).eps(1e-5));
}

// One optimizer step on a loss whose gradient is non-zero for every parameter.
void optimizer_step(Policy& policy, torch::optim::Optimizer& optimizer) {
  optimizer.zero_grad();
  torch::Tensor loss = torch::zeros({});
  for (const auto& p : policy->parameters())
    loss = loss + (p - 0.25).pow(2).sum();
  loss.backward();
  optimizer.step();
}

CheckpointMeta meta_for(const Config& config) {
  CheckpointMeta meta;
  meta.update = 4;
  meta.env_steps = 321;
  meta.config_yaml = config.to_yaml();
  return meta;
}

// Logits of one policy step on observations of a few environments after some
// steps (so that cars are on the grid).
torch::Tensor step_logits(Policy& policy, const Config& config) {
  auto env = make_env(config.env_name(), config.env(), 3);
  const EnvSpec& s = env->spec();
  for (int e = 0; e < s.num_envs; ++e) env->reset(e, 100 + e);
  std::vector<int32_t> gas(static_cast<size_t>(s.num_envs) * s.max_agents, 0);
  for (int t = 0; t < 4; ++t) env->step(gas.data());
  torch::Tensor alive =
      torch::from_blob(const_cast<uint8_t*>(env->alive()),
                       {s.num_envs, s.max_agents}, torch::kUInt8)
          .to(torch::kFloat32);
  EXPECT_GT(alive.sum().item<double>(), 0)
      << "no agent alive: the comparison would be vacuous";
  torch::NoGradGuard no_grad;
  PolicyState state = policy->initial_state(s.num_envs, s.max_agents);
  PolicyStep out = policy->step(observation_tensors(*env), alive, state);
  // A second step, so that the messages of the first one are read too.
  out = policy->step(observation_tensors(*env), alive, out.next);
  return out.logits;
}

// An archive holding only the parameters of `policy`, under "model".
torch::serialize::OutputArchive model_only_archive(Policy& policy) {
  torch::serialize::OutputArchive archive;
  torch::serialize::OutputArchive model;
  policy->save(model);
  archive.write("model", model);
  return archive;
}

class CheckpointTest : public ::testing::Test {
 protected:
  // Succeeds when reading the metadata of `path` is an InputError naming it.
  static ::testing::AssertionResult meta_is_input_error(
      const std::string& path) {
    return ThrowsInputError([&] { read_checkpoint_meta(path); }, path);
  }

  // Succeeds when loading `path` into a fresh policy of `config` (restoring an
  // optimizer too if `with_optimizer`) is an InputError naming it.
  static ::testing::AssertionResult load_is_input_error(const std::string& path,
                                                        const Config& config,
                                                        bool with_optimizer) {
    Policy target = make_policy(config, 2);
    std::unique_ptr<torch::optim::RMSprop> optimizer;
    if (with_optimizer) optimizer = make_optimizer(target);
    return ThrowsInputError(
        [&] { load_checkpoint(path, target, optimizer.get()); }, path);
  }

  // Saves a policy of config_ to path_ without optimizer state.
  void save_without_optimizer() {
    Policy policy = make_policy(config_, 1);
    save_checkpoint(path_, policy, nullptr, meta_for(config_));
  }

  Config config_ = TinyConfig();
  ScratchDir dir_;
  std::string path_ = dir_.Sub("checkpoint.pt");
};

TEST_F(CheckpointTest, ParametersAndOutputsRoundTrip) {
  Policy saved = make_policy(config_, 1);
  Policy loaded = make_policy(config_, 2);
  ASSERT_FALSE(SameParameters(saved, loaded))
      << "different seeds should give different weights";
  ASSERT_FALSE(
      torch::equal(step_logits(saved, config_), step_logits(loaded, config_)));

  save_checkpoint(path_, saved, nullptr, meta_for(config_));
  load_checkpoint(path_, loaded, nullptr);

  EXPECT_TRUE(SameParameters(saved, loaded));
  EXPECT_TRUE(
      torch::equal(step_logits(saved, config_), step_logits(loaded, config_)));
  const EvalResult a = evaluate(saved, config_, 6, 5, /*greedy=*/false, 3);
  const EvalResult b = evaluate(loaded, config_, 6, 5, /*greedy=*/false, 3);
  EXPECT_EQ(eval_result_json(a), eval_result_json(b));
}

TEST_F(CheckpointTest, OptimizerStateRoundTrip) {
  Policy reference = make_policy(config_, 1);
  auto reference_opt = make_optimizer(reference);
  optimizer_step(
      reference,
      *reference_opt);  // the RMSProp running averages are now non-zero
  save_checkpoint(path_, reference, reference_opt.get(), meta_for(config_));
  optimizer_step(reference, *reference_opt);  // the uninterrupted second step

  Policy resumed = make_policy(config_, 2);
  auto resumed_opt = make_optimizer(resumed);
  load_checkpoint(path_, resumed, resumed_opt.get());
  optimizer_step(resumed, *resumed_opt);
  EXPECT_TRUE(SameParameters(reference, resumed));

  // Control: the same parameters with a fresh optimizer take a different step,
  // so the comparison above does depend on the restored state.
  Policy fresh = make_policy(config_, 3);
  auto fresh_opt = make_optimizer(fresh);
  load_checkpoint(path_, fresh, nullptr);
  optimizer_step(fresh, *fresh_opt);
  EXPECT_FALSE(SameParameters(reference, fresh));
}

TEST_F(CheckpointTest, MetadataRoundTrip) {
  Policy policy = make_policy(config_, 1);
  auto opt = make_optimizer(policy);
  CheckpointMeta meta;
  meta.update = 123456;
  meta.env_steps = int64_t{5} << 33;  // does not fit in 32 bits
  meta.config_yaml = TinyConfig({"model.comm=mean", "seed=99"}).to_yaml();
  save_checkpoint(path_, policy, opt.get(), meta);

  const CheckpointMeta back = read_checkpoint_meta(path_);
  EXPECT_EQ(back.update, meta.update);
  EXPECT_EQ(back.env_steps, meta.env_steps);
  EXPECT_EQ(back.config_yaml, meta.config_yaml);
  const Config stored = Config::from_yaml(back.config_yaml, path_);
  EXPECT_EQ(stored.get_string("model.comm"), "mean");
  EXPECT_EQ(stored.get_int("seed"), 99);
}

TEST_F(CheckpointTest, OverwritesAtomicallyWithoutTemporaryFile) {
  Policy first = make_policy(config_, 1);
  Policy second = make_policy(config_, 2);
  auto opt = make_optimizer(first);
  save_checkpoint(path_, first, opt.get(), meta_for(config_));
  CheckpointMeta later = meta_for(config_);
  later.update = 8;
  save_checkpoint(path_, second, nullptr, later);

  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir_.path())) {
    names.push_back(entry.path().filename().string());
  }
  EXPECT_EQ(names, std::vector<std::string>{"checkpoint.pt"});
  EXPECT_EQ(read_checkpoint_meta(path_).update, 8);
  Policy loaded = make_policy(config_, 3);
  load_checkpoint(path_, loaded, nullptr);
  EXPECT_TRUE(SameParameters(second, loaded));
}

TEST_F(CheckpointTest, MissingFileNamesPath) {
  const std::string missing = dir_.Sub("no_such_checkpoint.pt");
  EXPECT_TRUE(meta_is_input_error(missing));
  EXPECT_TRUE(load_is_input_error(missing, config_, /*with_optimizer=*/false));
}

TEST_F(CheckpointTest, GarbageFileIsInputError) {
  std::mt19937 gen(7);
  std::string garbage(4096, '\0');
  for (char& c : garbage) c = static_cast<char>(gen() & 0xff);
  WriteFile(path_, garbage);
  EXPECT_TRUE(meta_is_input_error(path_));
  EXPECT_TRUE(load_is_input_error(path_, config_, /*with_optimizer=*/false));

  WriteFile(path_, "");
  EXPECT_TRUE(meta_is_input_error(path_));
}

TEST_F(CheckpointTest, TruncatedFileIsInputError) {
  Policy policy = make_policy(config_, 1);
  auto opt = make_optimizer(policy);
  save_checkpoint(path_, policy, opt.get(), meta_for(config_));
  const std::string bytes = ReadFile(path_);
  ASSERT_GT(bytes.size(), 1000u);
  for (size_t keep : {bytes.size() / 2, bytes.size() - 22, size_t{10}}) {
    WriteFile(path_, bytes.substr(0, keep));
    EXPECT_TRUE(meta_is_input_error(path_))
        << "kept " << keep << " of " << bytes.size() << " bytes";
    EXPECT_TRUE(load_is_input_error(path_, config_, /*with_optimizer=*/true))
        << "kept " << keep << " of " << bytes.size() << " bytes";
  }
}

TEST_F(CheckpointTest, ArchiveWithoutMetadataIsInputError) {
  Policy policy = make_policy(config_, 1);
  model_only_archive(policy).save_to(path_);
  EXPECT_TRUE(meta_is_input_error(path_));
}

TEST_F(CheckpointTest, UnsupportedFormatVersionIsInputError) {
  Policy policy = make_policy(config_, 1);
  torch::serialize::OutputArchive archive = model_only_archive(policy);
  archive.write("format_version", torch::tensor(int64_t{99}));
  archive.write("update", torch::tensor(int64_t{1}));
  archive.write("env_steps", torch::tensor(int64_t{1}));
  archive.write("config", torch::zeros({0}, torch::kUInt8));
  archive.save_to(path_);
  const std::string msg =
      InputErrorMessage([&] { read_checkpoint_meta(path_); });
  EXPECT_TRUE(Contains(msg, path_));
  EXPECT_TRUE(Contains(msg, "99"));
}

TEST_F(CheckpointTest, DifferentCommModuleIsInputError) {
  save_without_optimizer();
  EXPECT_TRUE(load_is_input_error(path_, TinyConfig({"model.comm=commnet"}),
                                  /*with_optimizer=*/false));
}

TEST_F(CheckpointTest, MissingOptimizerStateIsInputError) {
  save_without_optimizer();
  EXPECT_TRUE(load_is_input_error(path_, config_, /*with_optimizer=*/true));
}

// torch's InputArchive::read replaces each parameter with the stored tensor
// whatever its shape; load_checkpoint compares the shapes itself.
TEST_F(CheckpointTest, DifferentHiddenSizeIsInputError) {
  save_without_optimizer();
  EXPECT_TRUE(load_is_input_error(path_, TinyConfig({"model.hidden=24"}),
                                  /*with_optimizer=*/false));
}

// A checkpoint with modules the config's model lacks (same-step rounds of a
// CommNet model, loaded with the paper's round timing) is refused by name.
TEST_F(CheckpointTest, ExtraModulesAreInputError) {
  const Config same = TinyConfig(
      {"model.comm=commnet", "model.rounds=2", "model.round_timing=same_step"});
  Policy policy = make_policy(same, 1);
  save_checkpoint(path_, policy, nullptr, meta_for(same));
  Policy next =
      make_policy(TinyConfig({"model.comm=commnet", "model.rounds=2"}), 2);
  EXPECT_TRUE(ThrowsInputError([&] { load_checkpoint(path_, next, nullptr); },
                               "round2_comm"));
  Policy again = make_policy(same, 2);
  load_checkpoint(path_, again, nullptr);  // accepted
  EXPECT_TRUE(testing_util::SameParameters(policy, again));
}

}  // namespace
}  // namespace tarmac
