#pragma once
/**
 * @file
 * A fully connected ReLU network on Eigen with a hand-written backward pass.
 *
 * Batches are columns: an input batch is an [input_dim x batch] matrix. The parameters (Mlp) are
 * kept apart from the buffers used to run them (MlpWorkspace), so one set of weights can be run
 * by several workspaces, e.g. a batch-1 workspace to act and a batch-256 one to learn. All
 * parameters live in one flat vector, which makes the optimiser, the soft target update and
 * checkpoints a loop over one array. The scalar is a template parameter so that tests can run
 * the very same code in double precision against finite differences.
 */

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "uavnav/core/demand.h"
#include "uavnav/policy/gemm.h"
#include "uavnav/policy/random.h"

namespace uavnav::policy {

/** Dynamic column-major matrix of the given scalar. */
template <typename Scalar>
using MatrixX = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
/** Dynamic column vector of the given scalar. */
template <typename Scalar>
using VectorX = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
/** Dynamic row vector of the given scalar (one value per batch column). */
template <typename Scalar>
using RowVectorX = Eigen::Matrix<Scalar, 1, Eigen::Dynamic>;

/** A half-open range of batch columns [begin, begin + count). */
struct ColumnRange {
  int begin = 0;  ///< first column
  int count = 0;  ///< number of columns; 0 means none
};

template <typename Scalar>
class Mlp;

/**
 * The buffers one forward and backward pass of an Mlp needs, for a fixed batch size.
 *
 * Allocated once at construction; Forward/Backward then never allocate.
 */
template <typename Scalar>
class MlpWorkspace {
 public:
  MlpWorkspace() = default;
  /**
   * Buffers for `net` at `batch` columns.
   * @throws std::invalid_argument when batch < 1.
   */
  MlpWorkspace(const Mlp<Scalar>& net, int batch);

  /** Columns this workspace holds. */
  int batch() const { return batch_; }
  /** The input batch [input_dim x batch]: write it before Forward. */
  MatrixX<Scalar>& input() { return activations_.front(); }
  /** The input batch (read-only). */
  const MatrixX<Scalar>& input() const { return activations_.front(); }
  /** The network output [output_dim x batch] after Forward. */
  const MatrixX<Scalar>& output() const { return activations_.back(); }
  /** Gradient of the loss w.r.t. the output: write it (the columns used) before Backward. */
  MatrixX<Scalar>& output_grad() { return deltas_.back(); }
  /** Gradient of the loss w.r.t. the input, for the input columns requested in Backward. */
  const MatrixX<Scalar>& input_grad() const { return deltas_.front(); }

  /** Rows of the widest layer (for scratch buffers of PermuteColumns). */
  int max_layer_size() const { return *std::max_element(sizes_.begin(), sizes_.end()); }

  /**
   * Between Forward and Backward: reorders columns [begin, begin + order.size()) of every
   * stored activation so that column begin + k then holds the old column begin + order[k].
   * Used to make the columns that carry gradient contiguous. `scratch` needs at least
   * max_layer_size() rows and order.size() columns. No allocation.
   */
  void PermuteColumns(int begin, const std::vector<int>& order, MatrixX<Scalar>* scratch) {
    const int n = static_cast<int>(order.size());
    UAVNAV_DEMAND(begin >= 0 && begin + n <= batch_, "permutation out of range");
    UAVNAV_DEMAND(scratch->rows() >= max_layer_size() && scratch->cols() >= n,
                         "scratch too small");
    for (MatrixX<Scalar>& a : activations_) {
      for (int k = 0; k < n; ++k) scratch->col(k).head(a.rows()) = a.col(begin + order[k]);
      a.middleCols(begin, n) = scratch->topLeftCorner(a.rows(), n);
    }
  }

 private:
  friend class Mlp<Scalar>;
  int batch_ = 0;
  std::vector<int> sizes_;
  // activations_[0] is the input, activations_[l] the output of layer l (after ReLU if hidden).
  std::vector<MatrixX<Scalar>> activations_;
  // deltas_[l] is the loss gradient w.r.t. the pre-activation of activations_[l]
  // (deltas_[0]: w.r.t. the input).
  std::vector<MatrixX<Scalar>> deltas_;
  // Per layer: forward W x, weight gradient δ xᵀ, input gradient Wᵀ δ.
  std::vector<GemmSite<Scalar>> forward_gemm_, weight_gemm_, input_gemm_;
};

/**
 * Parameters of a fully connected network: input -> hidden ReLU layers -> linear output.
 *
 * Layer l computes z = W_l x + b_l with W_l [out x in]; hidden layers apply ReLU.
 */
template <typename Scalar>
class Mlp {
 public:
  Mlp() = default;

  /**
   * A network with the given layer sizes; parameters are zero until Initialize().
   * @throws std::invalid_argument when a size is < 1.
   */
  Mlp(int input_dim, const std::vector<int>& hidden, int output_dim) {
    sizes_.push_back(input_dim);
    for (int h : hidden) sizes_.push_back(h);
    sizes_.push_back(output_dim);
    for (int s : sizes_) {
      if (s < 1)
        throw std::invalid_argument("Mlp: every layer size must be >= 1, got " + std::to_string(s));
    }
    Eigen::Index offset = 0;
    for (int l = 0; l + 1 < static_cast<int>(sizes_.size()); ++l) {
      weight_offset_.push_back(offset);
      offset += static_cast<Eigen::Index>(sizes_[l + 1]) * sizes_[l];
      bias_offset_.push_back(offset);
      offset += sizes_[l + 1];
    }
    parameters_ = VectorX<Scalar>::Zero(offset);
  }

  /** Input size. */
  int input_dim() const { return sizes_.front(); }
  /** Output size. */
  int output_dim() const { return sizes_.back(); }
  /** Number of affine layers (hidden layers + 1). */
  int num_layers() const { return static_cast<int>(sizes_.size()) - 1; }
  /** Sizes [input, hidden..., output]. */
  const std::vector<int>& layer_sizes() const { return sizes_; }
  /** Hidden layer sizes. */
  std::vector<int> hidden_sizes() const { return {sizes_.begin() + 1, sizes_.end() - 1}; }
  /** Total number of scalars in the parameter vector. */
  Eigen::Index num_parameters() const { return parameters_.size(); }

  /** All parameters, flat: W_0, b_0, W_1, b_1, ... (each W column-major). */
  VectorX<Scalar>& parameters() { return parameters_; }
  /** All parameters, flat (read-only). */
  const VectorX<Scalar>& parameters() const { return parameters_; }

  /** View of W_l inside a flat vector with this network's layout (parameters or gradient). */
  Eigen::Map<MatrixX<Scalar>> WeightIn(VectorX<Scalar>& flat, int layer) const {
    return {flat.data() + weight_offset_[layer], sizes_[layer + 1], sizes_[layer]};
  }
  /** Read-only view of W_l inside a flat vector with this layout. */
  Eigen::Map<const MatrixX<Scalar>> WeightIn(const VectorX<Scalar>& flat, int layer) const {
    return {flat.data() + weight_offset_[layer], sizes_[layer + 1], sizes_[layer]};
  }
  /** View of b_l inside a flat vector with this layout. */
  Eigen::Map<VectorX<Scalar>> BiasIn(VectorX<Scalar>& flat, int layer) const {
    return {flat.data() + bias_offset_[layer], sizes_[layer + 1]};
  }
  /** Read-only view of b_l inside a flat vector with this layout. */
  Eigen::Map<const VectorX<Scalar>> BiasIn(const VectorX<Scalar>& flat, int layer) const {
    return {flat.data() + bias_offset_[layer], sizes_[layer + 1]};
  }
  /** W_l of this network. */
  Eigen::Map<MatrixX<Scalar>> weight(int layer) { return WeightIn(parameters_, layer); }
  /** W_l of this network (read-only). */
  Eigen::Map<const MatrixX<Scalar>> weight(int layer) const { return WeightIn(parameters_, layer); }
  /** b_l of this network. */
  Eigen::Map<VectorX<Scalar>> bias(int layer) { return BiasIn(parameters_, layer); }
  /** b_l of this network (read-only). */
  Eigen::Map<const VectorX<Scalar>> bias(int layer) const { return BiasIn(parameters_, layer); }

  /**
   * PyTorch's default nn.Linear initialisation: W and b uniform in ±1/sqrt(fan_in).
   * `last_layer_scale` multiplies the range of the output layer (1 = PyTorch default).
   */
  void Initialize(Rng& rng, double last_layer_scale = 1.0) {
    for (int l = 0; l < num_layers(); ++l) {
      double bound = 1.0 / std::sqrt(static_cast<double>(sizes_[l]));
      if (l + 1 == num_layers()) bound *= last_layer_scale;
      auto w = weight(l);
      for (Eigen::Index j = 0; j < w.cols(); ++j)
        for (Eigen::Index i = 0; i < w.rows(); ++i)
          w(i, j) = static_cast<Scalar>(rng.Uniform(-bound, bound));
      auto b = bias(l);
      for (Eigen::Index i = 0; i < b.size(); ++i)
        b(i) = static_cast<Scalar>(rng.Uniform(-bound, bound));
    }
  }

  /** True when `ws` was made for a network of this shape. */
  bool Fits(const MlpWorkspace<Scalar>& ws) const { return ws.sizes_ == sizes_; }

  /**
   * Runs the first `columns` columns of ws.input() through the network into ws.output()
   * (all columns when `columns` < 0). No allocation.
   */
  void Forward(MlpWorkspace<Scalar>& ws, int columns = -1) const {
    UAVNAV_DEMAND(Fits(ws), "workspace made for another network shape");
    const int n = columns < 0 ? ws.batch_ : columns;
    UAVNAV_DEMAND(n <= ws.batch_, "more columns than the workspace holds");
    for (int l = 0; l < num_layers(); ++l) {
      const MatrixX<Scalar>& x = ws.activations_[l];
      MatrixX<Scalar>& z = ws.activations_[l + 1];
      const auto w = weight(l);
      // z = b (broadcast), then z += W x in the GEMM kernel, then ReLU in place.
      z.leftCols(n).colwise() = bias(l);
      if (w.rows() == 1) {
        // A single output row is a vector-matrix product: Eigen's GEMV, no packing.
        z.leftCols(n).noalias() += w * x.leftCols(n);
      } else if (n == 1) {
        // One column (acting): a matrix-vector product, no packing either.
        z.col(0).noalias() += w * x.col(0);
      } else {
        ws.forward_gemm_[l].template Accumulate<false, false>(
            w.rows(), n, w.cols(), w.data(), w.rows(), x.data(), x.rows(), z.data(), z.rows());
      }
      if (l + 1 < num_layers()) z.leftCols(n) = z.leftCols(n).cwiseMax(Scalar(0));
    }
  }

  /**
   * Back-propagates ws.output_grad() after a Forward on the same workspace. No allocation.
   *
   * @param ws the workspace of that Forward; receives input_grad().
   * @param param_grad when not null, receives dLoss/dparameters (overwritten, this network's
   *        flat layout) summed over the columns in `param_columns` only.
   * @param param_columns columns whose output gradient counts for the parameter gradient.
   * @param input_columns columns for which ws.input_grad() is computed (count 0: none).
   * Columns outside both ranges are ignored; output_grad() must be set on both ranges.
   */
  void Backward(MlpWorkspace<Scalar>& ws, VectorX<Scalar>* param_grad, ColumnRange param_columns,
                ColumnRange input_columns = {}) const {
    UAVNAV_DEMAND(Fits(ws), "workspace made for another network shape");
    UAVNAV_DEMAND(param_grad == nullptr || param_grad->size() == num_parameters(),
                         "gradient vector of the wrong size");
    // Hidden deltas are needed on the hull of both column ranges.
    int begin = ws.batch_, end = 0;
    for (const ColumnRange& r : {param_columns, input_columns}) {
      if (r.count <= 0) continue;
      UAVNAV_DEMAND(r.begin >= 0 && r.begin + r.count <= ws.batch_, "column range");
      begin = std::min(begin, r.begin);
      end = std::max(end, r.begin + r.count);
    }
    if (end <= begin) return;
    const int n = end - begin;
    for (int l = num_layers() - 1; l >= 0; --l) {
      const auto w = weight(l);
      const MatrixX<Scalar>& delta = ws.deltas_[l + 1];
      if (param_grad != nullptr && param_columns.count > 0) {
        // dW = δ xᵀ, db = Σ_columns δ over the parameter columns.
        const int c0 = param_columns.begin, nc = param_columns.count;
        const MatrixX<Scalar>& x = ws.activations_[l];
        auto grad_w = WeightIn(*param_grad, l);
        if (w.rows() == 1) {
          grad_w.noalias() = delta.middleCols(c0, nc) * x.middleCols(c0, nc).transpose();  // GEMV
        } else {
          grad_w.setZero();
          ws.weight_gemm_[l].template Accumulate<false, true>(
              w.rows(), w.cols(), nc, delta.data() + delta.rows() * c0, delta.rows(),
              x.data() + x.rows() * c0, x.rows(), grad_w.data(), grad_w.rows());
        }
        BiasIn(*param_grad, l).noalias() = delta.middleCols(c0, nc).rowwise().sum();
      }
      const int c0 = l > 0 ? begin : input_columns.begin;
      const int nc = l > 0 ? n : input_columns.count;
      if (nc <= 0) continue;
      // δ_prev = Wᵀ δ, then the ReLU derivative (pass where the activation was positive).
      MatrixX<Scalar>& prev = ws.deltas_[l];
      prev.middleCols(c0, nc).setZero();
      ws.input_gemm_[l].template Accumulate<true, false>(
          w.cols(), nc, w.rows(), w.data(), w.rows(), delta.data() + delta.rows() * c0,
          delta.rows(), prev.data() + prev.rows() * c0, prev.rows());
      if (l > 0) {
        prev.middleCols(c0, nc) = (ws.activations_[l].middleCols(c0, nc).array() > Scalar(0))
                                      .select(prev.middleCols(c0, nc), Scalar(0));
      }
    }
  }

 private:
  std::vector<int> sizes_;
  std::vector<Eigen::Index> weight_offset_;
  std::vector<Eigen::Index> bias_offset_;
  VectorX<Scalar> parameters_;
};

template <typename Scalar>
MlpWorkspace<Scalar>::MlpWorkspace(const Mlp<Scalar>& net, int batch)
    : batch_(batch), sizes_(net.layer_sizes()) {
  if (batch < 1) throw std::invalid_argument("MlpWorkspace: batch must be >= 1");
  for (int s : sizes_) {
    activations_.push_back(MatrixX<Scalar>::Zero(s, batch));
    deltas_.push_back(MatrixX<Scalar>::Zero(s, batch));
  }
  for (size_t l = 0; l + 1 < sizes_.size(); ++l) {
    const int in = sizes_[l], out = sizes_[l + 1];
    forward_gemm_.emplace_back(out, batch, in);
    weight_gemm_.emplace_back(out, in, batch);
    input_gemm_.emplace_back(in, batch, out);
  }
}

/** Soft target update, target <- tau * source + (1 - tau) * target, over flat vectors. */
template <typename Scalar>
void SoftUpdate(const VectorX<Scalar>& source, double tau, VectorX<Scalar>* target) {
  UAVNAV_DEMAND(source.size() == target->size(), "soft update of different shapes");
  const Scalar t = static_cast<Scalar>(tau);
  target->array() = t * source.array() + (Scalar(1) - t) * target->array();
}

}  // namespace uavnav::policy
