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

}  // namespace seamnet::nn
