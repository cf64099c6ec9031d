#include <torch/torch.h>
#include <torch/version.h>

#include <cstdio>

#include "cli/commands.h"
#include "tarmac/envs/registry.h"
#include "tarmac/util/kernels.h"
#include "tarmac/util/system_info.h"

namespace tarmac::cli {

void add_info_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "info", "Print versions, thread settings and the active BLAS");
  cmd->callback([] {
    std::printf("tarmac        0.1.0\n");
    std::printf("LibTorch      %s\n", TORCH_VERSION);
    std::printf("threads       intra-op %d, inter-op %d, hardware %u\n",
                at::get_num_threads(), at::get_num_interop_threads(),
                std::thread::hardware_concurrency());
    BlasInfo blas = detect_blas();
    std::printf("BLAS          %s (%s)\n", blas.vendor.c_str(),
                blas.library_path.c_str());
    if (!blas.config.empty())
      std::printf("BLAS config   %s\n", blas.config.c_str());
    std::printf("kernels       %s\n",
                describe_kernels(active_kernels()).c_str());
    std::printf("gemm 128^3    %.1f GFLOP/s on %d thread(s)\n",
                measure_gemm_gflops(128, 128, 128, 0.3), at::get_num_threads());
    std::string envs;
    for (const auto& n : env_names()) envs += n + " ";
    std::printf("environments  %s\n", envs.c_str());
    if (blas.is_reference) {
      std::fprintf(
          stderr,
          "\n!!! WARNING: LibTorch is using the REFERENCE BLAS (%s), about 25x "
          "slower.\n"
          "!!! Install OpenBLAS: sudo apt-get install libopenblas0-pthread\n\n",
          blas.library_path.c_str());
    }
  });
}

}  // namespace tarmac::cli
