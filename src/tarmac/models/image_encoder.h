// Convolutional observation encoder for environments whose dense observation
// starts with an image (SHAPES: the 5x5 RGB patch; first-person frames): the
// first H*W*C dense features, stored [row][col][channel], go through a small
// stack of convolutions (each followed by a ReLU), and the flattened result,
// the remaining dense features and the sparse part feed a SparseEncoder
// (encoder.h). This is the "small convolution" of the paper's SHAPES and
// House3D agents; the GRU, the communication modules and the critic are
// unchanged.
#ifndef TARMAC_MODELS_IMAGE_ENCODER_H_
#define TARMAC_MODELS_IMAGE_ENCODER_H_

#include <torch/torch.h>

#include <string>
#include <vector>

#include "tarmac/models/encoder.h"

namespace tarmac {

// One convolution: `channels` output channels, a `kernel` x `kernel` window,
// `stride`, no padding.
struct ConvLayer {
  int channels = 16;
  int kernel = 3;
  int stride = 1;
};

// Where the image is and how it is convolved; height 0 means no image (the
// plain SparseEncoder is used).
struct ImageEncoderOptions {
  int height = 0, width = 0, channels = 0;
  std::vector<ConvLayer> layers;
  bool enabled() const { return height > 0; }
  int image_dim() const { return height * width * channels; }
};

// Parses an image shape "HxWxC" (e.g. "5x5x3"); "" gives a disabled shape.
// Throws InputError naming `key` for anything else.
ImageEncoderOptions parse_image_shape(const std::string& text,
                                      const std::string& key);

// Parses a conv stack "channels:kernel:stride,..." (e.g. "16:3:1,32:3:2").
// Throws InputError naming `key` for a malformed or empty list.
std::vector<ConvLayer> parse_conv_layers(const std::string& text,
                                         const std::string& key);

// Side of the output of `layers` applied to a side of `input`; <= 0 if some
// kernel does not fit.
int conv_output_side(int input, const std::vector<ConvLayer>& layers);

class ImageEncoderImpl : public torch::nn::Module {
 public:
  // Encoder for observations with `dense_dim` dense features, the first
  // image.image_dim() of which are the image, and a sparse part of size
  // `sparse_dim`; produces `out_dim` features. Throws InputError if the image
  // does not fit in the dense features or the convolutions do not fit the
  // image.
  ImageEncoderImpl(const ImageEncoderOptions& image, int dense_dim,
                   int sparse_dim, int out_dim);

  // relu(SparseEncoder([flatten(convs(image)) || rest of dense], sparse)).
  // Returns [M, out_dim].
  torch::Tensor forward(const ObsBatch& obs);

  // Floating-point operations per row (multiply-adds counted as 2).
  double flops_per_row(int slots) const;

 private:
  ImageEncoderOptions image_;
  int dense_dim_;
  int conv_dim_ = 0;  // flattened convolution output
  double conv_flops_ = 0;
  torch::nn::Sequential convs_{nullptr};
  SparseEncoder head_{nullptr};
};
TORCH_MODULE(ImageEncoder);

}  // namespace tarmac

#endif  // TARMAC_MODELS_IMAGE_ENCODER_H_
