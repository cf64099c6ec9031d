#include "tarmac/models/encoder.h"

#include <cmath>

namespace tarmac {

SparseEncoderImpl::SparseEncoderImpl(int dense_dim, int sparse_dim, int out_dim)
    : dense_dim_(dense_dim), sparse_dim_(sparse_dim), out_dim_(out_dim) {
  const double fan_in = std::max(1, dense_dim + sparse_dim);
  // Same initial scale as a dense nn::Linear over the full observation vector.
  const double bound = 1.0 / std::sqrt(fan_in);
  if (dense_dim_ > 0) {
    dense_ = register_module(
        "dense",
        torch::nn::Linear(
            torch::nn::LinearOptions(dense_dim_, out_dim_).bias(false)));
    torch::NoGradGuard no_grad;
    dense_->weight.uniform_(-bound, bound);
  }
  embedding_ = register_parameter(
      "embedding", torch::empty({std::max(1, sparse_dim_), out_dim_})
                       .uniform_(-bound, bound));
  bias_ = register_parameter("bias",
                             torch::empty({out_dim_}).uniform_(-bound, bound));
}

torch::Tensor SparseEncoderImpl::forward(const ObsBatch& obs) {
  torch::Tensor out;
  if (sparse_dim_ > 0) {
    const int64_t rows = obs.sparse_index.size(0),
                  slots = obs.sparse_index.size(1);
    torch::Tensor offsets =
        torch::arange(0, rows * slots, slots, torch::kInt64);
    out = std::get<0>(torch::embedding_bag(
        embedding_, obs.sparse_index.reshape({-1}), offsets,
        /*scale_grad_by_freq=*/false, /*mode=*/0,
        /*sparse=*/false, obs.sparse_weight.reshape({-1})));
  }
  if (dense_dim_ > 0) {
    torch::Tensor d = dense_->forward(obs.dense);
    out = out.defined() ? out + d : d;
  }
  return torch::relu(out + bias_);
}

double SparseEncoderImpl::flops_per_row(int slots) const {
  return 2.0 * out_dim_ * (dense_dim_ + slots) + 2.0 * out_dim_;
}

}  // namespace tarmac
