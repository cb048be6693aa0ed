#include "seamnet/train/checkpoint.h"

#include <filesystem>

#include "seamnet/core/error.h"
#include "seamnet/core/file_util.h"
#include "seamnet/nn/archive.h"

namespace seamnet::train {

void save_checkpoint(const std::string& path, const std::string& format, const std::string& options_json,
                     torch::nn::Module& net, torch::optim::Optimizer& opt, const TrainState& st) {
  torch::serialize::OutputArchive archive, model, optim;
  archive.write("format", c10::IValue(format));
  archive.write("options", c10::IValue(options_json));
  archive.write("epoch", c10::IValue(st.epoch));
  archive.write("step", c10::IValue(st.step));
  archive.write("best_epoch", c10::IValue(st.best_epoch));
  archive.write("best_score", c10::IValue(st.best_score));
  net.save(model);
  opt.save(optim);
  archive.write("model", model);
  archive.write("optimizer", optim);
  nn::write_archive_atomic(archive, path);
}

TrainState load_checkpoint(const std::string& path, const std::string& format, const std::string& options_json,
                           torch::nn::Module& net, torch::optim::Optimizer& opt) {
  const std::string bytes = read_text_file(path);
  torch::serialize::InputArchive archive, model, optim;
  TrainState st;
  try {
    archive.load_from(bytes.data(), bytes.size(), torch::kCPU);
    c10::IValue v;
    archive.read("format", v);
    SEAMNET_CHECK(v.isString() && v.toStringRef() == format, path << ": not a " << format);
    archive.read("options", v);
    SEAMNET_CHECK(v.isString() && v.toStringRef() == options_json,
                  path << ": checkpoint was trained with other network options; resume with the same flags");
    archive.read("epoch", v);
    st.epoch = v.toInt();
    archive.read("step", v);
    st.step = v.toInt();
    archive.read("best_epoch", v);
    st.best_epoch = v.toInt();
    archive.read("best_score", v);
    st.best_score = v.toDouble();
    archive.read("model", model);
    archive.read("optimizer", optim);
    net.load(model);
    opt.load(optim);
  } catch (const c10::Error& e) {
    throw Error(path + ": cannot resume from this checkpoint (" + e.what_without_backtrace() + ")");
  }
  return st;
}

void set_learning_rate(torch::optim::AdamW& opt, double lr) {
  for (auto& group : opt.param_groups()) static_cast<torch::optim::AdamWOptions&>(group.options()).lr(lr);
}

std::string epoch_model_path(const std::string& out, int64_t epoch) {
  const std::filesystem::path p(out);
  return (p.parent_path() / (p.stem().string() + ".epoch" + std::to_string(epoch) + p.extension().string())).string();
}

}  // namespace seamnet::train
