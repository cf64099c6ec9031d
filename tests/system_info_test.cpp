// BLAS detection: the reference BLAS must be recognised so that `tarmac info`
// can warn.
#include "tarmac/util/system_info.h"

#include <gtest/gtest.h>

namespace tarmac {
namespace {

TEST(SystemInfo, ClassifiesBlasLibraries) {
  EXPECT_TRUE(
      classify_blas_path("/usr/lib/x86_64-linux-gnu/blas/libblas.so.3.11.0")
          .is_reference);
  EXPECT_EQ(
      classify_blas_path("/usr/lib/x86_64-linux-gnu/blas/libblas.so.3.11.0")
          .vendor,
      "reference");
  const BlasInfo open = classify_blas_path(
      "/usr/lib/x86_64-linux-gnu/openblas-pthread/libopenblasp-r0.3.21.so");
  EXPECT_EQ(open.vendor, "OpenBLAS");
  EXPECT_FALSE(open.is_reference);
  EXPECT_EQ(classify_blas_path("").vendor, "none found");
}

TEST(SystemInfo, DetectsTheLoadedBlas) {
  // The project installs OpenBLAS; a reference BLAS here would make training
  // 25x slower.
  const BlasInfo info = detect_blas();
  EXPECT_FALSE(info.library_path.empty());
  EXPECT_EQ(info.vendor, "OpenBLAS") << info.library_path;
}

}  // namespace
}  // namespace tarmac
