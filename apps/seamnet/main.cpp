// seamnet: reconstructs how a sewing pattern is sewn. See README.md for the sub-commands.
#include <c10/util/Exception.h>

#include <unistd.h>

#include <cstdlib>
#include <iostream>

#include "commands.h"
#include "seamnet/core/error.h"
#include "seamnet/nn/runtime.h"

namespace {

// libgomp reads OMP_WAIT_POLICY and OpenBLAS reads OPENBLAS_NUM_THREADS when they are loaded, before
// main. Their defaults (spinning OpenMP barriers; one OpenBLAS thread per core on top of LibTorch's
// own threads) oversubscribe a small machine: seam-network fine-tuning on the 2-core dev box ran at
// 0.9 garments/s with them and 1.6 with PASSIVE / 1 (docs/ARCHITECTURE-nn.md). Where the user has
// left either unset, set it and run this program again, once; if that fails, carry on as we are.
void ensure_threading_environment(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") && std::getenv("OPENBLAS_NUM_THREADS")) return;
  setenv("OMP_WAIT_POLICY", "PASSIVE", /*overwrite=*/0);
  setenv("OPENBLAS_NUM_THREADS", "1", /*overwrite=*/0);
  execv("/proc/self/exe", argv);
}

}  // namespace

int main(int argc, char** argv) {
  ensure_threading_environment(argv);
  CLI::App app{"seamnet: automatic seam reconstruction for sewing patterns"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("seamnet 0.1.0 (LibTorch ") + seamnet::nn::torch_version() + ")");
  seamnet::cli::register_info(app);
  seamnet::cli::register_render(app);
  seamnet::cli::register_stats(app);
  seamnet::cli::register_convert(app);
  seamnet::cli::register_raster(app);
  seamnet::cli::register_dataset(app);
  seamnet::cli::register_eval(app);
  seamnet::cli::register_train(app);
  seamnet::cli::register_predict(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const seamnet::Error& e) {
    std::cerr << "seamnet: error: " << e.what() << "\n";
    return 1;
  } catch (const c10::Error& e) {
    std::cerr << "seamnet: error (torch): " << e.what_without_backtrace() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "seamnet: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
