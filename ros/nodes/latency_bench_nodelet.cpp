// The nodelet uavnav/LatencyBenchNodelet: uavnav_ros_bench's measuring side (LatencyBench) in the
// navigation nodelet's manager, for the round trip without TCP (scripts/bench_ros --nodelet).
// It writes its figures to ~result_file and leaves the manager running (bench_ros stops it).
#include <nodelet/nodelet.h>

#include <exception>
#include <memory>
#include <pluginlib/class_list_macros.hpp>

#include "latency_bench.h"

namespace uavnav::ros {

/** LatencyBench on the nodelet's single-threaded handles; a bad parameter fails the load. */
class LatencyBenchNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      bench_ = std::make_unique<LatencyBench>(getNodeHandle(), getPrivateNodeHandle(),
                                              /*shut_down_when_done=*/false);
    } catch (const std::exception& e) {
      NODELET_FATAL("%s: %s", getName().c_str(), e.what());
      throw;
    }
  }

  std::unique_ptr<LatencyBench> bench_;
};

}  // namespace uavnav::ros

PLUGINLIB_EXPORT_CLASS(uavnav::ros::LatencyBenchNodelet, nodelet::Nodelet)
