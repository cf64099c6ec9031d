// Checkpoints: parameters, optimizer state and metadata survive a save/load
// round trip; missing, corrupt and mismatched files are InputErrors naming the
// file; writes leave no temporary file.
#include "tarmac/train/checkpoint.h"

#include <gtest/gtest.h>
#include <torch/torch.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "tarmac/envs/registry.h"
#include "tarmac/eval/evaluate.h"
#include "tarmac/train/config.h"
#include "tarmac/train/rollout.h"
#include "tarmac/util/params.h"

namespace tarmac {
namespace {

namespace fs = std::filesystem;

const std::string kTinyPath =
    std::string(TARMAC_SOURCE_DIR) + "/configs/test/tiny.yaml";

::testing::AssertionResult Contains(const std::string& text,
                                    const std::string& part) {
  if (text.find(part) != std::string::npos)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "\"" << text << "\" does not contain \"" << part << "\"";
}

// The message of the InputError raised by `fn`, or a marker when nothing (or
// something else) was thrown.
template <typename Fn>
std::string input_error_message(Fn fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("<not an InputError: ") + e.what() + ">";
  }
  return "<no exception>";
}

// A fresh directory for the current test, removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::path(::testing::TempDir()) /
            (std::string("tarmac_") + info->test_suite_name() + "_" +
             info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const {
    return (path_ / name).string();
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

Policy make_policy(const Config& config, uint64_t seed) {
  torch::manual_seed(seed);
  auto probe = make_env(config.env_name(), config.env(), 1);
  return Policy(config.policy_options(probe->spec()));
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

// True when both policies have the same parameter and buffer names with equal
// values.
::testing::AssertionResult same_parameters(Policy& a, Policy& b) {
  auto pa = a->named_parameters();
  auto pb = b->named_parameters();
  if (pa.size() != pb.size())
    return ::testing::AssertionFailure() << "parameter counts differ";
  for (const auto& p : pa) {
    const torch::Tensor* q = pb.find(p.key());
    if (q == nullptr)
      return ::testing::AssertionFailure() << "missing " << p.key();
    if (!p.value().sizes().equals(q->sizes()) || !torch::equal(p.value(), *q)) {
      return ::testing::AssertionFailure()
             << "parameter " << p.key() << " differs";
    }
  }
  auto ba = a->named_buffers();
  auto bb = b->named_buffers();
  for (const auto& p : ba) {
    const torch::Tensor* q = bb.find(p.key());
    if (q == nullptr || !torch::equal(p.value(), *q)) {
      return ::testing::AssertionFailure()
             << "buffer " << p.key() << " differs";
    }
  }
  return ::testing::AssertionSuccess();
}

CheckpointMeta meta_for(const Config& config) {
  CheckpointMeta meta;
  meta.update = 4;
  meta.env_steps = 321;
  meta.config_yaml = config.to_yaml();
  return meta;
}

std::vector<char> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in),
                           std::istreambuf_iterator<char>());
}

void write_bytes(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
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

class CheckpointTest : public ::testing::Test {
 protected:
  Config config_ = Config::load(kTinyPath);
  ScratchDir dir_;
  std::string path_ = dir_.file("checkpoint.pt");
};

TEST_F(CheckpointTest, ParametersAndOutputsRoundTrip) {
  Policy saved = make_policy(config_, 1);
  Policy loaded = make_policy(config_, 2);
  ASSERT_FALSE(same_parameters(saved, loaded))
      << "different seeds should give different weights";
  ASSERT_FALSE(
      torch::equal(step_logits(saved, config_), step_logits(loaded, config_)));

  save_checkpoint(path_, saved, nullptr, meta_for(config_));
  load_checkpoint(path_, loaded, nullptr);

  EXPECT_TRUE(same_parameters(saved, loaded));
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
  EXPECT_TRUE(same_parameters(reference, resumed));

  // Control: the same parameters with a fresh optimizer take a different step,
  // so the comparison above does depend on the restored state.
  Policy fresh = make_policy(config_, 3);
  auto fresh_opt = make_optimizer(fresh);
  load_checkpoint(path_, fresh, nullptr);
  optimizer_step(fresh, *fresh_opt);
  EXPECT_FALSE(same_parameters(reference, fresh));
}

TEST_F(CheckpointTest, MetadataRoundTrip) {
  Policy policy = make_policy(config_, 1);
  auto opt = make_optimizer(policy);
  CheckpointMeta meta;
  meta.update = 123456;
  meta.env_steps = int64_t{5} << 33;  // does not fit in 32 bits
  meta.config_yaml =
      Config::load(kTinyPath, {"model.comm=mean", "seed=99"}).to_yaml();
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
  EXPECT_TRUE(same_parameters(second, loaded));
}

TEST_F(CheckpointTest, MissingFileNamesPath) {
  const std::string missing = dir_.file("no_such_checkpoint.pt");
  Policy policy = make_policy(config_, 1);
  EXPECT_TRUE(Contains(
      input_error_message([&] { read_checkpoint_meta(missing); }), missing));
  EXPECT_TRUE(Contains(
      input_error_message([&] { load_checkpoint(missing, policy, nullptr); }),
      missing));
}

TEST_F(CheckpointTest, GarbageFileIsInputError) {
  std::mt19937 gen(7);
  std::vector<char> garbage(4096);
  for (char& c : garbage) c = static_cast<char>(gen() & 0xff);
  write_bytes(path_, garbage);
  Policy policy = make_policy(config_, 1);
  EXPECT_TRUE(Contains(
      input_error_message([&] { read_checkpoint_meta(path_); }), path_));
  EXPECT_TRUE(Contains(
      input_error_message([&] { load_checkpoint(path_, policy, nullptr); }),
      path_));

  write_bytes(path_, {});
  EXPECT_TRUE(Contains(
      input_error_message([&] { read_checkpoint_meta(path_); }), path_));
}

TEST_F(CheckpointTest, TruncatedFileIsInputError) {
  Policy policy = make_policy(config_, 1);
  auto opt = make_optimizer(policy);
  save_checkpoint(path_, policy, opt.get(), meta_for(config_));
  const std::vector<char> bytes = read_bytes(path_);
  ASSERT_GT(bytes.size(), 1000u);
  for (size_t keep : {bytes.size() / 2, bytes.size() - 22, size_t{10}}) {
    write_bytes(path_, std::vector<char>(bytes.begin(), bytes.begin() + keep));
    EXPECT_TRUE(Contains(
        input_error_message([&] { read_checkpoint_meta(path_); }), path_))
        << "kept " << keep << " of " << bytes.size() << " bytes";
    Policy target = make_policy(config_, 2);
    auto target_opt = make_optimizer(target);
    EXPECT_TRUE(Contains(input_error_message([&] {
                           load_checkpoint(path_, target, target_opt.get());
                         }),
                         path_))
        << "kept " << keep << " of " << bytes.size() << " bytes";
  }
}

TEST_F(CheckpointTest, ArchiveWithoutMetadataIsInputError) {
  Policy policy = make_policy(config_, 1);
  torch::serialize::OutputArchive archive;
  torch::serialize::OutputArchive model;
  policy->save(model);
  archive.write("model", model);
  archive.save_to(path_);
  EXPECT_TRUE(Contains(
      input_error_message([&] { read_checkpoint_meta(path_); }), path_));
}

TEST_F(CheckpointTest, UnsupportedFormatVersionIsInputError) {
  Policy policy = make_policy(config_, 1);
  torch::serialize::OutputArchive archive;
  torch::serialize::OutputArchive model;
  policy->save(model);
  archive.write("model", model);
  archive.write("format_version", torch::tensor(int64_t{99}));
  archive.write("update", torch::tensor(int64_t{1}));
  archive.write("env_steps", torch::tensor(int64_t{1}));
  archive.write("config", torch::zeros({0}, torch::kUInt8));
  archive.save_to(path_);
  const std::string msg =
      input_error_message([&] { read_checkpoint_meta(path_); });
  EXPECT_TRUE(Contains(msg, path_));
  EXPECT_TRUE(Contains(msg, "99"));
}

TEST_F(CheckpointTest, DifferentCommModuleIsInputError) {
  Policy policy = make_policy(config_, 1);
  save_checkpoint(path_, policy, nullptr, meta_for(config_));
  const Config other = Config::load(kTinyPath, {"model.comm=commnet"});
  Policy target = make_policy(other, 2);
  EXPECT_TRUE(Contains(
      input_error_message([&] { load_checkpoint(path_, target, nullptr); }),
      path_));
}

TEST_F(CheckpointTest, MissingOptimizerStateIsInputError) {
  Policy policy = make_policy(config_, 1);
  save_checkpoint(path_, policy, nullptr, meta_for(config_));
  Policy target = make_policy(config_, 2);
  auto opt = make_optimizer(target);
  EXPECT_TRUE(Contains(
      input_error_message([&] { load_checkpoint(path_, target, opt.get()); }),
      path_));
}

// load_checkpoint does not compare shapes: torch's InputArchive::read replaces
// each parameter with the stored tensor (Tensor::set_), so a checkpoint from a
// hidden-16 model loads into a hidden-24 policy without error and fails later
// inside the GRU with a c10::Error. See the report
// (src/tarmac/train/checkpoint.cpp, load_checkpoint). Enable once shapes are
// checked.
TEST_F(CheckpointTest, DifferentHiddenSizeIsInputError) {
  Policy policy = make_policy(config_, 1);
  save_checkpoint(path_, policy, nullptr, meta_for(config_));
  const Config other = Config::load(kTinyPath, {"model.hidden=24"});
  Policy target = make_policy(other, 2);
  EXPECT_TRUE(Contains(
      input_error_message([&] { load_checkpoint(path_, target, nullptr); }),
      path_));
}

}  // namespace
}  // namespace tarmac
