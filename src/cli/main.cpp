// tarmac: command-line front end of the library. Each subcommand lives in its
// own file.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "cli/commands.h"
#include "tarmac/util/kernels.h"
#include "tarmac/util/params.h"
#include "tarmac/util/system_info.h"

int main(int argc, char** argv) {
  // Before anything calls LibTorch: may restart the program with pinned
  // kernels (tarmac/util/kernels.h).
  const std::string kernel_error = tarmac::pin_compute_kernels(argv);
  if (!kernel_error.empty()) {
    std::fprintf(stderr, "error: %s\n", kernel_error.c_str());
    return 2;
  }
  tarmac::tune_allocator();
  CLI::App app{
      "tarmac: targeted multi-agent communication (TarMAC, Das et al. 2019)"};
  app.require_subcommand(1);
  tarmac::cli::add_info_command(app);
  tarmac::cli::add_train_command(app);
  tarmac::cli::add_eval_command(app);
  tarmac::cli::add_bench_command(app);
  tarmac::cli::add_sweep_command(app);
  tarmac::cli::add_launch_command(app);
  tarmac::cli::add_report_command(app);
  tarmac::cli::add_replay_command(app);
  tarmac::cli::add_render_command(app);
  tarmac::cli::add_analyze_command(app);
  tarmac::cli::add_shapes_image_command(app);
  tarmac::cli::add_house_view_command(app);
  tarmac::cli::add_pp_plan_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const tarmac::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
