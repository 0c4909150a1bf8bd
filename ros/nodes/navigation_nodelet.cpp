// The nodelet uavnav/NavigationNodelet: uavnav_node's body (NavigationNode) in a nodelet manager,
// where nodelets of the same manager exchange messages as shared pointers, without serialisation
// or TCP. The same parameters (on the nodelet's private handle), topics, watchdog and refusals.
#include <nodelet/nodelet.h>

#include <exception>
#include <memory>
#include <pluginlib/class_list_macros.hpp>

#include "navigation_node.h"

namespace uavnav::ros {

/**
 * NavigationNode on the nodelet's single-threaded handles (its callbacks run one at a time, on
 * the manager's worker threads). A bad parameter is logged and fails the load (`nodelet load`
 * exits with an error; the manager keeps running).
 */
class NavigationNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      node_ = std::make_unique<NavigationNode>(getNodeHandle(), getPrivateNodeHandle(), getName());
    } catch (const std::exception& e) {
      NODELET_FATAL("%s: %s", getName().c_str(), e.what());
      throw;
    }
  }

  std::unique_ptr<NavigationNode> node_;
};

}  // namespace uavnav::ros

PLUGINLIB_EXPORT_CLASS(uavnav::ros::NavigationNodelet, nodelet::Nodelet)
