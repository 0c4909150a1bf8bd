#!/usr/bin/python3
"""The ROS 1 interface against a real master started here (docs/ros.md, DESIGN §13).

Cases (one per ctest test, label ros):
  closed_loop   missions of missions_test flown through uavnav_sim_node and uavnav_node in
                lockstep on simulated time, per-episode outcomes compared with `uavnav eval` of the
                same seeds (>= 19 of 20 the same, no collision)
  odometry_gap  real time: the odometry silent for 1 s mid-flight -> a stop within 0.2 s of the
                last message, flying again after it, success without collision
  obstacle_gap  the same with the obstacle topic silent
  restart       the navigation node killed mid-flight: the vehicle holds; restarted, it flies on
  malformed     NaN, unknown frames, bad markers, goals inside an obstacle or outside the map:
                each refused with its reason, nothing published from it, the flight unharmed
  launch_bag    the launch file headless (real time) with a rosbag of the flight, converted into a
                recording that `uavnav view` opens
  nodelet       uavnav/NavigationNodelet in a nodelet manager: a load without ~checkpoint or
                ~controller refused with the node's message, then missions in lockstep as in
                closed_loop, each the same outcome as in-process, within 1 cm at the end
Exit code 77 (skipped) when ROS, rospy or the nodes are missing.
"""
import argparse
import json
import math
import os
import shutil
import signal
import sys
import time

SKIP = 77
FLYING = ("policy", "emergency_maneuver")


def parse():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("case", choices=["closed_loop", "odometry_gap", "obstacle_gap", "restart", "malformed",
                                    "launch_bag", "nodelet"])
    p.add_argument("--build", required=True)
    p.add_argument("--source", required=True)
    p.add_argument("--work", required=True)
    p.add_argument("--missions", type=int, default=20)
    p.add_argument("--seed", type=int, default=1000000, help="first (or only) episode seed")
    return p.parse_args()


class Case:
    def __init__(self, args, ros):
        self.args = args
        self.ros = ros
        src = args.source
        self.missions = os.path.join(src, "configs/scenarios/missions_test.yaml")
        self.checkpoint = os.path.join(src, "models/navigator_sac.ckpt")
        self.env_config = os.path.join(src, "configs/env/navigator.yaml")
        self.cli = os.path.join(args.build, "apps/uavnav")

    def nav(self, scenario, seed, **extra):
        params = dict(scenario=scenario, scenario_seed=seed, checkpoint=self.checkpoint,
                      env_config=self.env_config, supervisor=True, seed=seed, plan_reference=False,
                      marker_rate=0)
        log = extra.pop("log", "uavnav_node")
        params.update(extra)
        return self.ros.node("uavnav_node", "uavnav_node", params, log)

    def sim(self, scenario, seed, result, **extra):
        params = dict(scenario=scenario, seed=seed, checkpoint=self.checkpoint, env_config=self.env_config,
                      exit_on_end=True, result_file=result)
        params.update(extra)
        return self.ros.node("uavnav_sim_node", "uavnav_sim", params, "uavnav_sim")

    def result(self, path):
        with open(path) as f:
            return json.load(f)


def in_process(case, seeds):
    """The same episodes flown by `uavnav eval` (the in-process flight stack): outcome and time."""
    record = os.path.join(case.args.work, "in_process.json")
    cmd = [case.cli, "eval", "--checkpoint", case.checkpoint, "--scenario", case.missions,
           "--env", case.env_config, "--supervisor", "on", "--episodes", str(len(seeds)),
           "--seed", str(seeds[0]), "--no-reference", "--quiet", "--record", record,
           "--record-episodes", str(len(seeds))]
    import subprocess
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    with open(record) as f:
        episodes = json.load(f)["episodes"]
    return {e["seed"]: {"outcome": e["outcome"], "time_s": e["t"][-1] / 1000.0,
                        "final": [x / 1000.0 for x in e["p"][-3:]]} for e in episodes}


def lockstep_missions(case, seeds, start_nav):
    """The missions `seeds` flown in lockstep on simulated time: uavnav_sim_node against the
    navigation started by start_nav(seed) (a process to stop afterwards), one at a time; a row per
    mission against `uavnav eval` of the same seeds."""
    t0 = time.monotonic()
    reference = in_process(case, seeds)
    reference_s = time.monotonic() - t0
    rows = []
    for seed in seeds:
        result_file = os.path.join(case.args.work, "result_%d.json" % seed)
        start = time.monotonic()
        nav = start_nav(seed)
        sim = case.sim(case.missions, seed, result_file, lockstep=True)
        try:
            sim.wait(timeout=300)
        finally:
            case.ros.stop(sim)
            case.ros.stop(nav)
        got = case.result(result_file)
        ref = reference[seed]
        final_gap = math.dist(got["final_position"], ref["final"])
        rows.append(dict(seed=seed, in_process=ref["outcome"], ros=got["outcome"],
                         in_process_time_s=ref["time_s"], ros_time_s=got["time_s"],
                         final_position_gap_m=final_gap, wall_s=time.monotonic() - start))
    print("seed     in-process  ROS         time in-process / ROS (s)  final gap (m)  wall (s)")
    for r in rows:
        print("%d  %-10s  %-10s  %7.1f / %7.1f             %.3g          %.1f" % (
            r["seed"], r["in_process"], r["ros"], r["in_process_time_s"], r["ros_time_s"],
            r["final_position_gap_m"], r["wall_s"]))
    print("in-process reference %.1f s" % reference_s)
    return rows


def closed_loop(case):
    seeds = list(range(case.args.seed, case.args.seed + case.args.missions))
    case.ros.master_handle.setParam("/use_sim_time", True)
    rows = lockstep_missions(case, seeds, lambda seed: case.nav(case.missions, seed, synchronous=True,
                                                                log="nav_%d" % seed))
    same = sum(r["in_process"] == r["ros"] for r in rows)
    collisions = sum(r["ros"] == "collision" for r in rows)
    print("same outcome: %d of %d; collisions through ROS: %d" % (same, len(rows), collisions))
    with open(os.path.join(case.args.work, "closed_loop.json"), "w") as f:
        json.dump(dict(rows=rows, same=same, collisions=collisions), f, indent=2)
    assert same >= math.ceil(0.95 * len(rows)), "only %d of %d outcomes as in-process" % (same, len(rows))
    assert collisions == 0, "%d collisions through ROS" % collisions


def nodelet(case):
    """uavnav/NavigationNodelet in a nodelet manager: a load with bad parameters refused with the
    node's message (the manager unharmed), then missions in lockstep against uavnav_sim_node,
    each loaded and unloaded in the same manager, flown as `uavnav eval` flies them."""
    from ros_harness import wait_for
    case.ros.master_handle.setParam("/use_sim_time", True)
    manager = case.ros.manager("uavnav_manager")
    wait_for(lambda: any(name == "/uavnav_manager/load_nodelet"
                         for name, _ in case.ros.master_handle.getSystemState()[2]), 60, "the manager")
    # Neither ~checkpoint nor ~controller: the node's refusal, and `nodelet load` fails.
    bad = case.ros.nodelet("uavnav/NavigationNodelet", "uavnav_bad", "uavnav_manager",
                           dict(scenario=case.missions, scenario_seed=case.args.seed, env_config=case.env_config),
                           "nodelet_bad")
    code = bad.wait(timeout=60)
    case.ros.stop(bad)
    refusal = "rosparam: ~checkpoint: give exactly one of ~checkpoint (a policy) and ~controller (a baseline)"
    print("bad parameters: `nodelet load` exit code %d; the manager's log has the refusal: %s" % (
        code, refusal in case.ros.log_text("uavnav_manager")))
    assert code != 0, "nodelet load succeeded without ~checkpoint or ~controller"
    assert refusal in case.ros.log_text("uavnav_manager"), "the refusal is not in the manager's log"
    assert manager.poll() is None, "the manager died on a failed load"

    def start(seed):
        params = dict(scenario=case.missions, scenario_seed=seed, checkpoint=case.checkpoint,
                      env_config=case.env_config, supervisor=True, seed=seed, plan_reference=False,
                      marker_rate=0, synchronous=True)
        loader = case.ros.nodelet("uavnav/NavigationNodelet", "uavnav_node", "uavnav_manager", params,
                                  "nodelet_%d" % seed)
        # Loaded: the manager (not a node of its own) publishes cmd_vel.
        wait_for(lambda: ["/cmd_vel", ["/uavnav_manager"]] in case.ros.master_handle.getSystemState()[0]
                 or loader.poll() is not None, 120, "the nodelet to load")
        assert loader.poll() is None, "nodelet load failed (see nodelet_%d.log)" % seed
        return loader

    seeds = list(range(case.args.seed, case.args.seed + case.args.missions))
    rows = lockstep_missions(case, seeds, start)
    assert manager.poll() is None, "the manager died"
    for r in rows:
        assert r["ros"] == r["in_process"], "seed %d: %s through the nodelet, %s in-process" % (
            r["seed"], r["ros"], r["in_process"])
        assert r["ros"] != "collision", "seed %d: collision" % r["seed"]
        assert r["final_position_gap_m"] < 0.01, "seed %d: final position %.3f m from in-process" % (
            r["seed"], r["final_position_gap_m"])
    assert any(r["ros"] == "success" for r in rows), "no mission reached its goal"


def fly_with_gap(case, topic):
    """Real time: one topic silent for 1 s from 4 s of simulated time."""
    from ros_harness import Monitor, status_value, wait_for
    monitor = Monitor()
    result_file = os.path.join(case.args.work, "result.json")
    key = "fault/%s_silence" % topic
    nav = case.nav(case.missions, case.args.seed)
    sim = case.sim(case.missions, case.args.seed, result_file, **{key + "_at": 4.0, key + "_for": 1.0})
    sim.wait(timeout=300)
    case.ros.stop(nav)
    result = case.result(result_file)
    store = monitor.odometry if topic == "odometry" else monitor.obstacles
    times = [t for t, _ in monitor.snapshot(store)]
    gaps = [(b - a, a, b) for a, b in zip(times, times[1:])]
    gap, last, resumed = max(gaps)
    assert 0.8 < gap < 1.6, "expected a 1 s gap in %s, the largest is %.2f s" % (topic, gap)
    status = monitor.snapshot(monitor.status)
    commands = {(m.header.stamp.secs, m.header.stamp.nsecs): (t, m) for t, m in monitor.snapshot(monitor.commands)}
    holds = [(t, m) for t, m in status if t > last and status_value(m, "mode") == "holding"]
    assert holds, "no hold after the %s stopped" % topic
    t_hold, hold = holds[0]
    stop = commands[(hold.header.stamp.secs, hold.header.stamp.nsecs)][1].twist.linear
    assert (stop.x, stop.y, stop.z) == (0.0, 0.0, 0.0), "the hold command is not a stop"
    if topic == "odometry":
        # Flying during the silence: a flying status after the hold that was decided on odometry
        # from before the silence ended (a status carries the stamp of the odometry it decided
        # on). Not judged by receipt times alone: the first status decided on the resumed
        # odometry can reach the monitor a fraction of a millisecond before that odometry does,
        # on another subscriber's thread.
        resumed_stamp = {t: m.header.stamp.to_sec() for t, m in monitor.snapshot(store)}[resumed]
        flying_during = [t for t, m in status if t > t_hold and m.header.stamp.to_sec() < resumed_stamp
                         and status_value(m, "mode") in FLYING]
    else:
        flying_during = [t for t, m in status
                         if t_hold < t < resumed and status_value(m, "mode") in FLYING]
    flying_after = [t for t, m in status if t > resumed and status_value(m, "mode") in FLYING]
    print("%s: gap of %.2f s after the last message; stop command %.0f ms after the last message (%s); "
          "flying again %.0f ms after it resumed; outcome %s, min clearance %.2f m" % (
              topic, gap, 1000 * (t_hold - last), status_value(hold, "reason"),
              1000 * (flying_after[0] - resumed) if flying_after else float("nan"),
              result["outcome"], result["min_clearance_m"] or float("inf")))
    assert t_hold - last <= 0.2, "the stop came %.3f s after the last message" % (t_hold - last)
    assert not flying_during, "flew while the %s was silent" % topic
    assert flying_after, "did not fly again after the %s returned" % topic
    assert result["outcome"] == "success", result


def restart(case):
    from ros_harness import Monitor, speed, status_value, wait_for
    monitor = Monitor()
    result_file = os.path.join(case.args.work, "result.json")
    nav = case.nav(case.missions, case.args.seed, log="nav_first")
    sim = case.sim(case.missions, case.args.seed, result_file)
    wait_for(lambda: any(status_value(m, "mode") in FLYING for _, m in monitor.snapshot(monitor.status)), 120,
             "the first flying command")
    time.sleep(4.0)
    moving = speed(monitor.snapshot(monitor.odometry)[-1][1])
    case.ros.stop(nav, signal.SIGKILL)
    killed = time.monotonic()
    time.sleep(2.0)
    held = [speed(m) for t, m in monitor.snapshot(monitor.odometry) if t > killed + 1.2]
    nav = case.nav(case.missions, case.args.seed, log="nav_second")
    restarted = time.monotonic()
    sim.wait(timeout=300)
    case.ros.stop(nav)
    result = case.result(result_file)
    flying_again = [t for t, m in monitor.snapshot(monitor.status) if t > restarted and status_value(m, "mode") in FLYING]
    print("speed %.2f m/s when killed; %.3f m/s max from 1.2 s to 2 s after; flying %.2f s after the restart; "
          "outcome %s, min clearance %.2f m" % (moving, max(held), flying_again[0] - restarted if flying_again else
                                                   float("nan"), result["outcome"], result["min_clearance_m"]))
    assert moving > 0.3, "was not flying when killed"
    assert max(held) < 0.05, "did not hold while the navigation node was down"
    assert flying_again, "the restarted node did not fly"
    assert result["outcome"] == "success", result


def malformed(case):
    import rospy
    from geometry_msgs.msg import PoseStamped
    from nav_msgs.msg import Odometry
    from visualization_msgs.msg import Marker, MarkerArray
    from ros_harness import Monitor, status_value, wait_for
    monitor = Monitor()
    result_file = os.path.join(case.args.work, "result.json")
    odom = rospy.Publisher("/odom", Odometry, queue_size=10)
    obstacles = rospy.Publisher("/obstacles", MarkerArray, queue_size=10)
    goal = rospy.Publisher("/goal", PoseStamped, queue_size=10)
    # A static obstacle of the layout flown (uavnav scene --export), for a goal inside it.
    import subprocess
    import yaml
    layout = os.path.join(case.args.work, "layout.yaml")
    subprocess.run([case.cli, "scene", "--scenario", case.missions, "--seed", str(case.args.seed), "--export", layout],
                   check=True, stdout=subprocess.DEVNULL)
    with open(layout) as f:
        block = yaml.safe_load(f)["static_obstacles"][0]
    nav = case.nav(case.missions, case.args.seed)
    sim = case.sim(case.missions, case.args.seed, result_file)
    wait_for(lambda: any(status_value(m, "mode") in FLYING for _, m in monitor.snapshot(monitor.status)), 120,
             "the first flying command")
    wait_for(lambda: odom.get_num_connections() > 0 and obstacles.get_num_connections() > 0 and
             goal.get_num_connections() > 0, 10, "connections")
    sent = []

    def odometry(x, frame="map", child="base_link"):
        m = Odometry()
        m.header.stamp = rospy.Time.from_sec(time.time())
        m.header.frame_id = frame
        m.child_frame_id = child
        m.pose.pose.position.x, m.pose.pose.position.y, m.pose.pose.position.z = x, 10.0, 5.0
        m.pose.pose.orientation.w = 1.0
        sent.append(m.header.stamp)
        return m

    def markers(kind, scale):
        m = Marker()
        m.header.stamp = rospy.Time.from_sec(time.time())
        m.header.frame_id = "map"
        m.ns, m.id, m.type = "test", 1, kind
        m.scale.x = m.scale.y = m.scale.z = scale
        m.pose.orientation.w = 1.0
        return MarkerArray(markers=[m])

    def pose(x, y, z, frame="map"):
        m = PoseStamped()
        m.header.frame_id = frame
        m.pose.position.x, m.pose.position.y, m.pose.position.z = x, y, z
        m.pose.orientation.w = 1.0
        return m

    bad = [
        (odom, odometry(float("nan")), "odometry has a NaN or Inf entry"),
        (odom, odometry(12.0, frame="odom"), "odometry frame 'odom' is not the map frame 'map'"),
        (odom, odometry(12.0, child="camera"), "odometry child frame 'camera' is neither"),
        (obstacles, markers(Marker.ARROW, 1.0), "obstacles: markers[0]: type 0 is not SPHERE"),
        (obstacles, markers(Marker.SPHERE, float("inf")), "obstacles: markers[0]: has a NaN or Inf entry"),
        (goal, pose(*block["position"]), "is inside static obstacle '%s'" % block["name"]),
        (goal, pose(1000.0, 10.0, 5.0), "goal (1000, 10, 5) is outside the map's flight volume"),
        (goal, pose(50.0, 50.0, float("nan")), "goal has a NaN or Inf entry"),
        (goal, pose(50.0, 50.0, 10.0, frame="world"), "goal frame 'world' is not the map frame 'map'"),
    ]
    for k, (publisher, message, reason) in enumerate(bad, start=1):
        publisher.publish(message)
        wait_for(lambda: any(status_value(m, "refused") == str(k) for _, m in monitor.snapshot(monitor.status)), 5,
                 "refusal %d (%s)" % (k, reason))
        last = [m for _, m in monitor.snapshot(monitor.status) if status_value(m, "refused") == str(k)][0]
        print("refused %d: %s" % (k, status_value(last, "last_refusal")))
        assert reason in status_value(last, "last_refusal"), status_value(last, "last_refusal")
        assert nav.poll() is None, "the navigation node died"
        time.sleep(0.3)
    sim.wait(timeout=300)
    alive = nav.poll() is None
    case.ros.stop(nav)
    result = case.result(result_file)
    stamps = {m.header.stamp for _, m in monitor.snapshot(monitor.commands)}
    missions = {status_value(m, "mission") for _, m in monitor.snapshot(monitor.status)}
    print("outcome %s; missions seen in status %s; node alive at the end: %s" % (result["outcome"], sorted(missions), alive))
    assert not stamps & set(sent), "a command was published from a refused odometry"
    assert missions <= {"0", "1"}, "a refused goal started a mission"
    assert alive
    assert result["outcome"] == "success", result


def launch_bag(case):
    import subprocess
    seed = case.args.seed
    work = case.args.work
    bag = os.path.join(work, "flight.bag")
    result_file = os.path.join(work, "result.json")
    recorder = case.ros.spawn(["rosbag", "record", "-O", bag, "/odom", "/obstacles", "/status", "/goal",
                               "/sim_result", "/cmd_vel", "/reference_path", "/tf"], "rosbag")
    from ros_harness import wait_for
    wait_for(lambda: "/odom" in str(case.ros.master_handle.getSystemState()[1]), 30, "rosbag to subscribe")
    launch = case.ros.spawn(["roslaunch", "--wait", "uavnav", "uavnav_sim.launch", "rviz:=false", "lockstep:=false",
                             "exit_on_end:=true", "seed:=%d" % seed, "result_file:=" + result_file], "roslaunch")
    launch.wait(timeout=300)
    time.sleep(1.0)
    case.ros.stop(recorder)
    wait_for(lambda: os.path.exists(bag), 20, "the bag to close")
    result = case.result(result_file)
    recording = os.path.join(work, "flight_recording.json")
    convert = [os.path.join(case.ros.bin, "uavnav_bag_to_recording"), bag, "--scenario", case.missions,
               "--scenario-seed", str(seed), "--env", case.env_config, "--checkpoint", case.checkpoint,
               "--seed", str(seed), "--out", recording]
    subprocess.run(convert, check=True)
    with open(recording) as f:
        rec = json.load(f)
    episode = rec["episodes"][0]
    print("launch file flight: %s in %.1f s; bag -> recording: %d steps, outcome %s, %d moving obstacles" % (
        result["outcome"], result["time_s"], episode["steps"], episode["outcome"], len(episode["moving_obstacles"])))
    assert rec["format"] == "uavnav-recording"
    assert episode["outcome"] == result["outcome"]
    assert abs(episode["steps"] - result["physics_steps"]) <= 2, (episode["steps"], result["physics_steps"])
    assert "reference path" in case.ros.log_text("roslaunch"), "no reference path was published"
    bundle = os.path.join(case.args.build, "viewer", "uavnav_viewer.js")
    if os.path.exists(bundle):
        html = os.path.join(work, "flight.html")
        subprocess.run([case.cli, "view", recording, "--out", html], check=True)
        print("uavnav view wrote %s (%d kB)" % (html, os.path.getsize(html) // 1024))
    else:
        print("viewer bundle not built: `uavnav view` not run (scripts/setup builds it)")


def main():
    args = parse()
    if not shutil.which("roscore") or not os.path.exists(os.path.join(args.build, "ros/uavnav/bin/uavnav_node")):
        print("ROS 1 or the uavnav nodes are missing: skipped")
        return SKIP
    try:
        import rospy  # noqa: F401
    except ImportError:
        print("rospy is missing: skipped")
        return SKIP
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from ros_harness import Ros, nodelet_executable
    if args.case == "nodelet" and not (
            nodelet_executable() and os.path.exists(os.path.join(args.build, "ros/uavnav/lib/libuavnav_nodelets.so"))):
        print("the nodelet tool or the uavnav nodelets are missing: skipped")
        return SKIP
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    ros = Ros(args.build, args.work)
    case = Case(args, ros)
    start = time.monotonic()
    try:
        ros.master_handle = ros.start_master()
        globals()[args.case](case) if args.case not in ("odometry_gap", "obstacle_gap") else \
            fly_with_gap(case, "odometry" if args.case == "odometry_gap" else "obstacle")
    finally:
        ros.close()
        print("%s: %.1f s wall" % (args.case, time.monotonic() - start))
    return 0


if __name__ == "__main__":
    sys.exit(main())
