// Facts about the running process that decide speed: library versions, thread
// settings and which BLAS library LibTorch actually calls.
#ifndef TARMAC_UTIL_SYSTEM_INFO_H_
#define TARMAC_UTIL_SYSTEM_INFO_H_

#include <string>

namespace tarmac {

struct BlasInfo {
  std::string library_path;   // resolved path of the loaded BLAS shared object
                              // ("" if none found)
  std::string vendor;         // "OpenBLAS", "reference", "MKL" or "unknown"
  std::string config;         // OpenBLAS build configuration, when available
  bool is_reference = false;  // the slow netlib reference BLAS
};

// Classifies a resolved BLAS library path: OpenBLAS, MKL, the netlib reference
// BLAS (Debian's /usr/lib/<arch>/blas/libblas.so.3), "none found" for "" or
// "unknown".
BlasInfo classify_blas_path(const std::string& path);

// Forces LibTorch to call BLAS once, then inspects the libraries mapped into
// this process.
BlasInfo detect_blas();

// Sets the threads of LibTorch's intra-op pool and of OpenBLAS together;
// OpenBLAS otherwise keeps its own pool sized to the machine, which
// oversubscribes the cores when runs share a machine.
void set_compute_threads(int threads);

// Keeps freed memory in the process instead of returning it to the kernel after
// every step: LibTorch allocates and frees the same large buffers each step,
// and glibc's defaults turned that into mmap/munmap and page-zeroing churn
// (about a quarter of training time on hard, measured).
void tune_allocator();

// Single-precision matrix multiply throughput in GFLOP/s at [m x k] * [k x n],
// measured for about `seconds` seconds with the current LibTorch thread
// setting.
double measure_gemm_gflops(int m, int k, int n, double seconds);

}  // namespace tarmac

#endif  // TARMAC_UTIL_SYSTEM_INFO_H_
