#include "seamnet/nn/archive.h"

#include <map>
#include <vector>

#include "seamnet/core/error.h"
#include "seamnet/core/file_util.h"

namespace seamnet::nn {

void write_archive_atomic(torch::serialize::OutputArchive& archive, const std::string& path) {
  std::string bytes;
  archive.save_to([&bytes](const void* data, size_t size) -> size_t {
    bytes.append(static_cast<const char*>(data), size);
    return size;
  });
  write_file_atomic(path, bytes);
}

void load_module_checked(torch::nn::Module& module, torch::serialize::InputArchive& archive,
                         const std::string& path) {
  std::map<std::string, std::vector<int64_t>> expected;
  for (const auto& p : module.named_parameters()) expected[p.key()] = p.value().sizes().vec();
  for (const auto& b : module.named_buffers()) expected[b.key()] = b.value().sizes().vec();
  try {
    module.load(archive);
  } catch (const c10::Error& e) {
    throw Error(path + ": parameters do not match the stored options (" + e.what_without_backtrace() + ")");
  } catch (const std::exception& e) {
    throw Error(path + ": parameters do not match the stored options (" + e.what() + ")");
  }
  for (const auto& p : module.named_parameters())
    SEAMNET_CHECK(p.value().sizes().vec() == expected[p.key()], path << ": parameter " << p.key() << " has the wrong shape");
  for (const auto& b : module.named_buffers())
    SEAMNET_CHECK(b.value().sizes().vec() == expected[b.key()], path << ": buffer " << b.key() << " has the wrong shape");
}

void average_into(torch::nn::Module& target, const std::vector<const torch::nn::Module*>& others) {
  torch::NoGradGuard no_grad;
  auto average = [&](const std::string& what, const std::string& name, torch::Tensor& t, auto tensors_of) {
    if (!t.is_floating_point()) return;
    torch::Tensor sum = t.detach().clone();
    for (const torch::nn::Module* m : others) {
      const auto named = tensors_of(*m);
      const torch::Tensor* o = named.find(name);
      SEAMNET_CHECK(o != nullptr, "model average: " << what << " " << name << " missing from one of the models");
      SEAMNET_CHECK(o->sizes() == t.sizes(), "model average: " << what << " " << name << " has another shape in one of the models");
      sum.add_(*o);
    }
    t.copy_(sum / static_cast<double>(others.size() + 1));
  };
  for (auto& p : target.named_parameters())
    average("parameter", p.key(), p.value(), [](const torch::nn::Module& m) { return m.named_parameters(); });
  for (auto& b : target.named_buffers())
    average("buffer", b.key(), b.value(), [](const torch::nn::Module& m) { return m.named_buffers(); });
}

}  // namespace seamnet::nn
