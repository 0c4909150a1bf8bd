// Policy microbenchmarks: one update of SAC/TD3/DDPG and one MLP forward+backward at the paper's
// sizes (obs 15, action 3, 2 x 256, batch 128). One SAC update is about 0.29 GFLOP.
// The *_EigenKernel variants run the same code with Eigen's GEBP kernel instead of the default
// backend (OpenBLAS when built in and AVX-512; see uavnav/policy/gemm.h), for the ratio.
#include <benchmark/benchmark.h>

#include "uavnav/policy/gemm.h"

#include "uavnav/policy/agent.h"
#include "uavnav/policy/mlp.h"
#include "uavnav/policy/replay_buffer.h"

namespace {

using uavnav::policy::AgentConfig;
using uavnav::policy::ReplayBuffer;
using uavnav::policy::Rng;

constexpr int kObs = 15, kAct = 3;

ReplayBuffer FilledBuffer(Rng& rng) {
  ReplayBuffer buffer(100000, kObs, kAct);
  Eigen::VectorXf s(kObs), a(kAct), s2(kObs);
  for (int i = 0; i < buffer.capacity(); ++i) {
    for (int k = 0; k < kObs; ++k) s(k) = static_cast<float>(rng.Normal());
    for (int k = 0; k < kAct; ++k) a(k) = static_cast<float>(rng.Uniform(-1, 1));
    for (int k = 0; k < kObs; ++k) s2(k) = static_cast<float>(rng.Normal());
    buffer.Add(s, a, rng.Normal(), s2, false);
  }
  return buffer;
}

void BM_Update(benchmark::State& state, const char* algorithm, int threads = 1) {
  Rng rng(1);
  const ReplayBuffer buffer = FilledBuffer(rng);
  AgentConfig config;
  config.algorithm = algorithm;
  auto agent = uavnav::policy::MakeAgent(config, kObs, kAct, rng);
  agent->SetUpdateThreads(threads);
  for (int i = 0; i < 20; ++i) agent->Update(buffer, rng);
  for (auto _ : state) {
    auto info = agent->Update(buffer, rng);
    benchmark::DoNotOptimize(info);
  }
  state.counters["updates/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

using uavnav::policy::GemmBackend;

// Names the single-precision backend in the benchmark's context header.
const bool kBackendInContext = [] {
  benchmark::AddCustomContext(
      "uavnav_gemm", uavnav::policy::GemmBackendName(uavnav::policy::CurrentGemmBackend()));
  return true;
}();

// Runs `body` with the Eigen kernel selected, restoring the default afterwards.
template <typename Body>
void WithEigenKernel(benchmark::State& state, Body body) {
  const GemmBackend saved = uavnav::policy::CurrentGemmBackend();
  uavnav::policy::SetGemmBackend(GemmBackend::kEigen);
  body(state);
  uavnav::policy::SetGemmBackend(saved);
}

void BM_SacUpdate(benchmark::State& state) {
  BM_Update(state, "sac");
  // ~0.29 GFLOP per update (see DESIGN §8).
  state.counters["GFLOP/s"] =
      benchmark::Counter(0.29e9 * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate, benchmark::Counter::kIs1000);
}
void BM_SacUpdate_EigenKernel(benchmark::State& state) { WithEigenKernel(state, BM_SacUpdate); }
// The two critics on two threads (DESIGN §8's optional second core); wall time is what counts.
void BM_SacUpdate_TwoThreads(benchmark::State& state) { BM_Update(state, "sac", 2); }
void BM_Td3Update(benchmark::State& state) { BM_Update(state, "td3"); }
void BM_DdpgUpdate(benchmark::State& state) { BM_Update(state, "ddpg"); }

void BM_MlpForwardBackward(benchmark::State& state) {
  Rng rng(2);
  uavnav::policy::Mlp<float> net(kObs + kAct, {256, 256}, 1);
  net.Initialize(rng);
  uavnav::policy::MlpWorkspace<float> ws(net, 128);
  for (int j = 0; j < 128; ++j)
    for (int i = 0; i < kObs + kAct; ++i) ws.input()(i, j) = static_cast<float>(rng.Normal());
  ws.output_grad().setConstant(1.0f / 128);
  Eigen::VectorXf grad(net.num_parameters());
  for (auto _ : state) {
    net.Forward(ws);
    net.Backward(ws, &grad, {0, 128}, {0, 128});
    benchmark::DoNotOptimize(grad.data());
    benchmark::ClobberMemory();
  }
  // Forward 2·128·(18·256 + 256·256 + 256) FLOP, backward twice that.
  const double flop = 3.0 * 2 * 128 * (18.0 * 256 + 256.0 * 256 + 256);
  state.counters["GFLOP/s"] =
      benchmark::Counter(flop * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate, benchmark::Counter::kIs1000);
}

void BM_MlpForwardBackward_EigenKernel(benchmark::State& state) {
  WithEigenKernel(state, BM_MlpForwardBackward);
}

}  // namespace

BENCHMARK(BM_SacUpdate)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SacUpdate_EigenKernel)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SacUpdate_TwoThreads)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Td3Update)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DdpgUpdate)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MlpForwardBackward)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MlpForwardBackward_EigenKernel)->Unit(benchmark::kMicrosecond);
