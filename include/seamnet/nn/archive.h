#pragma once
/// Torch archive helpers shared by the model files (topology_net, seam_net) and the training
/// checkpoints.

#include <torch/torch.h>

#include <string>

namespace seamnet::nn {

/// Writes the archive to `path` via a temporary file and a rename (no half-written file on failure).
void write_archive_atomic(torch::serialize::OutputArchive& archive, const std::string& path);

/// module.load(archive), checking that every parameter and buffer keeps the shape the module was
/// built with (InputArchive::read replaces tensors without comparing shapes). Throws seamnet::Error
/// naming `path` and the offending tensor.
void load_module_checked(torch::nn::Module& module, torch::serialize::InputArchive& archive,
                         const std::string& path);

}  // namespace seamnet::nn
