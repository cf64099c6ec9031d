#include "tarmac/util/kernels.h"

#include <ATen/Version.h>
#include <dlfcn.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace tarmac {
namespace {

std::string env_or_empty(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

std::string openblas_core() {
  using NameFn = char* (*)();
  auto fn =
      reinterpret_cast<NameFn>(dlsym(RTLD_DEFAULT, "openblas_get_corename"));
  return fn ? fn() : "";
}

bool cpu_runs_portable_kernels() {
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
}

}  // namespace

std::string pin_compute_kernels(char** argv) {
  const std::string mode = env_or_empty(kKernelsVariable);
  if (mode == "native") return "";
  if (!mode.empty() && mode != "portable") {
    return std::string(kKernelsVariable) + "='" + mode +
           "': expected portable (the default: AVX2 kernels, so that every "
           "x86-64 machine with AVX2 computes alike) or native (each machine's "
           "own kernels)";
  }
  if (!cpu_runs_portable_kernels()) return "";
  // ATen reads its variable on first use, so setting it here is enough.
  setenv("ATEN_CPU_CAPABILITY", kPortableAtenCapability, /*overwrite=*/0);
  if (std::getenv("OPENBLAS_CORETYPE") != nullptr) return "";
  setenv("OPENBLAS_CORETYPE", kPortableOpenBlasCore, /*overwrite=*/0);
  // Already on those kernels: the variable is only for child processes.
  if (openblas_core() == kPortableOpenBlasCore) return "";
  execv("/proc/self/exe", argv);
  // Only reached when the re-execution failed: go on with native kernels.
  std::fprintf(stderr,
               "warning: could not restart with pinned BLAS kernels (%s); "
               "results may differ from other machines'\n",
               std::strerror(errno));
  return "";
}

KernelInfo active_kernels() {
  KernelInfo info;
  info.openblas_core = openblas_core();
  const std::string config = at::show_config();
  const std::string key = "CPU capability usage: ";
  const auto at = config.find(key);
  if (at != std::string::npos) {
    const auto start = at + key.size();
    info.aten_capability =
        config.substr(start, config.find('\n', start) - start);
  }
  if (env_or_empty(kKernelsVariable) == "native") {
    info.mode = "native";
  } else if (!cpu_runs_portable_kernels()) {
    info.mode = "native (CPU without AVX2/FMA)";
  } else if (env_or_empty("OPENBLAS_CORETYPE") == kPortableOpenBlasCore &&
             env_or_empty("ATEN_CPU_CAPABILITY") == kPortableAtenCapability) {
    info.mode = "portable";
  } else {
    info.mode =
        "custom (OPENBLAS_CORETYPE, ATEN_CPU_CAPABILITY set by the user)";
  }
  return info;
}

std::string describe_kernels(const KernelInfo& info) {
  return info.mode + " (OpenBLAS " +
         (info.openblas_core.empty() ? "-" : info.openblas_core) + ", ATen " +
         (info.aten_capability.empty() ? "-" : info.aten_capability) + ")";
}

}  // namespace tarmac
