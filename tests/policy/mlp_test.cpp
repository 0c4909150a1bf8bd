#include "uavnav/policy/mlp.h"

#include <catch2/catch.hpp>

#include "test_helpers.h"
#include "uavnav/policy/adam.h"

namespace uavnav::policy {
namespace {

using testing::CentralDifference;
using testing::RandomMatrix;
using testing::RelativeError;

TEST_CASE("Mlp forward matches a hand computation", "[mlp]") {
  Mlp<double> net(2, {3}, 1);
  net.weight(0) << 1, -1, 0.5, 2, -3, 0;
  net.bias(0) << 0.1, -5, 0.2;
  net.weight(1) << 1, 2, 3;
  net.bias(1) << 0.5;
  MlpWorkspace<double> ws(net, 1);
  ws.input() << 1, 2;
  net.Forward(ws);
  // hidden = relu([1-1*... ]) = relu([1*1 + -1*2 + 0.1? ...]) computed explicitly:
  const Eigen::Vector3d z = net.weight(0) * Eigen::Vector2d(1, 2) + net.bias(0);
  const Eigen::Vector3d h = z.cwiseMax(0.0);
  CHECK(ws.output()(0, 0) == Approx(h.dot(Eigen::Vector3d(1, 2, 3)) + 0.5));
  CHECK(net.num_parameters() == 2 * 3 + 3 + 3 * 1 + 1);
}

TEST_CASE("Mlp backward matches central differences in double", "[mlp][gradient]") {
  Rng rng(7);
  Mlp<double> net(5, {7, 6}, 3);
  net.Initialize(rng);
  const int batch = 4;
  MlpWorkspace<double> ws(net, batch);
  const Eigen::MatrixXd input = RandomMatrix(5, batch, rng);
  const Eigen::MatrixXd weights = RandomMatrix(3, batch, rng);  // loss = Σ weights ⊙ output
  auto loss = [&] {
    ws.input() = input;
    net.Forward(ws);
    return (weights.array() * ws.output().array()).sum();
  };
  loss();
  ws.output_grad() = weights;
  Eigen::VectorXd grad(net.num_parameters());
  net.Backward(ws, &grad, {0, batch}, {0, batch});
  const Eigen::MatrixXd input_grad = ws.input_grad();

  Eigen::VectorXd params = net.parameters();
  auto param_loss = [&] {
    net.parameters() = params;
    return loss();
  };
  const Eigen::VectorXd fd = CentralDifference(&params, param_loss);
  INFO("relative error " << RelativeError(grad, fd));
  CHECK(RelativeError(grad, fd) <= 1e-6);
  CHECK(testing::MaxEntryRelativeError(grad, fd, 1e-3) <= 1e-6);

  net.parameters() = params;
  Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(input.data(), input.size());
  auto input_loss = [&] {
    ws.input() = Eigen::Map<const Eigen::MatrixXd>(x.data(), 5, batch);
    net.Forward(ws);
    return (weights.array() * ws.output().array()).sum();
  };
  const Eigen::VectorXd fd_x = CentralDifference(&x, input_loss);
  const Eigen::VectorXd an_x =
      Eigen::Map<const Eigen::VectorXd>(input_grad.data(), input_grad.size());
  CHECK(RelativeError(an_x, fd_x) <= 1e-6);
}

TEST_CASE("Mlp backward restricts parameter gradients to the requested columns", "[mlp]") {
  Rng rng(3);
  Mlp<double> net(4, {8}, 2);
  net.Initialize(rng);
  MlpWorkspace<double> wide(net, 6), narrow(net, 2);
  const Eigen::MatrixXd input = RandomMatrix(4, 6, rng);
  const Eigen::MatrixXd g = RandomMatrix(2, 6, rng);
  wide.input() = input;
  net.Forward(wide);
  wide.output_grad() = g;
  Eigen::VectorXd grad_wide(net.num_parameters()), grad_narrow(net.num_parameters());
  net.Backward(wide, &grad_wide, {2, 2}, {4, 2});
  narrow.input() = input.middleCols(2, 2);
  net.Forward(narrow);
  narrow.output_grad() = g.middleCols(2, 2);
  net.Backward(narrow, &grad_narrow, {0, 2});
  CHECK((grad_wide - grad_narrow).norm() <= 1e-14 * grad_narrow.norm());
  // Input gradient of columns 4..5 equals the input gradient of those columns alone.
  MlpWorkspace<double> tail(net, 2);
  tail.input() = input.rightCols(2);
  net.Forward(tail);
  tail.output_grad() = g.rightCols(2);
  net.Backward(tail, nullptr, {}, {0, 2});
  CHECK((wide.input_grad().rightCols(2) - tail.input_grad()).norm() <= 1e-14);
}

TEST_CASE("Mlp in float agrees with double", "[mlp]") {
  Rng rng(11);
  Mlp<double> net_d(15, {256, 256}, 6);
  net_d.Initialize(rng);
  Mlp<float> net_f(15, {256, 256}, 6);
  net_f.parameters() = net_d.parameters().cast<float>();
  MlpWorkspace<double> ws_d(net_d, 128);
  MlpWorkspace<float> ws_f(net_f, 128);
  ws_d.input() = RandomMatrix(15, 128, rng);
  ws_f.input() = ws_d.input().cast<float>();
  net_d.Forward(ws_d);
  net_f.Forward(ws_f);
  CHECK((ws_f.output().cast<double>() - ws_d.output()).norm() <= 1e-5 * ws_d.output().norm());
}

TEST_CASE("Mlp rejects invalid sizes", "[mlp]") {
  CHECK_THROWS_WITH(Mlp<float>(0, {4}, 1), Catch::Contains("must be >= 1, got 0"));
  Mlp<float> net(2, {4}, 1);
  CHECK_THROWS_WITH(MlpWorkspace<float>(net, 0), Catch::Contains("batch must be >= 1"));
}

TEST_CASE("Adam matches the bias-corrected update rule", "[adam]") {
  Adam<double> adam(2);
  Eigen::VectorXd p(2), g(2);
  p << 1.0, -2.0;
  g << 0.5, -4.0;
  adam.Step(g, 0.1, &p);
  // First step: m̂ = g, v̂ = g², so the step is lr · g / (|g| + ε) = ±lr (almost).
  CHECK(p(0) == Approx(1.0 - 0.1 * 0.5 / (0.5 + 1e-8)).epsilon(1e-14));
  CHECK(p(1) == Approx(-2.0 + 0.1 * 4.0 / (4.0 + 1e-8)).epsilon(1e-14));
  Eigen::VectorXd g2(2);
  g2 << 1.0, 1.0;
  adam.Step(g2, 0.1, &p);
  const double m0 = 0.9 * 0.1 * 0.5 + 0.1 * 1.0, v0 = 0.999 * 0.001 * 0.25 + 0.001 * 1.0;
  const double expected = 1.0 - 0.1 * 0.5 / (0.5 + 1e-8) -
                          0.1 * (m0 / (1 - 0.81)) / (std::sqrt(v0 / (1 - 0.998001)) + 1e-8);
  CHECK(p(0) == Approx(expected).epsilon(1e-12));
  CHECK(adam.steps() == 2);
}

TEST_CASE("Adam minimises a quadratic", "[adam]") {
  Adam<double> adam(3);
  Eigen::VectorXd p = Eigen::VectorXd::Constant(3, 5.0), target(3);
  target << 1, -2, 0.5;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::VectorXd g = 2 * (p - target);
    adam.Step(g, 0.01, &p);
  }
  CHECK((p - target).norm() < 1e-3);
}

TEST_CASE("Soft update arithmetic", "[mlp]") {
  Eigen::VectorXf source(3), target(3);
  source << 1, 2, 3;
  target << 10, 20, 30;
  SoftUpdate(source, 0.005, &target);
  CHECK(target(0) == Approx(0.005f * 1 + 0.995f * 10));
  CHECK(target(2) == Approx(0.005f * 3 + 0.995f * 30));
  SoftUpdate(source, 1.0, &target);
  CHECK(target == source);
}

}  // namespace
}  // namespace uavnav::policy
