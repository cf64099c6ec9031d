// The convolutional observation encoder: shape and layer parsing, the
// [row][col][channel] layout of the image on hand-computed values, config
// errors, and training with it (thread count changes nothing, checkpoints
// reload).
#include "tarmac/models/image_encoder.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "tarmac/eval/evaluate.h"
#include "tarmac/train/checkpoint.h"
#include "tarmac/train/config.h"
#include "tarmac/train/trainer.h"
#include "test_util.h"
#include "torch_test_util.h"

namespace tarmac {
namespace {

using testing_util::MakePolicy;
using testing_util::ReadFile;
using testing_util::SameParameters;
using testing_util::ScratchDir;
using testing_util::ThrowsInputError;

TEST(ImageEncoder, ParsesShapesAndLayers) {
  const ImageEncoderOptions o = parse_image_shape("5x4x3", "k");
  EXPECT_EQ(o.height, 5);
  EXPECT_EQ(o.width, 4);
  EXPECT_EQ(o.channels, 3);
  EXPECT_EQ(o.image_dim(), 60);
  EXPECT_FALSE(parse_image_shape("", "k").enabled());
  const std::vector<ConvLayer> l = parse_conv_layers("16:3:1,32:2:2", "k");
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[1].channels, 32);
  EXPECT_EQ(l[1].kernel, 2);
  EXPECT_EQ(l[1].stride, 2);
  EXPECT_EQ(conv_output_side(5, {l[0]}), 3);
  EXPECT_EQ(conv_output_side(64, l), 31);  // 64 -> 62 -> 31
  EXPECT_EQ(conv_output_side(2, l), 0);
  for (const char* bad : {"5x5", "5x5x0", "axbxc", "5x5x3x1", "5x-5x3"})
    EXPECT_TRUE(ThrowsInputError([&] { parse_image_shape(bad, "model.image"); },
                                 "model.image"))
        << bad;
  for (const char* bad : {"", "16:3", "16:3:0", "16:3:1,", "x:3:1"})
    EXPECT_TRUE(
        ThrowsInputError([&] { parse_conv_layers(bad, "model.conv_layers"); },
                         "model.conv_layers"))
        << bad;
}

// A 2x2 image with 2 channels and one extra dense feature; a 1x1 convolution
// that keeps channel 1 and an identity head, so the output is channel 1 of the
// pixels in row-major order, then the extra feature.
TEST(ImageEncoder, ReadsTheImageRowMajorWithChannelsLast) {
  ImageEncoderOptions image = parse_image_shape("2x2x2", "k");
  image.layers = {{1, 1, 1}};
  ImageEncoder enc(image, /*dense_dim=*/9, /*sparse_dim=*/1, /*out_dim=*/5);
  testing_util::set_linear(*enc, "convs.0",
                           torch::tensor({0.f, 1.f}).reshape({1, 2, 1, 1}),
                           torch::zeros({1}));
  testing_util::set_linear(*enc, "head.dense", torch::eye(5),
                           torch::zeros({5}));
  {
    torch::NoGradGuard g;
    for (auto& p : enc->named_parameters()) {
      if (p.key() == "head.embedding" || p.key() == "head.bias")
        p.value().zero_();
    }
  }
  // dense[(r * 2 + c) * 2 + ch] = 10 * r + 2 * c + ch + 1, then 0.5.
  torch::Tensor dense =
      torch::tensor({{1.f, 2.f, 3.f, 4.f, 11.f, 12.f, 13.f, 14.f, 0.5f}});
  ObsBatch obs{dense, torch::zeros({1, 1}, torch::kInt64), torch::ones({1, 1})};
  torch::Tensor out = enc->forward(obs);
  ASSERT_EQ(out.sizes(), (std::vector<int64_t>{1, 5}));
  const std::vector<float> expected = {2.f, 4.f, 12.f, 14.f, 0.5f};
  for (int i = 0; i < 5; ++i)
    EXPECT_FLOAT_EQ(out[0][i].item<float>(), expected[i]);
  // No rows in, no rows out.
  ObsBatch empty{torch::zeros({0, 9}), torch::zeros({0, 1}, torch::kInt64),
                 torch::zeros({0, 1})};
  EXPECT_EQ(enc->forward(empty).sizes(), (std::vector<int64_t>{0, 5}));
}

Config ShapesConv(const std::vector<std::string>& extra = {}) {
  std::vector<std::string> o = {"model.encoder=conv",
                                "model.image=5x5x3",
                                "model.conv_layers=8:3:1",
                                "model.hidden=16",
                                "model.key_dim=4",
                                "model.value_dim=8",
                                "model.critic_hidden=16",
                                "train.num_envs=4",
                                "train.updates=4",
                                "train.log_interval=2",
                                "train.checkpoint_interval=2",
                                "eval.episodes=10",
                                "eval.num_envs=5"};
  o.insert(o.end(), extra.begin(), extra.end());
  return Config::load(std::string(testing_util::kSourceDir) +
                          "/configs/shapes/s30_red_tarmac.yaml",
                      o);
}

TEST(ImageEncoder, ConfigErrorsNameTheKey) {
  const std::string path = std::string(testing_util::kSourceDir) +
                           "/configs/shapes/s30_red_tarmac.yaml";
  EXPECT_TRUE(ThrowsInputError(
      [&] { MakePolicy(Config::load(path, {"model.encoder=conv"})); },
      "model.image"));
  EXPECT_TRUE(ThrowsInputError(
      [&] {
        MakePolicy(
            Config::load(path, {"model.encoder=conv", "model.image=9x9x3"}));
      },
      "model.image"));
  EXPECT_TRUE(ThrowsInputError(
      [&] {
        MakePolicy(
            Config::load(path, {"model.encoder=conv", "model.image=5x5x3",
                                "model.conv_layers=8:7:1"}));
      },
      "model.conv_layers"));
  EXPECT_TRUE(ThrowsInputError(
      [&] { MakePolicy(Config::load(path, {"model.image=5x5x3"})); },
      "model.image"));
  EXPECT_TRUE(ThrowsInputError(
      [&] { Config::load(path, {"model.encoder=cnn"}); }, "model.encoder"));
}

TEST(ImageEncoder, TrainsTheSameOnOneAndTwoThreadsAndReloads) {
  ScratchDir dir;
  for (const char* threads : {"1", "2"}) {
    Trainer trainer(ShapesConv({std::string("train.threads=") + threads}),
                    dir.Sub(threads), /*resume=*/false, /*progress=*/false);
    ASSERT_TRUE(trainer.run());
  }
  EXPECT_EQ(ReadFile(dir.Sub("1") + "/final_eval.json"),
            ReadFile(dir.Sub("2") + "/final_eval.json"));
  const std::string ckpt = dir.Sub("1") + "/checkpoint.pt";
  const Config stored =
      Config::from_yaml(read_checkpoint_meta(ckpt).config_yaml, ckpt);
  Policy a = MakePolicy(stored), b = MakePolicy(stored);
  load_checkpoint(ckpt, a, nullptr);
  load_checkpoint(dir.Sub("2") + "/checkpoint.pt", b, nullptr);
  EXPECT_TRUE(SameParameters(a, b));
  bool has_conv = false;
  for (const auto& p : a->named_parameters())
    has_conv = has_conv || p.key() == "image_encoder.convs.0.weight";
  EXPECT_TRUE(has_conv);
}

}  // namespace
}  // namespace tarmac
