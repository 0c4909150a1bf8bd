#pragma once
/**
 * @file
 * The matrix products behind the MLP: C += op(A) op(B), with a choice of kernel.
 *
 * Single precision goes through OpenBLAS's sgemm when the library was built with it (CMake
 * option UAVNAV_BLAS, on by default when OpenBLAS is found): its AVX-512 kernels run the MLP
 * shapes about 40 % faster than Eigen's GEBP kernel on the machines NOTES.md describes (see
 * CurrentGemmBackend for when it is not the default). Double
 * precision (used by the gradient-check tests) and builds without OpenBLAS use Eigen's kernel.
 * The BLAS backend runs on the calling thread only (OpenBLAS is set to one thread on first use),
 * because uavnav parallelises over episodes, never inside a product.
 */

#include <Eigen/Core>
#include <memory>
#include <string>
#include <type_traits>

namespace uavnav::policy {

/** Which kernel single-precision products use. */
enum class GemmBackend {
  kEigen,  ///< Eigen's general_matrix_matrix_product (GEBP), always available
  kBlas,   ///< the BLAS sgemm the library was linked with (OpenBLAS)
};

/** True when the library was built with a BLAS backend. */
bool BlasAvailable();
/** Human-readable backend description, e.g. "OpenBLAS 0.3.21 (SkylakeX kernels)" or "Eigen GEBP". */
std::string GemmBackendName(GemmBackend backend);
/**
 * The backend in use for single precision. Default: kBlas when built in, unless Eigen was
 * compiled for AVX-512 and OpenBLAS runs narrower kernels (OPENBLAS_CORETYPE=Haswell, say),
 * which Eigen's kernel beats.
 */
GemmBackend CurrentGemmBackend();
/**
 * Selects the single-precision backend for the whole process (e.g. to compare the two).
 * Results differ between backends in the last bits, so switch before training, not during.
 * @throws std::invalid_argument for kBlas when BlasAvailable() is false.
 */
void SetGemmBackend(GemmBackend backend);

namespace internal {
/** C[m x n] += op(A) op(B) through sgemm (column-major; ld* are leading dimensions). */
void BlasSgemmAccumulate(bool transpose_a, bool transpose_b, Eigen::Index m, Eigen::Index n,
                         Eigen::Index k, const float* a, Eigen::Index lda, const float* b,
                         Eigen::Index ldb, float* c, Eigen::Index ldc);
}  // namespace internal

/**
 * One call site of C += op(A) · op(B), with Eigen's cache-blocking buffers allocated once.
 *
 * `dst.noalias() = A * B` zero-fills dst and allocates its packing buffers on the heap on
 * every call when they exceed EIGEN_STACK_ALLOCATION_LIMIT (they do at 256 x 256: seconds of
 * page-fault system time over a training run). This keeps one blocking per call site instead,
 * or hands single-precision products to the BLAS backend.
 */
template <typename Scalar>
class GemmSite {
 public:
  /** Buffers for products of at most m x n with inner size k. */
  GemmSite(Eigen::Index m, Eigen::Index n, Eigen::Index k)
      : blocking_(std::make_unique<Blocking>(m, n, k, 1, true)) {
    blocking_->allocateAll();
  }
  /**
   * C[m x n] += op(A) op(B), all column-major in memory; `kTransposeA` reads A's storage
   * (ld `lda`) as its transpose, likewise B.
   */
  template <bool kTransposeA, bool kTransposeB>
  void Accumulate(Eigen::Index m, Eigen::Index n, Eigen::Index k, const Scalar* a, Eigen::Index lda,
                  const Scalar* b, Eigen::Index ldb, Scalar* c, Eigen::Index ldc) {
    if constexpr (std::is_same_v<Scalar, float>) {
      if (CurrentGemmBackend() == GemmBackend::kBlas) {
        internal::BlasSgemmAccumulate(kTransposeA, kTransposeB, m, n, k, a, lda, b, ldb, c, ldc);
        return;
      }
    }
    Eigen::internal::general_matrix_matrix_product<
        Eigen::Index, Scalar, kTransposeA ? Eigen::RowMajor : Eigen::ColMajor, false, Scalar,
        kTransposeB ? Eigen::RowMajor : Eigen::ColMajor, false, Eigen::ColMajor,
        1>::run(m, n, k, a, lda, b, ldb, c, 1, ldc, Scalar(1), *blocking_, nullptr);
  }

 private:
  using Blocking =
      Eigen::internal::gemm_blocking_space<Eigen::ColMajor, Scalar, Scalar, Eigen::Dynamic,
                                           Eigen::Dynamic, Eigen::Dynamic, 1, false>;
  std::unique_ptr<Blocking> blocking_;
};

}  // namespace uavnav::policy
