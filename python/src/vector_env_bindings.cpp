// _uavnav.VectorEnv: n UavNavEnvs stepped on worker threads, Gymnasium's vector API.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bindings.h"
#include "conversions.h"
#include "env_outputs.h"
#include "env_slot.h"
#include "worker_pool.h"

namespace uavnav::python {
namespace {

using hybrid::EnvConfig;
using hybrid::SupervisorConfig;
using ScenarioPtr = std::shared_ptr<geometry::Scenario>;

/**
 * n envs stepped on worker threads with the GIL released, Gymnasium's vector API and its
 * "next-step" autoreset (Gymnasium 1.x's default): the step on which env i ends returns its
 * final observation with terminated/truncated set; the next step() ignores actions[i], resets
 * env i and returns its first observation with reward 0, terminated = truncated = False.
 */
class VectorEnv {
 public:
  VectorEnv(int n, const ScenarioPtr& scenario, const EnvConfig& config,
            const std::optional<SupervisorConfig>& supervisor, int threads)
      : pool_(CheckedThreads(n, threads)) {
    if (n < 1 || n > static_cast<int>(Block::kMaxEnvs)) {
      throw py::value_error("num_envs: must be in [1, " + std::to_string(Block::kMaxEnvs) +
                            "], got " + std::to_string(n));
    }
    for (int i = 0; i < n; ++i) {
      slots_.push_back(std::make_unique<EnvSlot>(scenario, config, supervisor, n));
    }
    dim_ = slots_[0]->env().observation_dim();
    recycled_ = std::make_unique<RecycledOutputs>(n, dim_);
    results_.resize(n);
    episodes_.resize(n);
    errors_.resize(n);
    supervised_ = supervisor.has_value();
  }

  int num_envs() const { return static_cast<int>(slots_.size()); }
  int threads() const { return pool_.threads(); }
  int observation_dim() const { return dim_; }
  const EnvSlot& slot(int i) const {
    if (i < 0 || i >= num_envs()) throw py::index_error("env index out of range");
    return *slots_[i];
  }

  py::tuple Reset(py::handle seed, py::handle options) {
    const std::unique_lock<std::mutex> busy = Claim();
    CheckResetOptions(options);
    const int n = num_envs();
    std::vector<std::optional<uint64_t>> seeds(n);
    // A list, tuple or array of seeds (NumPy arrays have __index__ too, so test that second).
    if (!seed.is_none() && PySequence_Check(seed.ptr()) && !PyUnicode_Check(seed.ptr()) &&
        !PyLong_Check(seed.ptr())) {
      py::sequence list = py::reinterpret_borrow<py::sequence>(seed);
      if (static_cast<int>(list.size()) != n) {
        throw py::value_error("seed: expected " + std::to_string(n) + " seeds, got " +
                              std::to_string(list.size()));
      }
      for (int i = 0; i < n; ++i) seeds[i] = ToSeed(list[i], "seed[i]");
    } else if (const std::optional<uint64_t> s = ToSeed(seed, "seed")) {
      // Gymnasium's convention for one int: env i gets seed + i.
      for (int i = 0; i < n; ++i) seeds[i] = *s + static_cast<uint64_t>(i);
    }
    py::array_t<float> obs = recycled_->obs.NextAs<float>();
    float* obs_data = obs.mutable_data();
    std::optional<StepOutputs> out;
    RunEach([&] { out.emplace(n, /*resets=*/true, *recycled_); },
            [&](int i) {
              EnvResult& r = results_[i];
              r = EnvResult{};
              r.reset_seed = slots_[i]->Reset(seeds[i]);
              r.reset = true;
              slots_[i]->WriteObservation(obs_data + static_cast<size_t>(i) * dim_);
              Record(i, StepReport{});
            });
    out->Fill(results_);
    return py::make_tuple(std::move(obs), std::move(out->infos));
  }

  py::tuple Step(py::handle actions_object) {
    const std::unique_lock<std::mutex> busy = Claim();
    const int n = num_envs();
    if (!slots_[0]->was_reset()) throw std::logic_error("VectorEnv.step: call reset() first");
    const py::array_t<float, py::array::c_style> actions =
        AsFloat32Array(actions_object, "actions");
    if (actions.ndim() != 2 || actions.shape(0) != n || actions.shape(1) != 3) {
      throw py::value_error("actions: expected shape (" + std::to_string(n) + ", 3), got " +
                            ShapeText(actions));
    }
    const float* a = actions.data();
    bool any_reset = false;  // an env that ended last step resets in this one
    for (int i = 0; i < n; ++i) {
      if (results_[i].ended) {
        any_reset = true;  // and its action is ignored
      } else if (!supervised_ && !(std::isfinite(a[3 * i]) && std::isfinite(a[3 * i + 1]) &&
                                   std::isfinite(a[3 * i + 2]))) {
        throw py::value_error("actions[" + std::to_string(i) +
                              "]: UavNavEnv::Step: action has a non-finite entry");
      }
    }
    py::array_t<float> obs = recycled_->obs.NextAs<float>();
    float* obs_data = obs.mutable_data();
    std::optional<StepOutputs> out;
    RunEach([&] { out.emplace(n, any_reset, *recycled_); },
            [&](int i) {
              float* o = obs_data + static_cast<size_t>(i) * dim_;
              EnvResult& r = results_[i];
              StepReport report;
              r.reset = r.ended;
              if (r.reset) {
                r.reset_seed = slots_[i]->Reset(std::nullopt);
                slots_[i]->WriteObservation(o);
              } else {
                report = slots_[i]->Step(a + 3 * i, o);
              }
              Record(i, report);
            });
    if (out->Fill(results_)) {  // an env ended
      const InfoNames& names = GetInfoNames();
      SetItem(out->infos.ptr(), names.k_episode, EpisodeInfos(episodes_).release().ptr());
      SetItem(out->infos.ptr(), names.k_episode_mask, out->EndedMask(results_).release().ptr());
    }
    PyObject* tuple = PyTuple_New(5);
    if (!tuple) throw py::error_already_set();
    PyTuple_SET_ITEM(tuple, 0, obs.release().ptr());
    PyTuple_SET_ITEM(tuple, 1, out->rewards.release().ptr());
    PyTuple_SET_ITEM(tuple, 2, out->terminated.release().ptr());
    PyTuple_SET_ITEM(tuple, 3, out->truncated.release().ptr());
    PyTuple_SET_ITEM(tuple, 4, out->infos.release().ptr());
    return py::reinterpret_steal<py::tuple>(tuple);
  }

 private:
  // The envs step with the GIL released: a second Python thread calling reset/step meanwhile
  // is refused rather than allowed to race.
  std::unique_lock<std::mutex> Claim() {
    std::unique_lock<std::mutex> lock(busy_, std::try_to_lock);
    if (!lock.owns_lock()) {
      throw std::runtime_error("VectorEnv: reset/step called from another thread while it runs");
    }
    return lock;
  }

  static int CheckedThreads(int n, int threads) {
    if (threads < 1) throw py::value_error("threads: must be >= 1, got " + std::to_string(threads));
    return std::max(1, std::min(n, threads));
  }

  // Called with the GIL held: runs first() on this thread (with the GIL: it makes the Python
  // outputs) while the other workers already step, then fn(i) for every env on the pool's
  // threads with the GIL released; rethrows the first exception. The envs are cut into one
  // contiguous block per worker; a worker empties its own block from the front, then takes
  // what is left of the others' from their back (a worker the scheduler has not run yet never
  // holds up a step, and this thread's time in first() is made up by the others). So env i
  // stays on one core step after step and its state in that core's cache: sharing out one env
  // at a time from a single counter moved every env between the cores at each step, and two
  // threads were slower than one; taking from the front of another's block too interleaved the
  // two workers there (a few % fewer steps/s). If first() throws (MemoryError), the envs the
  // other workers took have stepped.
  template <typename First, typename Fn>
  void RunEach(First&& first, Fn&& fn) {
    const int n = num_envs();
    const int blocks = pool_.threads();
    Block* block = blocks_.get();
    if (++calls_ == 0) ++calls_;  // 0 is no call's: a new Block's word
    const uint32_t call = calls_;
    auto begin = [&](int b) { return static_cast<uint32_t>(static_cast<int64_t>(n) * b / blocks); };
    std::atomic<bool> failed{false};
    std::optional<py::gil_scoped_release> released;  // this thread's, until the pool is done
    pool_.Run([&](int worker) {
      if (worker == 0) {
        first();
        released.emplace();
      }
      for (int k = 0; k < blocks; ++k) {
        const int b = (worker + k) % blocks;
        for (int i; (i = block[b].Take(call, begin(b), begin(b + 1), /*front=*/k == 0)) >= 0;) {
          try {
            fn(i);
          } catch (...) {
            errors_[i] = std::current_exception();
            failed = true;
          }
        }
      }
    });
    released.reset();
    if (!failed) return;
    for (std::exception_ptr& e : errors_) {
      if (e) {
        const std::exception_ptr first_error = e;
        std::fill(errors_.begin(), errors_.end(), nullptr);
        std::rethrow_exception(first_error);
      }
    }
  }

  // Env i's result after a step (or a reset, with an empty report); no Python calls.
  void Record(int i, const StepReport& report) {
    const hybrid::UavNavEnv& env = slots_[i]->env();
    EnvResult& r = results_[i];
    r.reward = report.reward;
    r.terminated = report.terminated;
    r.truncated = report.truncated;
    r.ended = report.terminated || report.truncated;
    r.supervised = report.supervised;
    r.maneuver = report.supervised ? static_cast<int8_t>(report.maneuver) : -1;
    r.trigger = static_cast<int8_t>(report.trigger);
    r.outcome = static_cast<int8_t>(env.episode_info().outcome);
    r.clearance = env.min_clearance();
    if (r.ended) episodes_[i] = env.episode_info();
  }

  // One worker's block of envs in RunEach: what is left of it in this call, [first, last), and
  // the call's number in one atomic word, so that its worker (from the front) and the others
  // (from the back) take each env once. The first Take of a call, by whichever thread, starts the
  // block over: the calling thread no longer writes every block before a call (the other
  // worker's block sat in the other core's cache, and writing it cost a transfer each way). Every
  // call takes every env, so a block's word is never left from 2^32 calls before. A cache line
  // each.
  class alignas(64) Block {
   public:
    static constexpr uint32_t kMaxEnvs = 0xFFFF;

    // The next env of call `call`'s block [begin, end) from the front (or the back); −1 when the
    // block is empty.
    int Take(uint32_t call, uint32_t begin, uint32_t end, bool front) {
      uint64_t word = word_.load();
      for (;;) {
        uint32_t first = begin, last = end;
        if (static_cast<uint32_t>(word >> 32) == call) {
          first = static_cast<uint32_t>(word >> 16) & kMaxEnvs;
          last = static_cast<uint32_t>(word) & kMaxEnvs;
        }
        if (first >= last) return -1;
        const uint32_t taken = front ? first : last - 1;
        const uint64_t rest = uint64_t{call} << 32 | uint64_t{front ? first + 1 : first} << 16 |
                              (front ? last : last - 1);
        if (word_.compare_exchange_weak(word, rest)) return static_cast<int>(taken);
      }
    }

   private:
    std::atomic<uint64_t> word_{0};  // call << 32 | first << 16 | last
  };

  WorkerPool pool_;
  std::unique_ptr<Block[]> blocks_ = std::make_unique<Block[]>(pool_.threads());
  uint32_t calls_ = 0;  // RunEach calls so far (wraps)
  std::mutex busy_;
  std::vector<std::unique_ptr<EnvSlot>> slots_;
  int dim_ = 0;
  bool supervised_ = false;
  std::unique_ptr<RecycledOutputs> recycled_;  // made with the GIL in the constructor
  std::vector<EnvResult> results_;  // env i's by the thread that ran it, read with the GIL
  std::vector<hybrid::EpisodeInfo> episodes_;  // env i's last ended episode, by its thread
  std::vector<std::exception_ptr> errors_;     // what env i's call threw in this RunEach
};

}  // namespace

void BindVectorEnv(py::module_& m) {
  GetInfoNames();
  py::class_<VectorEnv>(m, "VectorEnv",
                        "n UavNavEnvs stepped on worker threads (use uavnav.VectorEnv).")
      .def(py::init<int, const ScenarioPtr&, const EnvConfig&,
                    const std::optional<SupervisorConfig>&, int>(),
           py::arg("num_envs"), py::arg("scenario"), py::arg("config"),
           py::arg("supervisor") = py::none(), py::arg("threads") = 2)
      .def("reset", &VectorEnv::Reset, py::arg("seed") = py::none(),
           py::arg("options") = py::none())
      .def("step", &VectorEnv::Step, py::arg("actions"))
      .def_property_readonly("num_envs", &VectorEnv::num_envs)
      .def_property_readonly("threads", &VectorEnv::threads)
      .def_property_readonly("observation_dim", &VectorEnv::observation_dim)
      .def(
          "state", [](const VectorEnv& v, int i) { return StateDict(v.slot(i)); }, py::arg("index"))
      .def(
          "episode_info",
          [](const VectorEnv& v, int i) { return EpisodeDict(v.slot(i).env().episode_info()); },
          py::arg("index"));
}

}  // namespace uavnav::python
