#include "uavnav/policy/gemm.h"

#include <atomic>
#include <mutex>
#include <stdexcept>

#ifdef UAVNAV_POLICY_HAVE_OPENBLAS
#include <cblas.h>
#endif

namespace uavnav::policy {
namespace {

// OpenBLAS picks its kernels at load time from the CPU, or from OPENBLAS_CORETYPE when set.
// Its AVX-512 kernels beat Eigen's by ~40 % on the MLP shapes; its AVX2 ones (e.g. "Haswell",
// which some environments force) lose to an AVX-512 Eigen build by ~10 %, so they are not the
// default then.
bool BlasIsDefault() {
#ifdef UAVNAV_POLICY_HAVE_OPENBLAS
#ifdef EIGEN_VECTORIZE_AVX512
  const std::string core = openblas_get_corename();
  for (const char* avx512 : {"SkylakeX", "Cooperlake", "SapphireRapids"}) {
    if (core == avx512) return true;
  }
  return false;
#else
  return true;
#endif
#else
  return false;
#endif
}

std::atomic<GemmBackend>& Backend() {
  static std::atomic<GemmBackend> backend{BlasIsDefault() ? GemmBackend::kBlas
                                                          : GemmBackend::kEigen};
  return backend;
}

}  // namespace

bool BlasAvailable() {
#ifdef UAVNAV_POLICY_HAVE_OPENBLAS
  return true;
#else
  return false;
#endif
}

std::string GemmBackendName(GemmBackend backend) {
  if (backend == GemmBackend::kEigen) return "Eigen GEBP";
#ifdef UAVNAV_POLICY_HAVE_OPENBLAS
  std::string version = OPENBLAS_VERSION;  // " OpenBLAS 0.3.21 "
  version.erase(0, version.find_first_not_of(' '));
  version.erase(version.find_last_not_of(' ') + 1);
  return version + " (" + openblas_get_corename() + " kernels)";
#else
  return "BLAS (not built in)";
#endif
}

GemmBackend CurrentGemmBackend() { return Backend().load(std::memory_order_relaxed); }

void SetGemmBackend(GemmBackend backend) {
  if (backend == GemmBackend::kBlas && !BlasAvailable())
    throw std::invalid_argument("SetGemmBackend: uavnav was built without a BLAS (UAVNAV_BLAS)");
  Backend().store(backend, std::memory_order_relaxed);
}

namespace internal {

void BlasSgemmAccumulate(bool transpose_a, bool transpose_b, Eigen::Index m, Eigen::Index n,
                         Eigen::Index k, const float* a, Eigen::Index lda, const float* b,
                         Eigen::Index ldb, float* c, Eigen::Index ldc) {
#ifdef UAVNAV_POLICY_HAVE_OPENBLAS
  // Products stay on the calling thread: uavnav parallelises over episodes instead.
  static std::once_flag single_thread;
  std::call_once(single_thread, [] { openblas_set_num_threads(1); });
  cblas_sgemm(CblasColMajor, transpose_a ? CblasTrans : CblasNoTrans,
              transpose_b ? CblasTrans : CblasNoTrans, static_cast<blasint>(m),
              static_cast<blasint>(n), static_cast<blasint>(k), 1.0f, a, static_cast<blasint>(lda),
              b, static_cast<blasint>(ldb), 1.0f, c, static_cast<blasint>(ldc));
#else
  (void)transpose_a, (void)transpose_b, (void)m, (void)n, (void)k, (void)a, (void)lda, (void)b,
      (void)ldb, (void)c, (void)ldc;
  throw std::logic_error("BlasSgemmAccumulate: uavnav was built without a BLAS");
#endif
}

}  // namespace internal
}  // namespace uavnav::policy
