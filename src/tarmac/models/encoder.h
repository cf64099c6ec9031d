// Observation encoder: maps an agent's observation (dense features plus sparse
// (index, weight) pairs, see envs/env.h) to a feature vector. The sparse part
// is encoded by gathering and summing embedding rows (an EmbeddingBag), which
// equals a dense linear layer over the one-hot vector at a fraction of the
// cost.
#ifndef TARMAC_MODELS_ENCODER_H_
#define TARMAC_MODELS_ENCODER_H_

#include <torch/torch.h>

namespace tarmac {

// One batch of observations as tensors, M = E * N_max rows.
struct ObsBatch {
  torch::Tensor dense;          // [M, dense_dim] float (may have 0 columns)
  torch::Tensor sparse_index;   // [M, slots] int64
  torch::Tensor sparse_weight;  // [M, slots] float
};

class SparseEncoderImpl : public torch::nn::Module {
 public:
  // Encoder for observations with `dense_dim` dense features and a sparse part
  // of size `sparse_dim`, producing `out_dim` features.
  SparseEncoderImpl(int dense_dim, int sparse_dim, int out_dim);

  // relu(W_dense x_dense + W_sparse x_sparse + b), with W_sparse x_sparse
  // computed as the weighted sum of the embedding rows named by the sparse
  // indices. Returns [M, out_dim].
  torch::Tensor forward(const ObsBatch& obs);

  // Floating-point operations per row (multiply-adds counted as 2), for
  // benchmarks.
  double flops_per_row(int slots) const;

 private:
  int dense_dim_, sparse_dim_, out_dim_;
  torch::nn::Linear dense_{nullptr};
  torch::Tensor embedding_;  // [sparse_dim, out_dim]
  torch::Tensor bias_;       // [out_dim]
};
TORCH_MODULE(SparseEncoder);

}  // namespace tarmac

#endif  // TARMAC_MODELS_ENCODER_H_
