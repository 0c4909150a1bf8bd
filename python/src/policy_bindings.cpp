// _uavnav.Policy: a checkpointed SAC/TD3/DDPG agent that maps observations to actions.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstring>
#include <memory>
#include <string>

#include "bindings.h"
#include "conversions.h"
#include "uavnav/experiments/training.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/policy/agent.h"
#include "uavnav/policy/random.h"

namespace uavnav::python {
namespace {

/**
 * The agent of a checkpoint, as hybrid::PolicyController flies it: the policy mean when
 * deterministic, else (SAC) a sample drawn from the policy's own generator, which reset(seed)
 * seeds as PolicyController::Reset does for episode `seed`.
 */
class Policy {
 public:
  explicit Policy(const std::string& path)
      : path_(path), agent_(LoadingFile(path, [&] { return policy::LoadAgent(path, &metadata_); })),
        action_(agent_->action_dim()) {}

  py::array_t<float> Act(py::handle observation, bool deterministic) {
    const int dim = agent_->observation_dim();
    const int adim = agent_->action_dim();
    const py::array_t<float, py::array::c_style> obs = AsFloat32Array(observation, "observation");
    const bool batched = obs.ndim() == 2;
    if (!(obs.ndim() == 1 || batched) || obs.shape(obs.ndim() - 1) != dim) {
      throw py::value_error("observation: expected shape (" + std::to_string(dim) +
                            ",) or (batch, " + std::to_string(dim) + ") for " + path_ + ", got " +
                            ShapeText(obs));
    }
    const py::ssize_t rows = batched ? obs.shape(0) : 1;
    py::array_t<float> out = batched ? py::array_t<float>({rows, py::ssize_t{adim}})
                                     : py::array_t<float>(adim);
    float* out_data = out.mutable_data();
    for (py::ssize_t r = 0; r < rows; ++r) {
      Eigen::Map<const Eigen::VectorXf> row(obs.data() + r * dim, dim);
      agent_->ActInto(row, deterministic, rng_, action_);
      std::memcpy(out_data + r * adim, action_.data(), sizeof(float) * adim);
    }
    return out;
  }

  void Reset(uint64_t seed) { rng_ = policy::Rng(policy::MixSeed(seed, 0xac7)); }

  const std::string& path() const { return path_; }
  const policy::Agent& agent() const { return *agent_; }
  const policy::Metadata& metadata() const { return metadata_; }

 private:
  std::string path_;
  policy::Metadata metadata_;
  std::unique_ptr<policy::Agent> agent_;
  policy::Rng rng_{0};
  policy::Action action_;
};

}  // namespace

void BindPolicy(py::module_& m) {
  py::class_<Policy>(m, "Policy", "A trained agent loaded from a checkpoint (use uavnav.load_policy).")
      .def(py::init<const std::string&>(), py::arg("path"))
      .def("act", &Policy::Act, py::arg("observation"), py::arg("deterministic") = true,
           "Action(s) in [-1, 1]^3 (float32) for one observation (dim,) or a batch (b, dim).")
      .def("reset", &Policy::Reset, py::arg("seed"),
           "Seeds the sampling of act(deterministic=False) as the C++ evaluation does for "
           "episode `seed`.")
      .def_property_readonly("path", &Policy::path)
      .def_property_readonly("algorithm", [](const Policy& p) { return p.agent().algorithm(); })
      .def_property_readonly("observation_dim", [](const Policy& p) { return p.agent().observation_dim(); })
      .def_property_readonly("action_dim", [](const Policy& p) { return p.agent().action_dim(); })
      .def_property_readonly("update_steps", [](const Policy& p) { return p.agent().update_steps(); })
      .def_property_readonly("metadata", &Policy::metadata,
                             "What the checkpoint records (env.profile, env.observation, ...).");
}

}  // namespace uavnav::python
