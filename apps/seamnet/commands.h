#pragma once
// Each sub-command lives in its own cmd_<name>.cpp and registers itself on the CLI11 app.
// The commands hold no library logic: they parse options, call the library and print.

#include <CLI/CLI.hpp>

namespace seamnet::cli {

void register_info(CLI::App& app);
void register_render(CLI::App& app);
void register_stats(CLI::App& app);
void register_convert(CLI::App& app);
void register_raster(CLI::App& app);
void register_dataset(CLI::App& app);
void register_eval(CLI::App& app);
void register_train(CLI::App& app);
void register_train_matcher(CLI::App& train);  // cmd_matcher.cpp
void register_predict(CLI::App& app);

}  // namespace seamnet::cli
