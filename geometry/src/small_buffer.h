#pragma once
// A small-buffer vector for the scratch of the geometry module's const queries. Private.

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace uavnav::geometry {

/**
 * A vector with room for N elements inside it (no allocation for the usual sizes; more spill to
 * the heap), for the scratch of const queries that must stay thread-safe.
 */
template <class T, size_t N>
class SmallBuffer {
 public:
  SmallBuffer() = default;
  SmallBuffer(const SmallBuffer&) = delete;
  SmallBuffer& operator=(const SmallBuffer&) = delete;
  void push_back(const T& value) {
    if (size_ == capacity_) Grow();
    data_[size_++] = value;
  }
  void pop_back() { --size_; }
  T* begin() { return data_; }
  T* end() { return data_ + size_; }
  T& operator[](size_t k) { return data_[k]; }
  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }

 private:
  void Grow() {
    std::vector<T> bigger(2 * capacity_);
    std::copy(data_, data_ + size_, bigger.begin());
    heap_ = std::move(bigger);
    data_ = heap_.data();
    capacity_ = heap_.size();
  }
  T stack_[N];
  std::vector<T> heap_;
  T* data_ = stack_;
  size_t size_ = 0;
  size_t capacity_ = N;
};

}  // namespace uavnav::geometry
