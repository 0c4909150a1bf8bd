#include "uavnav/policy/gemm.h"

#include <catch2/catch.hpp>
#include <vector>

#include "test_helpers.h"
#include "uavnav/policy/mlp.h"

namespace uavnav::policy {
namespace {

using testing::RandomMatrix;

// Every single-precision backend this build has.
std::vector<GemmBackend> Backends() {
  std::vector<GemmBackend> backends{GemmBackend::kEigen};
  if (BlasAvailable()) backends.push_back(GemmBackend::kBlas);
  return backends;
}

// Selects a backend for one test section and restores the default afterwards.
class ScopedBackend {
 public:
  explicit ScopedBackend(GemmBackend backend) : saved_(CurrentGemmBackend()) {
    SetGemmBackend(backend);
  }
  ~ScopedBackend() { SetGemmBackend(saved_); }
  ScopedBackend(const ScopedBackend&) = delete;
  ScopedBackend& operator=(const ScopedBackend&) = delete;

 private:
  GemmBackend saved_;
};

// C += op(A) op(B) on sub-blocks with leading dimensions larger than the block, against a
// triple loop in double.
template <bool kTa, bool kTb>
void CheckAccumulate(GemmBackend backend) {
  ScopedBackend scoped(backend);
  Rng rng(5);
  const int m = 37, n = 53, k = 19, pad = 3;
  const Eigen::MatrixXd a = RandomMatrix(kTa ? k + pad : m + pad, kTa ? m : k, rng);
  const Eigen::MatrixXd b = RandomMatrix(kTb ? n + pad : k + pad, kTb ? k : n, rng);
  const Eigen::MatrixXd c0 = RandomMatrix(m + pad, n, rng);
  Eigen::MatrixXd expected = c0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i)
      for (int l = 0; l < k; ++l)
        expected(i, j) += (kTa ? a(l, i) : a(i, l)) * (kTb ? b(j, l) : b(l, j));
  const Eigen::MatrixXf af = a.cast<float>(), bf = b.cast<float>();
  Eigen::MatrixXf c = c0.cast<float>();
  GemmSite<float> site(m, n, k);
  site.Accumulate<kTa, kTb>(m, n, k, af.data(), af.rows(), bf.data(), bf.rows(), c.data(),
                            c.rows());
  const Eigen::MatrixXd got = c.cast<double>();
  CHECK((got.topRows(m) - expected.topRows(m)).cwiseAbs().maxCoeff() <= 1e-5);
  // Rows outside the m x n block are untouched.
  CHECK(got.bottomRows(pad) == c0.cast<float>().cast<double>().bottomRows(pad));
}

TEST_CASE("GemmSite accumulates op(A) op(B) with every backend", "[gemm]") {
  for (GemmBackend backend : Backends()) {
    INFO(GemmBackendName(backend));
    CheckAccumulate<false, false>(backend);
    CheckAccumulate<true, false>(backend);
    CheckAccumulate<false, true>(backend);
    CheckAccumulate<true, true>(backend);
  }
}

TEST_CASE("Mlp forward and backward agree across backends", "[gemm][mlp]") {
  if (!BlasAvailable()) {
    CHECK_THROWS_WITH(SetGemmBackend(GemmBackend::kBlas), Catch::Contains("without a BLAS"));
    return;
  }
  Rng rng(9);
  Mlp<float> net(18, {256, 256}, 1);
  net.Initialize(rng);
  MlpWorkspace<float> ws(net, 128);
  const Eigen::MatrixXf input = RandomMatrix(18, 128, rng).cast<float>();
  std::vector<Eigen::MatrixXf> outputs, input_grads;
  std::vector<Eigen::VectorXf> grads;
  for (GemmBackend backend : Backends()) {
    ScopedBackend scoped(backend);
    ws.input() = input;
    net.Forward(ws);
    ws.output_grad().setConstant(1.0f / 128);
    Eigen::VectorXf grad(net.num_parameters());
    net.Backward(ws, &grad, {0, 128}, {0, 128});
    outputs.push_back(ws.output());
    input_grads.push_back(ws.input_grad());
    grads.push_back(grad);
  }
  CHECK((outputs[1] - outputs[0]).norm() <= 1e-5f * outputs[0].norm());
  CHECK((input_grads[1] - input_grads[0]).norm() <= 1e-5f * input_grads[0].norm());
  CHECK((grads[1] - grads[0]).norm() <= 1e-5f * grads[0].norm());
}

}  // namespace
}  // namespace uavnav::policy
