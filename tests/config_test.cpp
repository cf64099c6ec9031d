// Run configuration: defaults, YAML sections, key=value overrides, errors and
// the YAML round trip.
#include "tarmac/train/config.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tarmac/util/params.h"
#include "test_util.h"

namespace tarmac {
namespace {

using testing_util::Contains;
using testing_util::InputErrorMessage;
using testing_util::TinyConfigPath;

// The message of the InputError raised by applying `overrides` to the
// defaults.
std::string override_error(const std::vector<std::string>& overrides) {
  return InputErrorMessage([&] { Config::from_yaml("", "test", overrides); });
}

// The message of the InputError raised by parsing `yaml` from a file named
// `source`.
std::string yaml_error(const std::string& yaml,
                       const std::string& source = "cfg.yaml") {
  return InputErrorMessage([&] { Config::from_yaml(yaml, source); });
}

TEST(Config, DefaultsResolve) {
  const Config c;
  // Every key holds its declared default...
  for (const auto& d : c.main().defs()) {
    EXPECT_EQ(c.main().raw(d.name), d.default_value) << d.name;
  }
  for (const auto& d : c.env().defs()) {
    EXPECT_EQ(c.env().raw(d.name), d.default_value) << "env." << d.name;
  }
  EXPECT_EQ(c.env_name(), "traffic_junction");
  // ...which the typed getters parse (paper settings: TarMAC, hidden 128,
  // RMSProp 7e-4).
  EXPECT_EQ(c.env().get_string("difficulty"), "easy");
  EXPECT_EQ(c.get_string("model.comm"), "tarmac");
  EXPECT_EQ(c.get_int("model.hidden"), 128);
  EXPECT_EQ(c.get_int("model.rounds"), 1);
  EXPECT_DOUBLE_EQ(c.get_double("train.lr"), 0.0007);
  EXPECT_DOUBLE_EQ(c.get_double("train.gamma"), 0.99);
  EXPECT_TRUE(c.get_bool("train.critic_detach"));
  EXPECT_FALSE(c.get_bool("eval.greedy"));
}

TEST(Config, EmptyYamlGivesDefaults) {
  EXPECT_EQ(Config::from_yaml("", "empty").to_yaml(), Config().to_yaml());
  EXPECT_EQ(Config::from_yaml("# only a comment\n", "comment").to_yaml(),
            Config().to_yaml());
}

TEST(Config, YamlSectionsParse) {
  const Config c = Config::from_yaml(
      "seed: 42\n"
      "env:\n"
      "  name: traffic_junction\n"
      "  difficulty: hard\n"
      "  vision: 0\n"
      "model:\n"
      "  comm: commnet\n"
      "  hidden: 32\n"
      "train:\n"
      "  lr: 0.01\n"
      "  normalize_advantages: true\n"
      "eval:\n"
      "  episodes: 7\n",
      "inline");
  EXPECT_EQ(c.get_int("seed"), 42);
  EXPECT_EQ(c.env_name(), "traffic_junction");
  EXPECT_EQ(c.env().get_string("difficulty"), "hard");
  EXPECT_EQ(c.env().get_int("vision"), 0);
  EXPECT_EQ(c.get_string("model.comm"), "commnet");
  EXPECT_EQ(c.get_int("model.hidden"), 32);
  EXPECT_DOUBLE_EQ(c.get_double("train.lr"), 0.01);
  EXPECT_TRUE(c.get_bool("train.normalize_advantages"));
  EXPECT_EQ(c.get_int("eval.episodes"), 7);
  // Keys not in the file keep their defaults.
  EXPECT_EQ(c.main().raw("model.key_dim"),
            Config().main().raw("model.key_dim"));
  EXPECT_EQ(c.main().raw("train.num_envs"),
            Config().main().raw("train.num_envs"));
}

TEST(Config, LoadsTinyConfigFile) {
  const Config c = Config::load(TinyConfigPath());
  EXPECT_EQ(c.get_int("seed"), 7);
  EXPECT_EQ(c.get_int("model.rounds"), 2);
  EXPECT_EQ(c.get_int("model.hidden"), 16);
  EXPECT_EQ(c.get_int("train.num_envs"), 4);
  EXPECT_EQ(c.get_int("train.updates"), 6);
  EXPECT_EQ(c.get_int("eval.num_envs"), 10);
}

TEST(Config, OverridesApplyAfterYamlAndInOrder) {
  const Config c = Config::load(
      TinyConfigPath(),
      {"train.lr=0.1", "model.hidden=24", "train.lr=0.2", "seed=3"});
  EXPECT_DOUBLE_EQ(c.get_double("train.lr"), 0.2);  // the last one wins
  EXPECT_EQ(c.get_int("model.hidden"), 24);         // overrides the file's 16
  EXPECT_EQ(c.get_int("seed"), 3);                  // overrides the file's 7
  EXPECT_EQ(c.get_int("model.rounds"),
            2);  // untouched keys keep the file's value
}

TEST(Config, EnvOverrides) {
  const Config c = Config::load(TinyConfigPath(),
                                {"env.difficulty=medium", "env.max_steps=12"});
  EXPECT_EQ(c.env().get_string("difficulty"), "medium");
  EXPECT_EQ(c.env().get_int("max_steps"), 12);
}

TEST(Config, EnvNameOverrideResetsEnvParams) {
  // env.name resets the environment's parameters to that environment's
  // defaults...
  const Config reset = Config::from_yaml("env:\n  difficulty: hard\n", "inline",
                                         {"env.name=traffic_junction"});
  EXPECT_EQ(reset.env_name(), "traffic_junction");
  EXPECT_EQ(reset.env().get_string("difficulty"), "easy");
  // ...and is applied before the other env.* overrides, wherever it appears.
  const Config after = Config::from_yaml(
      "", "inline", {"env.difficulty=hard", "env.name=traffic_junction"});
  EXPECT_EQ(after.env().get_string("difficulty"), "hard");
}

TEST(Config, SetNamesEnvironmentInError) {
  const std::string msg = override_error({"env.name=no_such_env"});
  EXPECT_TRUE(Contains(msg, "no_such_env"));
  EXPECT_TRUE(
      Contains(msg, "traffic_junction"));  // lists the known environments
}

TEST(Config, UnknownTopLevelKey) {
  const std::string msg = yaml_error("bogus: 1\n");
  EXPECT_TRUE(Contains(msg, "'bogus'"));
  EXPECT_TRUE(Contains(msg, "cfg.yaml"));
  EXPECT_TRUE(Contains(override_error({"bogus=1"}), "'bogus'"));
}

TEST(Config, UnknownSection) {
  EXPECT_TRUE(Contains(yaml_error("optim:\n  lr: 1\n"), "'optim.lr'"));
}

TEST(Config, UnknownTrainKey) {
  EXPECT_TRUE(Contains(override_error({"train.foo=1"}), "'train.foo'"));
  const std::string msg = yaml_error("train:\n  foo: 1\n");
  EXPECT_TRUE(Contains(msg, "'train.foo'"));
  EXPECT_TRUE(Contains(msg, "cfg.yaml"));
}

TEST(Config, UnknownEnvKey) {
  // Environment keys are checked against the environment's own table, whose
  // errors name the key within that environment ("traffic_junction key 'foo'").
  const std::string msg = override_error({"env.foo=1"});
  EXPECT_TRUE(Contains(msg, "'foo'"));
  EXPECT_TRUE(Contains(msg, "traffic_junction"));
  EXPECT_TRUE(Contains(yaml_error("env:\n  foo: 1\n"), "'foo'"));
}

TEST(Config, BadValueType) {
  const std::string msg = override_error({"train.lr=abc"});
  EXPECT_TRUE(Contains(msg, "'train.lr'"));
  EXPECT_TRUE(Contains(msg, "'abc'"));
  EXPECT_TRUE(
      Contains(override_error({"train.num_envs=1.5"}), "'train.num_envs'"));
  EXPECT_TRUE(Contains(override_error({"train.num_envs=99999999999999999999"}),
                       "'train.num_envs'"));
  EXPECT_TRUE(Contains(override_error({"train.lr="}), "'train.lr'"));
  EXPECT_TRUE(Contains(override_error({"train.critic_detach=maybe"}),
                       "'train.critic_detach'"));
  EXPECT_TRUE(Contains(yaml_error("model:\n  hidden: [1, 2]\n", "c.yaml"),
                       "'model.hidden'"));
}

TEST(Config, OutOfRange) {
  const std::string msg = override_error({"train.num_envs=0"});
  EXPECT_TRUE(Contains(msg, "'train.num_envs'"));
  EXPECT_TRUE(Contains(msg, "must be in"));
  EXPECT_TRUE(Contains(override_error({"train.gamma=1.5"}), "'train.gamma'"));
  EXPECT_TRUE(Contains(override_error({"seed=-1"}), "'seed'"));
  EXPECT_TRUE(Contains(override_error({"env.vision=9"}), "'vision'"));
}

// Params::set compares `v < min || v > max`, which lets NaN through every
// numeric range; see the report (src/tarmac/util/params.cpp). Enable once the
// check rejects NaN.
TEST(Config, NanIsOutOfRange) {
  EXPECT_TRUE(Contains(override_error({"train.lr=nan"}), "'train.lr'"));
  EXPECT_TRUE(Contains(override_error({"train.gamma=nan"}), "'train.gamma'"));
}

TEST(Config, BadChoice) {
  const std::string msg = override_error({"model.comm=telepathy"});
  EXPECT_TRUE(Contains(msg, "'model.comm'"));
  EXPECT_TRUE(Contains(msg, "telepathy"));
  EXPECT_TRUE(Contains(msg, "commnet"));  // lists the choices
}

TEST(Config, BadDifficulty) {
  const std::string msg = override_error({"env.difficulty=extreme"});
  EXPECT_TRUE(Contains(msg, "'difficulty'"));
  EXPECT_TRUE(Contains(msg, "extreme"));
  EXPECT_TRUE(Contains(InputErrorMessage([] {
                         Config::load(TinyConfigPath(),
                                      {"env.difficulty=extreme"});
                       }),
                       "'difficulty'"));
}

TEST(Config, MalformedOverride) {
  EXPECT_TRUE(Contains(override_error({"trainlr"}), "'trainlr'"));
  EXPECT_TRUE(Contains(override_error({"=5"}), "'=5'"));
  // A bad override is reported even after valid ones.
  EXPECT_TRUE(
      Contains(override_error({"train.lr=0.1", "trainlr"}), "'trainlr'"));
}

TEST(Config, MissingConfigFile) {
  const std::string path = "/nonexistent/dir/missing_config.yaml";
  EXPECT_TRUE(Contains(InputErrorMessage([&] { Config::load(path); }), path));
}

TEST(Config, InvalidYaml) {
  const std::string msg = yaml_error("train: [1, 2\n  lr: :\n", "broken.yaml");
  EXPECT_TRUE(Contains(msg, "broken.yaml"));
  EXPECT_TRUE(Contains(msg, "invalid YAML"));
  EXPECT_TRUE(Contains(yaml_error("- 1\n- 2\n", "list.yaml"), "list.yaml"));
}

TEST(Config, ErrorsAreInputErrors) {
  EXPECT_THROW(Config::from_yaml("", "t", {"train.foo=1"}), InputError);
  EXPECT_THROW(Config::from_yaml("", "t", {"train.lr=abc"}), InputError);
  EXPECT_THROW(Config::from_yaml("", "t", {"trainlr"}), InputError);
  EXPECT_THROW(Config::from_yaml("{", "t"), InputError);
  EXPECT_THROW(Config::load("/nonexistent.yaml"), InputError);
  Config c;
  EXPECT_THROW(c.set("model.comm", "telepathy"), InputError);
  // A failed set leaves the old value.
  EXPECT_EQ(c.get_string("model.comm"), "tarmac");
}

TEST(Config, YamlRoundTrip) {
  for (const Config& c :
       {Config(), Config::load(TinyConfigPath()),
        Config::load(
            TinyConfigPath(),
            {"train.lr=1e-05", "env.difficulty=hard", "model.comm=none",
             "train.critic_detach=false", "eval.greedy=true", "seed=0"})}) {
    const std::string yaml = c.to_yaml();
    const Config back = Config::from_yaml(yaml, "round trip");
    EXPECT_EQ(back.to_yaml(), yaml);
    EXPECT_EQ(back.env_name(), c.env_name());
    EXPECT_EQ(back.env().get_string("difficulty"),
              c.env().get_string("difficulty"));
    EXPECT_DOUBLE_EQ(back.get_double("train.lr"), c.get_double("train.lr"));
    EXPECT_EQ(back.get_bool("train.critic_detach"),
              c.get_bool("train.critic_detach"));
  }
}

TEST(Config, ToYamlListsEveryKey) {
  const Config config;
  const std::string yaml = config.to_yaml();
  for (const auto& d : config.main().defs()) {
    const auto dot = d.name.find('.');
    const std::string leaf =
        dot == std::string::npos ? d.name : d.name.substr(dot + 1);
    EXPECT_TRUE(Contains(yaml, leaf + ":")) << d.name;
  }
  EXPECT_TRUE(Contains(yaml, "name: traffic_junction"));
  EXPECT_TRUE(Contains(yaml, "difficulty: easy"));
}

}  // namespace
}  // namespace tarmac
