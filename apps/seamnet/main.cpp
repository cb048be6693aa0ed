// seamnet: reconstructs how a sewing pattern is sewn. See README.md for the sub-commands.
#include <c10/util/Exception.h>

#include <iostream>

#include "commands.h"
#include "seamnet/core/error.h"
#include "seamnet/nn/runtime.h"

int main(int argc, char** argv) {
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
