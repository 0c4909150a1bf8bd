#include "uavnav/policy/replay_buffer.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "uavnav/core/demand.h"
#include "uavnav/policy/checkpoint.h"

namespace uavnav::policy {

ReplayBuffer::ReplayBuffer(int capacity, int observation_dim, int action_dim)
    : capacity_(capacity) {
  if (capacity < 1 || observation_dim < 1 || action_dim < 1) {
    throw std::invalid_argument("ReplayBuffer: capacity and dimensions must be >= 1");
  }
  observation_ = Eigen::MatrixXf::Zero(observation_dim, capacity);
  action_ = Eigen::MatrixXf::Zero(action_dim, capacity);
  reward_ = Eigen::RowVectorXf::Zero(capacity);
  next_observation_ = Eigen::MatrixXf::Zero(observation_dim, capacity);
  terminated_ = Eigen::RowVectorXf::Zero(capacity);
}

void ReplayBuffer::KeepFirst(int n) {
  if (n < 0 || n >= capacity_) {
    throw std::invalid_argument("ReplayBuffer::KeepFirst: need 0 <= n < capacity (" +
                                std::to_string(capacity_) + "), got " + std::to_string(n));
  }
  if (total_added_ != 0) throw std::logic_error("ReplayBuffer::KeepFirst: the buffer is not empty");
  keep_first_ = n;
}

void ReplayBuffer::Add(const Eigen::Ref<const Eigen::VectorXf>& observation,
                       const Eigen::Ref<const Eigen::VectorXf>& action, double reward,
                       const Eigen::Ref<const Eigen::VectorXf>& next_observation, bool terminated) {
  if (observation.size() != observation_.rows() || next_observation.size() != observation_.rows() ||
      action.size() != action_.rows()) {
    throw std::invalid_argument("ReplayBuffer::Add: expected observation size " +
                                std::to_string(observation_.rows()) + " and action size " +
                                std::to_string(action_.rows()));
  }
  observation_.col(next_) = observation;
  action_.col(next_) = action;
  reward_(next_) = static_cast<float>(reward);
  next_observation_.col(next_) = next_observation;
  terminated_(next_) = terminated ? 1.0f : 0.0f;
  if (++next_ == capacity_) next_ = keep_first_;
  if (size_ < capacity_) ++size_;
  ++total_added_;
}

void ReplayBuffer::Sample(Rng& rng, TransitionBatch<float>* batch) const {
  if (size_ == 0) throw std::logic_error("ReplayBuffer::Sample: the buffer is empty");
  const int n = batch->size();
  if (batch->observation.rows() != observation_.rows() || batch->action.rows() != action_.rows()) {
    *batch = TransitionBatch<float>(observation_dim(), action_dim(), n);
  }
  // In blocks: draw the block's slots, prefetch them all, then copy (see Gather).
  constexpr int kBlock = 32;
  Eigen::Index slots[kBlock];
  for (int first = 0; first < n; first += kBlock) {
    const int count = std::min(kBlock, n - first);
    for (int k = 0; k < count; ++k) {
      slots[k] = static_cast<Eigen::Index>(rng.UniformInt(static_cast<uint64_t>(size_)));
      Prefetch(slots[k]);
    }
    for (int k = 0; k < count; ++k) {
      const int j = first + k;
      const Eigen::Index i = slots[k];
      batch->observation.col(j) = observation_.col(i);
      batch->action.col(j) = action_.col(i);
      batch->reward(j) = reward_(i);
      batch->next_observation.col(j) = next_observation_.col(i);
      batch->terminated(j) = terminated_(i);
    }
  }
}

void ReplayBuffer::SampleSlots(Rng& rng, int count, std::vector<int>* slots) const {
  if (size_ == 0) throw std::logic_error("ReplayBuffer::SampleSlots: the buffer is empty");
  slots->resize(static_cast<size_t>(count));
  for (int& slot : *slots) slot = static_cast<int>(rng.UniformInt(static_cast<uint64_t>(size_)));
}

void ReplayBuffer::Gather(const std::vector<int>& slots, int begin, int count,
                          TransitionBatch<float>* batch) const {
  UAVNAV_DEMAND(begin >= 0 && count >= 0 && begin + count <= batch->size() &&
                    static_cast<size_t>(begin + count) <= slots.size() &&
                    batch->observation.rows() == observation_.rows() &&
                    batch->action.rows() == action_.rows(),
                "ReplayBuffer::Gather: batch or slots of the wrong shape");
  // The slots are scattered over megabytes: ask for the cache lines kAhead slots ahead of the
  // copy, so that the misses overlap instead of coming one after the other.
  constexpr int kAhead = 16;
  const int end = begin + count;
  for (int j = begin; j < std::min(end, begin + kAhead); ++j) Prefetch(slots[static_cast<size_t>(j)]);
  for (int j = begin; j < end; ++j) {
    if (j + kAhead < end) Prefetch(slots[static_cast<size_t>(j + kAhead)]);
    const Eigen::Index i = slots[static_cast<size_t>(j)];
    batch->observation.col(j) = observation_.col(i);
    batch->action.col(j) = action_.col(i);
    batch->reward(j) = reward_(i);
    batch->next_observation.col(j) = next_observation_.col(i);
    batch->terminated(j) = terminated_(i);
  }
}

void ReplayBuffer::Prefetch(Eigen::Index slot) const {
  for (const Eigen::MatrixXf* m : {&observation_, &action_, &next_observation_}) {
    const float* first = m->data() + slot * m->rows();
    __builtin_prefetch(first);
    __builtin_prefetch(first + m->rows() - 1);
  }
  __builtin_prefetch(reward_.data() + slot);
  __builtin_prefetch(terminated_.data() + slot);
}

void ReplayBuffer::Write(BinaryWriter* out) const {
  out->PutString("replay");
  out->PutI32(capacity_);
  out->PutI32(observation_dim());
  out->PutI32(action_dim());
  out->PutI32(size_);
  out->PutI32(next_);
  out->PutI64(total_added_);
  // Only the filled slots are stored (slots [0, size) are the filled ones at every time).
  const int64_t n = size_;
  out->PutFloats(observation_.data(), n * observation_dim());
  out->PutFloats(action_.data(), n * action_dim());
  out->PutFloats(reward_.data(), n);
  out->PutFloats(next_observation_.data(), n * observation_dim());
  out->PutFloats(terminated_.data(), n);
}

void ReplayBuffer::Read(BinaryReader* in) {
  if (in->GetString() != "replay") in->Fail("corrupt checkpoint: replay section expected");
  const int capacity = in->GetI32();
  const int obs = in->GetI32();
  const int act = in->GetI32();
  if (capacity != capacity_ || obs != observation_dim() || act != action_dim()) {
    in->Fail("replay buffer shape mismatch: file has capacity " + std::to_string(capacity) +
             ", observation_dim " + std::to_string(obs) + ", action_dim " + std::to_string(act) +
             "; this buffer has " + std::to_string(capacity_) + ", " +
             std::to_string(observation_dim()) + ", " + std::to_string(action_dim()));
  }
  const int size = in->GetI32();
  const int next = in->GetI32();
  const int64_t total = in->GetI64();
  if (size < 0 || size > capacity_ || next < 0 || next >= capacity_ || total < size ||
      (size == capacity_ && next < keep_first_)) {
    in->Fail("corrupt checkpoint: replay counters out of range");
  }
  const int64_t n = size;
  in->GetFloatsInto(observation_.data(), n * obs, "replay observations");
  in->GetFloatsInto(action_.data(), n * act, "replay actions");
  in->GetFloatsInto(reward_.data(), n, "replay rewards");
  in->GetFloatsInto(next_observation_.data(), n * obs, "replay next observations");
  in->GetFloatsInto(terminated_.data(), n, "replay terminated flags");
  size_ = size;
  next_ = next;
  total_added_ = total;
}

}  // namespace uavnav::policy
