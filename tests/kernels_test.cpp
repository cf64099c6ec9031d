// Pinned compute kernels (tarmac/util/kernels.h): `tarmac` restarts itself
// with OpenBLAS's and ATen's AVX2 kernels unless told otherwise, never
// overrides a choice the user made, and rejects an unknown mode.
#include "tarmac/util/kernels.h"

#include <gtest/gtest.h>

#include <string>

#include "test_util.h"

namespace tarmac {
namespace {

using testing_util::CommandResult;
using testing_util::Contains;
using testing_util::RunCli;
using testing_util::ScratchDir;

// A clean environment for the kernel variables, whatever the caller's is.
const char kClean[] =
    "env -u TARMAC_KERNELS -u OPENBLAS_CORETYPE -u ATEN_CPU_CAPABILITY";

bool cpu_has_avx2_fma() {
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
}

TEST(Kernels, DescribesModeAndLibraries) {
  EXPECT_EQ(describe_kernels({"portable", "Haswell", "AVX2"}),
            "portable (OpenBLAS Haswell, ATen AVX2)");
  EXPECT_EQ(describe_kernels({"native", "", ""}),
            "native (OpenBLAS -, ATen -)");
}

TEST(Kernels, PortableByDefault) {
  ScratchDir scratch;
  const CommandResult r = RunCli("info", scratch, kClean);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  if (cpu_has_avx2_fma()) {
    EXPECT_TRUE(Contains(r.out,
                         "kernels       portable (OpenBLAS Haswell, "
                         "ATen AVX2)"))
        << r.out;
  } else {
    EXPECT_TRUE(Contains(r.out, "native (CPU without AVX2/FMA)")) << r.out;
  }
}

TEST(Kernels, NativeLeavesTheChoiceToTheLibraries) {
  ScratchDir scratch;
  const CommandResult r =
      RunCli("info", scratch, std::string(kClean) + " TARMAC_KERNELS=native");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "kernels       native (")) << r.out;
}

TEST(Kernels, KeepsTheUsersSetting) {
  if (!cpu_has_avx2_fma()) GTEST_SKIP() << "needs AVX2 and FMA";
  ScratchDir scratch;
  const CommandResult r = RunCli("info", scratch,
                                 std::string(kClean) +
                                     " OPENBLAS_CORETYPE=Sandybridge "
                                     "ATEN_CPU_CAPABILITY=default");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "custom")) << r.out;
  EXPECT_TRUE(Contains(r.out, "OpenBLAS Sandybridge, ATen NO AVX")) << r.out;
}

TEST(Kernels, RejectsAnUnknownMode) {
  ScratchDir scratch;
  const CommandResult r =
      RunCli("info", scratch, std::string(kClean) + " TARMAC_KERNELS=fast");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "TARMAC_KERNELS='fast'")) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

}  // namespace
}  // namespace tarmac
