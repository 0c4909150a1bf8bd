#pragma once
/**
 * @file
 * Uniform experience replay storing (s, a, r, s', terminated) as float columns.
 */

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "uavnav/policy/mlp.h"
#include "uavnav/policy/random.h"

namespace uavnav::policy {

class BinaryWriter;
class BinaryReader;

/** A minibatch of transitions, one per column. */
template <typename Scalar>
struct TransitionBatch {
  TransitionBatch() = default;
  /** Zero batch of `size` transitions. */
  TransitionBatch(int observation_dim, int action_dim, int size)
      : observation(MatrixX<Scalar>::Zero(observation_dim, size)),
        action(MatrixX<Scalar>::Zero(action_dim, size)),
        reward(RowVectorX<Scalar>::Zero(size)),
        next_observation(MatrixX<Scalar>::Zero(observation_dim, size)),
        terminated(RowVectorX<Scalar>::Zero(size)) {}
  /** Number of transitions. */
  int size() const { return static_cast<int>(reward.size()); }

  MatrixX<Scalar> observation;       ///< s  [observation_dim x size]
  MatrixX<Scalar> action;            ///< a  [action_dim x size]
  RowVectorX<Scalar> reward;         ///< r  [1 x size]
  MatrixX<Scalar> next_observation;  ///< s' [observation_dim x size]
  RowVectorX<Scalar> terminated;     ///< 1 where s' is terminal (no bootstrap), else 0
};

/**
 * A fixed-capacity ring buffer of transitions with uniform sampling (with replacement).
 *
 * Once full, each Add overwrites the oldest transition, except the first keep_first() ever
 * added, which stay (e.g. demonstrations, as in DQfD). Memory is allocated once.
 */
class ReplayBuffer {
 public:
  /**
   * An empty buffer.
   * @throws std::invalid_argument when a size is < 1.
   */
  ReplayBuffer(int capacity, int observation_dim, int action_dim);

  /**
   * Stores one transition (overwriting the oldest when full).
   * @throws std::invalid_argument on wrong vector sizes.
   */
  void Add(const Eigen::Ref<const Eigen::VectorXf>& observation,
           const Eigen::Ref<const Eigen::VectorXf>& action, double reward,
           const Eigen::Ref<const Eigen::VectorXf>& next_observation, bool terminated);

  /**
   * Fills `batch` (its size fixes the count) with transitions drawn uniformly with replacement.
   * No allocation when `batch` already has the right shape.
   * @throws std::logic_error when the buffer is empty.
   */
  void Sample(Rng& rng, TransitionBatch<float>* batch) const;

  /**
   * Sample() in two parts, for filling a batch from several threads: the slots, drawn from
   * `rng` as Sample() draws them (`count` of them into `slots`; no allocation once it has the
   * capacity), then Gather() copies some of them into batch columns.
   * @throws std::logic_error when the buffer is empty.
   */
  void SampleSlots(Rng& rng, int count, std::vector<int>* slots) const;
  /**
   * Copies the transitions in slots[begin, begin + count) into columns [begin, begin + count) of
   * `batch` (which must have the buffer's dimensions and at least begin + count columns).
   * Different column ranges may be gathered concurrently. No allocation.
   */
  void Gather(const std::vector<int>& slots, int begin, int count,
              TransitionBatch<float>* batch) const;

  /**
   * Keeps the first `n` transitions added for good: once full, Add cycles over the slots
   * [n, capacity) only. Call on an empty buffer.
   * @throws std::invalid_argument unless 0 <= n < capacity; std::logic_error when not empty.
   */
  void KeepFirst(int n);
  /** Number of transitions that are never overwritten. */
  int keep_first() const { return keep_first_; }

  /** Stored transitions. */
  int size() const { return size_; }
  /** Maximum number of transitions. */
  int capacity() const { return capacity_; }
  /** Slot the next Add writes. */
  int next_index() const { return next_; }
  /** Total transitions ever added. */
  int64_t total_added() const { return total_added_; }
  /** Observation size. */
  int observation_dim() const { return static_cast<int>(observation_.rows()); }
  /** Action size. */
  int action_dim() const { return static_cast<int>(action_.rows()); }
  /** Reward stored in slot i (for tests and inspection). */
  float reward(int i) const { return reward_(i); }
  /** Observation stored in slot i. */
  Eigen::VectorXf observation(int i) const { return observation_.col(i); }
  /** The action of slot i. */
  Eigen::VectorXf action(int i) const { return action_.col(i); }

  /** Appends the buffer (shape, counters and the stored transitions) to a checkpoint. */
  void Write(BinaryWriter* out) const;
  /**
   * Restores a buffer written by Write().
   * @throws CheckpointError on a shape mismatch or a corrupt section.
   */
  void Read(BinaryReader* in);

 private:
  // Prefetches the cache lines of the transition in `slot`.
  void Prefetch(Eigen::Index slot) const;

  int capacity_;
  int keep_first_ = 0;
  int size_ = 0;
  int next_ = 0;
  int64_t total_added_ = 0;
  Eigen::MatrixXf observation_;
  Eigen::MatrixXf action_;
  Eigen::RowVectorXf reward_;
  Eigen::MatrixXf next_observation_;
  Eigen::RowVectorXf terminated_;
};

}  // namespace uavnav::policy
