#pragma once
/**
 * @file
 * An agent's deterministic policy as plain layers, for exporting it to other runtimes.
 */

#include <Eigen/Core>
#include <vector>

namespace uavnav::policy {

/** One affine layer y = W x + b. */
struct ActorLayer {
  Eigen::MatrixXf weight;  ///< W, [outputs x inputs]
  Eigen::VectorXf bias;    ///< b, [outputs]
};

/**
 * The function behind Agent::ActInto(observation, deterministic = true, ...):
 *
 *   h_0 = observation,  h_l = relu(W_l h_{l-1} + b_l) for l < L,  action = tanh(W_L h_{L-1} + b_L)
 *
 * with the layers in order (L = layers.size()). No scaling of the observation comes before the
 * first layer: the agent feeds the observation as the environment built it. For SAC the last
 * layer holds the rows of the mean μ only (the log σ rows matter only for sampling), so that the
 * action is tanh(μ), the action the library flies; for TD3 and DDPG it is the actor's output.
 */
struct ActorNetwork {
  std::vector<ActorLayer> layers;  ///< the affine layers, first to last

  /** Inputs of the first layer. */
  int observation_dim() const { return static_cast<int>(layers.front().weight.cols()); }
  /** Outputs of the last layer. */
  int action_dim() const { return static_cast<int>(layers.back().weight.rows()); }

  /**
   * @throws core::ConfigError("ActorNetwork", "layers[l]...", ...) when there is no layer, a
   *   layer's inputs are not the previous layer's outputs, a bias has the wrong size, or a weight
   *   or bias is not finite (the exports would write a network that computes NaN).
   */
  void Validate() const;
};

}  // namespace uavnav::policy
