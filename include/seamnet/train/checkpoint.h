#pragma once
/// Resume checkpoints shared by the trainers: one torch archive with the model, the optimizer, the
/// network options (JSON, checked on load so a resume with other flags is refused) and the
/// position in the run. Written atomically (temporary file + rename).

#include <torch/torch.h>

#include <cstdint>
#include <string>

namespace seamnet::train {

struct TrainState {
  int64_t epoch = 0;       ///< epochs completed
  int64_t step = 0;        ///< optimizer steps taken
  int64_t best_epoch = 0;  ///< epoch of the best validation score (0: none yet)
  double best_score = -1;
};

/// `format` names the trainer (e.g. "seamnet.topology_train.checkpoint").
void save_checkpoint(const std::string& path, const std::string& format, const std::string& options_json,
                     torch::nn::Module& net, torch::optim::Optimizer& opt, const TrainState& state);

/// Loads into `net` and `opt`. Throws seamnet::Error naming `path` when it is not a checkpoint of
/// this `format`, was written with other options, or is damaged.
TrainState load_checkpoint(const std::string& path, const std::string& format, const std::string& options_json,
                           torch::nn::Module& net, torch::optim::Optimizer& opt);

/// Sets the learning rate of every parameter group of an AdamW optimizer.
void set_learning_rate(torch::optim::AdamW& opt, double lr);

/// Where `--keep-epochs` writes an epoch's weights: "models/seam.pt", 7 → "models/seam.epoch7.pt".
std::string epoch_model_path(const std::string& out, int64_t epoch);

}  // namespace seamnet::train
