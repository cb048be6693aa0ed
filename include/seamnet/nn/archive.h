#pragma once
/// Torch archive helpers shared by the model files (topology_net, seam_net) and the training
/// checkpoints.

#include <torch/torch.h>

#include <string>
#include <vector>

namespace seamnet::nn {

/// Writes the archive to `path` via a temporary file and a rename (no half-written file on failure).
void write_archive_atomic(torch::serialize::OutputArchive& archive, const std::string& path);

/// module.load(archive), checking that every parameter and buffer keeps the shape the module was
/// built with (InputArchive::read replaces tensors without comparing shapes). Throws seamnet::Error
/// naming `path` and the offending tensor.
void load_module_checked(torch::nn::Module& module, torch::serialize::InputArchive& archive,
                         const std::string& path);

/// Weight averaging ("model soup"): sets every floating-point parameter and buffer of `target` to
/// the mean of its own value and the same-named tensor of each of `others` (all built with the same
/// options). Integer buffers (counters) keep `target`'s values. Throws seamnet::Error naming the
/// tensor when a module lacks one of target's tensors or holds it in another shape.
void average_into(torch::nn::Module& target, const std::vector<const torch::nn::Module*>& others);

}  // namespace seamnet::nn
