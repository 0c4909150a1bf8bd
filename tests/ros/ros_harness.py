"""A throwaway ROS 1 master and the uavnav nodes for the system tests (tests/ros/ros_system_test.py).

The master (roscore) runs on 127.0.0.1 on a free port with its own ROS_HOME and log folder; every
process started here gets its own process group and is stopped by that id (SIGINT, then SIGKILL),
never by name. Run with Debian's /usr/bin/python3 (rospy).
"""
import math
import os
import shutil
import signal
import socket
import subprocess
import threading
import time
import xmlrpc.client

import rosgraph


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _has_node(master, name):
    try:
        master.lookupNode(name)
        return True
    except Exception:
        return False


def _alive(pid):
    try:
        os.kill(pid, 0)
        return True
    except ProcessLookupError:
        return False


def _stop_pid(pid, timeout=10.0):
    """SIGINT, then SIGKILL, to one process this harness started (through roscore)."""
    if not _alive(pid):
        return
    os.kill(pid, signal.SIGINT)
    deadline = time.monotonic() + timeout
    while _alive(pid) and time.monotonic() < deadline:
        time.sleep(0.1)
    if _alive(pid):
        os.kill(pid, signal.SIGKILL)


def _param_args(params):
    """Private parameters as `_key:=value` arguments (booleans as true/false; None, "" left out)."""
    argv = []
    for key, value in params.items():
        if value is None or value == "":
            continue
        if isinstance(value, bool):
            value = "true" if value else "false"
        argv.append("_%s:=%s" % (key, value))
    return argv


def nodelet_executable():
    """Debian's `nodelet` tool (libnodeletlib-tools puts it in /usr/lib/nodelet, off PATH)."""
    found = shutil.which("nodelet")
    if found:
        return found
    return "/usr/lib/nodelet/nodelet" if os.path.exists("/usr/lib/nodelet/nodelet") else None


class Ros:
    """One master and the processes started on it; close() stops them all."""

    def __init__(self, build, work):
        self.build = build
        self.work = work
        self.bin = os.path.join(build, "ros", "uavnav", "bin")
        self.port = free_port()
        self.env = dict(os.environ)
        self.env.update({
            "ROS_MASTER_URI": "http://127.0.0.1:%d" % self.port,
            "ROS_HOSTNAME": "127.0.0.1",
            "ROS_HOME": os.path.join(work, "ros_home"),
            "ROS_LOG_DIR": os.path.join(work, "ros_log"),
            "ROS_PACKAGE_PATH": os.path.join(build, "ros") + ":/usr/share",
            "ROSCONSOLE_STDOUT_LINE_BUFFERED": "1",
        })
        self.env.pop("ROS_IP", None)
        os.environ.update(self.env)  # for rospy in this process
        self.procs = []
        self.master = None

    def start_master(self):
        self.master = self.spawn(["roscore", "-p", str(self.port)], "roscore")
        master = rosgraph.Master("/uavnav_test", master_uri=self.env["ROS_MASTER_URI"])
        deadline = time.monotonic() + 60
        while not master.is_online():
            if self.master.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError("roscore did not come up (see %s/roscore.log)" % self.work)
            time.sleep(0.2)
        # roscore starts rosmaster and rosout in process groups of their own: their pids, so
        # that close() can stop them should roscore not.
        self.master_children = [master.getPid()]
        try:
            wait_for(lambda: _has_node(master, "/rosout"), 30, "rosout")
            rosout = xmlrpc.client.ServerProxy(master.lookupNode("/rosout"))
            self.master_children.append(rosout.getPid("/uavnav_test")[2])
        except AssertionError:
            pass
        return master

    def spawn(self, argv, log_name):
        log = open(os.path.join(self.work, log_name + ".log"), "ab")
        proc = subprocess.Popen(argv, env=self.env, stdout=log, stderr=subprocess.STDOUT,
                                stdin=subprocess.DEVNULL, start_new_session=True)
        proc.log_name = log_name
        self.procs.append(proc)
        return proc

    def node(self, executable, name, params, log_name=None, prefix=()):
        """A node of the package as `name` with private parameters `params`; `prefix` goes before
        the command (e.g. chrt)."""
        argv = list(prefix) + [os.path.join(self.bin, executable), "__name:=" + name] + _param_args(params)
        return self.spawn(argv, log_name or name)

    def manager(self, name, log_name=None, prefix=()):
        """A nodelet manager named `name` (its nodelets' topics and parameters are their own)."""
        return self.spawn(list(prefix) + [nodelet_executable(), "manager", "__name:=" + name], log_name or name)

    def nodelet(self, plugin, name, manager, params, log_name=None):
        """`nodelet load plugin manager` as node `name`: the nodelet's private parameters are
        `params` (as for node()); the process keeps it loaded, stopping it unloads the nodelet."""
        argv = [nodelet_executable(), "load", plugin, manager, "__name:=" + name]
        argv += _param_args(params)
        return self.spawn(argv, log_name or name)

    def stop(self, proc, sig=signal.SIGINT, timeout=10.0):
        if proc.poll() is None:
            try:
                os.killpg(proc.pid, sig)
            except ProcessLookupError:
                pass
            try:
                proc.wait(timeout)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
        if proc in self.procs:
            self.procs.remove(proc)

    def close(self):
        for proc in reversed(list(self.procs)):
            if proc is not self.master:
                self.stop(proc)
        if self.master is not None:
            self.stop(self.master)
            for pid in getattr(self, "master_children", []):
                _stop_pid(pid)

    def log_text(self, log_name):
        with open(os.path.join(self.work, log_name + ".log"), errors="replace") as f:
            return f.read()


class Monitor:
    """Records, with the monotonic wall time of receipt, what the nodes publish."""

    def __init__(self):
        import rospy
        from diagnostic_msgs.msg import DiagnosticArray
        from geometry_msgs.msg import TwistStamped
        from nav_msgs.msg import Odometry
        from std_msgs.msg import String
        from visualization_msgs.msg import MarkerArray
        self.lock = threading.Lock()
        self.odometry, self.obstacles, self.commands, self.status, self.results = [], [], [], [], []
        rospy.init_node("uavnav_test_monitor", anonymous=True, disable_signals=True)
        hints = dict(tcp_nodelay=True, queue_size=1000)
        self.subs = [
            rospy.Subscriber("/odom", Odometry, self._add(self.odometry), **hints),
            rospy.Subscriber("/obstacles", MarkerArray, self._add(self.obstacles), **hints),
            rospy.Subscriber("/cmd_vel", TwistStamped, self._add(self.commands), **hints),
            rospy.Subscriber("/status", DiagnosticArray, self._add(self.status), **hints),
            rospy.Subscriber("/sim_result", String, self._add(self.results), **hints),
        ]

    def _add(self, store):
        def callback(message):
            with self.lock:
                store.append((time.monotonic(), message))
        return callback

    def snapshot(self, store):
        with self.lock:
            return list(store)


def status_value(message, key):
    for kv in message.status[0].values:
        if kv.key == key:
            return kv.value
    return ""


def speed(odometry):
    v = odometry.twist.twist.linear
    return math.sqrt(v.x * v.x + v.y * v.y + v.z * v.z)


def wait_for(condition, timeout, what, poll=0.02):
    deadline = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > deadline:
            raise AssertionError("timed out after %.0f s waiting for %s" % (timeout, what))
        time.sleep(poll)
