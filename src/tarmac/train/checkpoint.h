// Checkpoints: model parameters, optimizer state, the resolved config and the
// training position, in one torch archive written atomically (temporary file,
// then rename), so an interrupted write never replaces a good checkpoint. A
// checkpoint carries its config, so evaluation needs nothing else.
#ifndef TARMAC_TRAIN_CHECKPOINT_H_
#define TARMAC_TRAIN_CHECKPOINT_H_

#include <torch/torch.h>

#include <cstdint>
#include <string>

#include "tarmac/models/policy.h"
#include "tarmac/train/config.h"

namespace tarmac {

// What a checkpoint holds besides the tensors.
struct CheckpointMeta {
  int64_t update = 0;     // number of updates completed
  int64_t env_steps = 0;  // environment steps completed
  std::string config_yaml;
};

// Writes `policy`, `optimizer` (may be null) and `meta` to `path` atomically.
void save_checkpoint(const std::string& path, Policy& policy,
                     torch::optim::Optimizer* optimizer,
                     const CheckpointMeta& meta);

// The checkpoint of `policy`, `optimizer` and `meta` as the bytes of its file
// (how distributed ranks receive rank 0's state).
std::string checkpoint_bytes(Policy& policy, torch::optim::Optimizer* optimizer,
                             const CheckpointMeta& meta);

// Reads only the metadata (config and position) of the checkpoint at `path`;
// throws InputError if the file is missing or not a tarmac checkpoint.
CheckpointMeta read_checkpoint_meta(const std::string& path);

// read_checkpoint_meta() on checkpoint bytes; `origin` names them in errors.
CheckpointMeta read_checkpoint_meta_bytes(const std::string& bytes,
                                          const std::string& origin);

// Loads parameters into `policy` (built from the checkpoint's config) and, if
// given, the optimizer state; throws InputError naming the file when it is
// missing, corrupt or mismatched.
void load_checkpoint(const std::string& path, Policy& policy,
                     torch::optim::Optimizer* optimizer);

// Loads the parameters of the checkpoint at `path` into `policy`, and its
// optimizer state into `optimizer` when it has one (a shipped model may not);
// returns whether it had one. How a run starts from a trained model
// (train.init_from). Throws InputError as load_checkpoint() does.
bool load_initial_weights(const std::string& path, Policy& policy,
                          torch::optim::Optimizer* optimizer);

// load_checkpoint() on checkpoint bytes; `origin` names them in errors.
void load_checkpoint_bytes(const std::string& bytes, const std::string& origin,
                           Policy& policy, torch::optim::Optimizer* optimizer);

}  // namespace tarmac

#endif  // TARMAC_TRAIN_CHECKPOINT_H_
