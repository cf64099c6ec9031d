#include "tarmac/util/system_info.h"

#include <dlfcn.h>
#include <malloc.h>
#include <torch/torch.h>

#include <chrono>
#include <climits>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace tarmac {

BlasInfo classify_blas_path(const std::string& p) {
  BlasInfo info;
  info.library_path = p;
  if (p.find("openblas") != std::string::npos) {
    info.vendor = "OpenBLAS";
  } else if (p.find("mkl") != std::string::npos) {
    info.vendor = "MKL";
  } else if (p.find("/blas/") != std::string::npos ||
             p.find("libblas.so") != std::string::npos) {
    info.vendor = "reference";
    info.is_reference = true;
  } else {
    info.vendor = p.empty() ? "none found" : "unknown";
  }
  return info;
}

BlasInfo detect_blas() {
  // A product large enough that LibTorch dispatches to BLAS gemm (and loads the
  // library).
  torch::Tensor a = torch::ones({64, 64});
  torch::Tensor b = torch::mm(a, a);
  (void)b;
  BlasInfo info;
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) {
    const auto slash = line.find('/');
    if (slash == std::string::npos) continue;
    const std::string path = line.substr(slash);
    const bool blas = path.find("libblas") != std::string::npos ||
                      path.find("libopenblas") != std::string::npos ||
                      path.find("libmkl") != std::string::npos;
    if (!blas) continue;
    char resolved[PATH_MAX];
    info.library_path = realpath(path.c_str(), resolved) ? resolved : path;
    break;
  }
  const std::string path = info.library_path;
  info = classify_blas_path(path);
  using ConfigFn = char* (*)();
  if (auto fn = reinterpret_cast<ConfigFn>(
          dlsym(RTLD_DEFAULT, "openblas_get_config"))) {
    info.config = fn();
    info.vendor = "OpenBLAS";
    info.is_reference = false;
  }
  return info;
}

void tune_allocator() {
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 64 << 20);
}

void set_compute_threads(int threads) {
  at::set_num_threads(threads);
  using SetFn = void (*)(int);
  if (auto fn = reinterpret_cast<SetFn>(
          dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) {
    fn(threads);
  }
}

double measure_gemm_gflops(int m, int k, int n, double seconds) {
  torch::NoGradGuard no_grad;
  torch::Tensor a = torch::randn({m, k});
  torch::Tensor b = torch::randn({k, n});
  torch::Tensor c = torch::empty({m, n});
  for (int i = 0; i < 3; ++i) torch::mm_out(c, a, b);
  int64_t reps = 0;
  const auto start = std::chrono::steady_clock::now();
  double elapsed = 0;
  while (elapsed < seconds) {
    for (int i = 0; i < 10; ++i) torch::mm_out(c, a, b);
    reps += 10;
    elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
            .count();
  }
  return 2.0 * m * k * n * reps / elapsed / 1e9;
}

}  // namespace tarmac
