// Which CPU kernels LibTorch and OpenBLAS run. Both pick them from the CPU
// (ATen: AVX2 or AVX-512; OpenBLAS: one kernel set per core type), and each
// set rounds differently, so the same seed and config trained on another
// machine gave other numbers. Pinning both to their AVX2 kernels, which every
// x86-64 CPU with AVX2 and FMA runs alike, makes a run repeat on any such
// machine.
#ifndef TARMAC_UTIL_KERNELS_H_
#define TARMAC_UTIL_KERNELS_H_

#include <string>

namespace tarmac {

// The environment variable that selects the kernels: "portable" (default) or
// "native".
inline constexpr char kKernelsVariable[] = "TARMAC_KERNELS";
// The pinned choice: OpenBLAS's OPENBLAS_CORETYPE and ATen's
// ATEN_CPU_CAPABILITY.
inline constexpr char kPortableOpenBlasCore[] = "Haswell";
inline constexpr char kPortableAtenCapability[] = "avx2";

// Call first in main(). With TARMAC_KERNELS unset or "portable", on a CPU with
// AVX2 and FMA, sets OPENBLAS_CORETYPE and ATEN_CPU_CAPABILITY to the portable
// kernels where the user has not set them, and re-executes the program once
// when OPENBLAS_CORETYPE was missing and OpenBLAS chose other kernels
// (OpenBLAS reads the variable when it is loaded, before main). Returns an
// error message for a TARMAC_KERNELS value other than portable or native, else
// "". Never changes a variable the user set.
std::string pin_compute_kernels(char** argv);

// What the running process uses: the mode ("portable"; "native", by
// TARMAC_KERNELS or on a CPU without AVX2/FMA; or "custom" when the user set
// the libraries' variables), OpenBLAS's core name ("" without OpenBLAS) and
// ATen's CPU capability as at::show_config() reports it (e.g. "AVX2").
struct KernelInfo {
  std::string mode;
  std::string openblas_core;
  std::string aten_capability;
};
KernelInfo active_kernels();

// One line for logs and `tarmac info`, e.g. "portable (OpenBLAS Haswell, ATen
// AVX2)".
std::string describe_kernels(const KernelInfo& info);

}  // namespace tarmac

#endif  // TARMAC_UTIL_KERNELS_H_
