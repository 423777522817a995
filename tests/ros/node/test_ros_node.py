#!/usr/bin/env python3
"""psoloc_ros_node against a real ROS master, as a ROS user runs it in AMCL's place.

roscore (free port), psoloc-server and two nodes (odometry from TF, and from /odom) play
a bag that ros/scripts/log2bag made from a `psoloc simulate` log. Checked:
  - every scan is answered, with the statuses and poses of offline `psoloc localize`
    on the same log with the same seed and config (poses equal to float32 rounding of
    the LaserScan fields), so also its accuracy against the truth;
  - amcl_pose only for verified scans; map->odom composed with odom->base at that scan
    is the verified pose, and every map->odom comes from a verified pose (held between);
  - a malformed LaserScan is logged and skipped; initialpose goes to the server as a pose
    hint (a wrong frame or a zero covariance refused, naming why); global_localization
    makes the same session search the whole map again;
  - a psoloc-server restart: the nodes open a new session on their own.
Prints the bridge's latency (scan message in -> amcl_pose out, p50/p99) on loopback.
Exits 77 (SKIP) when ROS 1 or the node is missing.
"""

import csv
import math
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
import xmlrpc.client

SKIP = 77
HERE = os.path.dirname(os.path.abspath(__file__))


def skip(why):
    print("SKIP: " + why)
    sys.exit(SKIP)


BUILD = os.environ.get("PSOLOC_BINARY_DIR") or (sys.argv[1] if len(sys.argv) > 1 else "")
SOURCE = sys.argv[2] if len(sys.argv) > 2 else os.path.join(HERE, "..", "..", "..")
if not BUILD:
    sys.exit("pass the build directory (or set PSOLOC_BINARY_DIR)")
NODE = os.path.join(BUILD, "bin", "psoloc_ros_node")
if not os.path.exists(NODE):
    skip("psoloc_ros_node is not built (PSOLOC_ROS=OFF or ROS 1 missing at configure time; "
         "scripts/install-deps.sh installs ROS 1)")
for tool in ("roscore", "rosbag", "rosparam"):
    if subprocess.run(["which", tool], stdout=subprocess.DEVNULL).returncode != 0:
        skip("'%s' is missing (Debian's ros-core; scripts/install-deps.sh installs it)" % tool)

sys.path.insert(0, os.path.join(SOURCE, "tests", "server", "http"))
import operator_process as op  # noqa: E402


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


WORK = tempfile.mkdtemp(prefix="psoloc-ros-test-")
MASTER_PORT = free_port()
os.environ.update({
    "ROS_MASTER_URI": "http://127.0.0.1:%d" % MASTER_PORT, "ROS_HOSTNAME": "127.0.0.1",
    "ROS_HOME": WORK, "ROS_LOG_DIR": os.path.join(WORK, "log")})
try:
    import rosgraph  # noqa: E402
    import rospy  # noqa: E402
    from diagnostic_msgs.msg import DiagnosticStatus  # noqa: E402
    from geometry_msgs.msg import (PoseArray, PoseStamped, PoseWithCovarianceStamped,  # noqa
                                   TransformStamped)
    from nav_msgs.msg import Odometry  # noqa: E402
    from sensor_msgs.msg import LaserScan  # noqa: E402
    from std_srvs.srv import Empty, SetBool  # noqa: E402
    from tf2_msgs.msg import TFMessage  # noqa: E402
except ImportError as error:
    skip("ROS 1 Python packages missing (%s); scripts/install-deps.sh installs them" % error)

SEED = 11        # the localizer's seed, for the nodes and offline
SIM_SEED = 4     # the simulated log's
# rosbag play -r: 2.5 simulated scans per second. The server computes one in ~2 ms, but
# on a loaded 2-core machine ROS can deliver scans in bursts, and a scan arriving while
# the previous one computes is coalesced by the server (by design), which makes the
# comparison with offline void; 400 ms between scans leaves room for that.
RATE = 2.5
# The bundled room by default; a world with look-alikes (psoloc simulate --world) also
# gives UNVERIFIED and LOST estimates, where the node must publish no pose.
WORLD = os.environ.get("PSOLOC_ROS_TEST_WORLD", "")
# Scans between the path's poses in the bundled room: more for a latency measurement.
STEPS_BETWEEN = os.environ.get("PSOLOC_ROS_TEST_STEPS_BETWEEN", "9")


# --- SE(2) -------------------------------------------------------------------------------
def yaw(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def compose(a, b):
    c, s = math.cos(a[2]), math.sin(a[2])
    return (a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1], a[2] + b[2])


def inverse(a):
    c, s = math.cos(a[2]), math.sin(a[2])
    return (-c * a[0] - s * a[1], s * a[0] - c * a[1], -a[2])


def angle_diff(a, b):
    return abs(math.atan2(math.sin(a - b), math.cos(a - b)))


def pose_diff(a, b):
    return math.hypot(a[0] - b[0], a[1] - b[1]), angle_diff(a[2], b[2])


def key(stamp_s):
    return round(stamp_s, 6)


def percentile(values, q):
    values = sorted(values)
    return values[min(len(values) - 1, int(math.ceil(q * len(values))) - 1)]


# --- processes ---------------------------------------------------------------------------
class Processes:
    def __init__(self):
        self.items = []
        self.servers = []  # op.Server objects, stopped last

    def start(self, name, command):
        log = open(os.path.join(WORK, name + ".log"), "w")
        process = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT,
                                   start_new_session=True)
        self.items.append((name, process, log))
        return process

    def stop(self, process):
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGINT)
            try:
                process.wait(timeout=15)
            except subprocess.TimeoutExpired:
                os.killpg(process.pid, signal.SIGKILL)
                process.wait()

    def stop_all(self):
        for _, process, log in reversed(self.items):
            self.stop(process)
            log.close()
        for server in self.servers:
            server.stop()  # idempotent


def text(name):
    return open(os.path.join(WORK, name + ".log")).read()


def run(*command, timeout=120):
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          timeout=timeout)
    if done.returncode != 0:
        raise AssertionError(" ".join(command) + " failed:\n" + done.stdout)
    return done.stdout


# --- recorder ----------------------------------------------------------------------------
class Recorder:
    """Everything the nodes publish, with the wall time each message arrived."""

    def __init__(self, namespaces):
        self.lock = threading.Lock()
        self.scan_in = {}  # stamp -> wall time the last laser message of it arrived
        self.poses = {ns: [] for ns in namespaces}     # (wall, stamp, pose, msg)
        self.status = {ns: [] for ns in namespaces}    # (wall, DiagnosticStatus)
        self.clouds = {ns: 0 for ns in namespaces}
        self.map_odom = []                             # (wall, stamp, pose)
        for k in range(3):
            rospy.Subscriber("/scan_%d" % k, LaserScan, self.on_scan, queue_size=100)
        for ns in namespaces:
            rospy.Subscriber(ns + "/amcl_pose", PoseWithCovarianceStamped,
                             lambda m, ns=ns: self.on_pose(ns, m), queue_size=100)
            rospy.Subscriber(ns + "/psoloc/status", DiagnosticStatus,
                             lambda m, ns=ns: self.on_status(ns, m), queue_size=100)
            rospy.Subscriber(ns + "/particlecloud", PoseArray,
                             lambda m, ns=ns: self.on_cloud(ns, m), queue_size=100)
        rospy.Subscriber("/tf", TFMessage, self.on_tf, queue_size=1000)
        self.truth = 0
        rospy.Subscriber("/psoloc/truth", PoseStamped, self.on_truth, queue_size=100)

    def on_truth(self, m):
        with self.lock:
            self.truth += 1

    def on_scan(self, m):
        with self.lock:
            self.scan_in[key(m.header.stamp.to_sec())] = time.monotonic()

    def on_pose(self, ns, m):
        p = m.pose.pose
        with self.lock:
            self.poses[ns].append((time.monotonic(), key(m.header.stamp.to_sec()),
                                   (p.position.x, p.position.y, yaw(p.orientation)), m))

    def on_status(self, ns, m):
        with self.lock:
            self.status[ns].append((time.monotonic(), m))

    def on_cloud(self, ns, m):
        with self.lock:
            self.clouds[ns] += 1

    def on_tf(self, m):
        with self.lock:
            for t in m.transforms:
                if t.header.frame_id == "map" and t.child_frame_id == "odom":
                    r = t.transform
                    self.map_odom.append((time.monotonic(), t.header.stamp.to_sec(),
                                          (r.translation.x, r.translation.y, yaw(r.rotation))))

    def last_status(self, ns):
        with self.lock:
            return self.status[ns][-1][1] if self.status[ns] else None

    def estimates(self, ns):
        """stamp -> values of the last status message about that scan's estimate."""
        out = {}
        with self.lock:
            for _, m in self.status[ns]:
                values = {kv.key: kv.value for kv in m.values}
                if "sequence" in values:
                    out[key(float(values["stamp"]))] = values
        return out


def values(status):
    return {kv.key: kv.value for kv in status.values} if status else {}


def wait_for(condition, what, timeout_s=30.0):
    return op.wait_for(condition, what, timeout_s)


def main():
    procs = Processes()
    try:
        check(procs)
    finally:
        procs.stop_all()


def check(procs):
    psoloc = os.path.join(BUILD, "bin", "psoloc")
    python = sys.executable
    log, room, truth = (os.path.join(WORK, n) for n in ("sim.clf", "room.yaml", "truth.tum"))
    world = ["--world", WORLD, "--steps-between", "0"] if WORLD else ["--steps-between", STEPS_BETWEEN]
    run(psoloc, "simulate", "--out", log, "--map-out", room, "--truth-out", truth, "--seed",
        str(SIM_SEED), "--lasers", "pepper", "--pcl", "2", *world)
    offline_csv = os.path.join(WORK, "offline.csv")
    summary = run(psoloc, "localize", "--map", room, "--log", log, "--seed", str(SEED),
                  "--report", offline_csv)
    offline = list(csv.DictReader(open(offline_csv)))
    bag = os.path.join(WORK, "sim.bag")
    print(run(python, os.path.join(SOURCE, "ros", "scripts", "log2bag"), log, bag,
              "--time-offset", "1").strip())
    offset = 1.0

    procs.start("roscore", ["roscore", "-p", str(MASTER_PORT)])
    master = rosgraph.Master("/psoloc_test")
    wait_for(lambda: _master_up(master), "roscore")
    run("rosparam", "set", "/use_sim_time", "true")

    server = op.Server(BUILD)  # psoloc-server on free ports
    procs.servers.append(server)
    grpc_address = server.grpc
    common = ["_server:=" + grpc_address, "_map_name:=room", "_map_file:=" + room,
              "_scan_topics:=/scan_0 /scan_1 /scan_2", "_seed:=%d" % SEED]
    # The TF-odometry node through the launch file, as a user starts it in amcl's place.
    os.environ["ROS_PACKAGE_PATH"] = os.path.join(BUILD, "ros_package")
    procs.start("node_tf", ["roslaunch", "--wait", os.path.join(BUILD, "ros_package", "psoloc_ros",
                                                                  "launch", "psoloc.launch"),
                            "node_name:=psoloc_tf", "server:=" + grpc_address, "map_name:=room",
                            "map_file:=" + room, "scan_topics:=/scan_0 /scan_1 /scan_2",
                            "seed:=%d" % SEED])
    procs.start("node_topic", [NODE, "__name:=psoloc_topic", "__ns:=/topic_odom",
                               "_odometry_source:=topic", "_odom_topic:=/odom",
                               "_tf_broadcast:=false"] + common)
    namespaces = ["", "/topic_odom"]
    rospy.init_node("psoloc_test_recorder", disable_signals=True)
    recorder = Recorder(namespaces)
    bad_scan = [rospy.Publisher("/scan_%d" % k, LaserScan, queue_size=3) for k in range(3)]
    odom_pub = rospy.Publisher("/odom", Odometry, queue_size=3)
    tf_pub = rospy.Publisher("/tf", TFMessage, queue_size=3)
    for ns in namespaces:
        wait_for(lambda ns=ns: (recorder.last_status(ns) is not None
                                and recorder.last_status(ns).hardware_id), "a session of " + (ns or "/"))

    # Every subscriber of each bag topic: the two nodes (scans, their TF listeners), the
    # /odom node and the recorder.
    subscribers = {"/scan_0": 3, "/scan_1": 3, "/scan_2": 3, "/tf": 3, "/tf_static": 2,
                   "/odom": 1, "/psoloc/truth": 1}
    play_bag(bag, RATE, subscribers)
    scans = len(offline)
    wait_for(lambda: recorder.truth == scans, "the bag's %d truth poses" % scans)
    for ns in namespaces:
        try:
            wait_for(lambda ns=ns: len(recorder.estimates(ns)) >= scans,
                     "%d estimates from %s" % (scans, ns or "/"))
        except AssertionError:
            have = recorder.estimates(ns)
            missing = [key(float(r["timestamp"]) + 1.0) for r in offline
                       if key(float(r["timestamp"]) + 1.0) not in have]
            with recorder.lock:
                scan_stamps = len(recorder.scan_in)
            raise AssertionError("%s: no estimate for stamps %s (the recorder saw %d scan stamps); "
                                 "last status %s" % (ns or "/", missing[:10], scan_stamps,
                                                     values(recorder.last_status(ns))))

    # --- same statuses and poses as offline, so the same accuracy -------------------------
    accuracy = {}
    for ns in namespaces:
        estimates = recorder.estimates(ns)
        with recorder.lock:
            poses = {stamp: pose for _, stamp, pose, _ in recorder.poses[ns]}
        worst_m = worst_rad = 0.0
        # Neither node's input is bit-identical to offline's: LaserScan carries angles and
        # range limits as float32, and tf2 answers a lookup at a sample's exact stamp by
        # interpolating with the next sample when that one has arrived already, which can
        # differ in the last bit. In a world with look-alikes PSO can turn such a bit into
        # another status (the /odom node: one scan AMBIGUOUS where offline was LOCALIZED,
        # a fused estimate that started again a scan earlier), so there both nodes are held
        # to the truth: every LOCALIZED pose within the simulation tolerance, as accurate
        # as offline. In the bundled room (no look-alikes) the statuses must be offline's.
        strict = not WORLD
        localized = anchored = mismatched = 0
        for row in offline:
            stamp = key(float(row["timestamp"]) + offset)
            got = estimates.get(stamp)
            assert got is not None, "%s: no estimate for scan %s" % (ns or "/", row["scan"])
            assert got["dropped"] == "0", "%s: the server coalesced scans: %s" % (ns, got)
            if row["from_anchor"] == "1":
                # Offline fills this scan in from a later estimate's anchor (Algorithm 4's
                # first scan of a pair); live, its own estimate came before that was known.
                anchored += 1
                assert stamp not in poses, "%s: amcl_pose for anchor scan %s" % (ns, row["scan"])
                continue
            if got["status"] != row["status"] and not strict:
                mismatched += 1
                continue
            assert got["status"] == row["status"], \
                "%s scan %s: status %s, offline %s" % (ns or "/", row["scan"], got["status"],
                                                       row["status"])
            if row["status"] == "LOCALIZED":
                localized += 1
                if not strict and stamp not in poses:
                    continue
                assert stamp in poses, "%s: LOCALIZED scan %s has no amcl_pose" % (ns, row["scan"])
                d_m, d_rad = pose_diff(poses[stamp], (float(row["x"]), float(row["y"]),
                                                      float(row["theta"])))
                worst_m, worst_rad = max(worst_m, d_m), max(worst_rad, d_rad)
            else:
                assert stamp not in poses, "%s: amcl_pose for %s scan %s" % (ns, row["status"],
                                                                             row["scan"])
        # Not bit-identical: LaserScan carries angles and range limits as float32 (the log
        # has doubles) and PSO amplifies such rounding. So the tolerances come from the
        # offline run itself: two estimates that are each within offline's worst error of
        # the truth are within twice that of each other (triangle inequality), and the
        # node is as accurate (mean within one sigma of offline's).
        off_m = [float(r["err_m"]) for r in offline if r["status"] == "LOCALIZED"
                 and r["from_anchor"] == "0" and r["err_m"]]
        off_rad = [math.radians(abs(float(r["err_theta_deg"]))) for r in offline
                   if r["status"] == "LOCALIZED" and r["from_anchor"] == "0" and r["err_m"]]
        assert not strict or (worst_m <= 2 * max(off_m) and worst_rad <= 2 * max(off_rad)), \
            "%s: poses differ from offline by up to %.4f m / %.4f rad, more than twice " \
            "offline's worst error against the truth (%.4f m / %.4f rad)" % (
                ns, worst_m, worst_rad, max(off_m), max(off_rad))
        truth_rows = {key(float(r["timestamp"]) + offset): r for r in offline if r["err_m"]}
        node_m, node_rad = [], []
        for stamp, pose in poses.items():
            r = truth_rows.get(stamp)
            if r is not None and r["from_anchor"] == "0":
                d_m, d_rad = pose_diff(pose, (float(r["true_x"]), float(r["true_y"]),
                                              float(r["true_theta"])))
                node_m.append(d_m)
                node_rad.append(d_rad)
        # A verified pose is a promise in every mode: the simulation tolerance (15 cm, 15 deg).
        assert max(node_m) <= 0.15 and max(node_rad) <= math.radians(15.0), \
            "%s: a LOCALIZED pose is %.3f m / %.2f deg off the truth" % (
                ns, max(node_m), math.degrees(max(node_rad)))
        for name, mine, theirs in (("translation", node_m, off_m), ("rotation", node_rad, off_rad)):
            mean = sum(theirs) / len(theirs)
            sigma = math.sqrt(sum((v - mean) ** 2 for v in theirs) / len(theirs))
            assert sum(mine) / len(mine) <= mean + sigma, \
                "%s: mean %s error %.4f vs offline %.4f +- %.4f" % (ns, name, sum(mine) / len(mine),
                                                                    mean, sigma)
        accuracy[ns] = (sum(node_m) / len(node_m), max(node_m), sum(node_rad) / len(node_rad),
                        max(node_rad), sum(off_m) / len(off_m), max(off_m),
                        sum(off_rad) / len(off_rad), max(off_rad))
        assert localized > 0, "nothing LOCALIZED offline: the test proves nothing"
        with recorder.lock:
            first = recorder.poses[ns][0][3]
        assert first.header.frame_id == "map"
        cov = first.pose.covariance
        assert cov[0] > 0 and cov[7] > 0 and cov[35] > 0, "amcl_pose covariance is empty"
        sources = {}
        for v in recorder.estimates(ns).values():
            if v["status"] == "LOCALIZED":
                sources[v["covariance"]] = sources.get(v["covariance"], 0) + 1
        assert recorder.clouds[ns] >= scans, "particlecloud: %d of %d" % (recorder.clouds[ns], scans)
        print("%s: %d scans, the same status for %d (%d LOCALIZED) as offline (%d anchor scans "
              "offline fills in later); poses within %.2e m / %.2e rad of offline"
              % (ns or "/ (tf odometry)", scans, scans - anchored - mismatched, localized,
                 anchored, worst_m, worst_rad))
        if not strict:
            print("  (held to the truth only: %d statuses differ from offline)" % mismatched)
        print("  covariance of the LOCALIZED estimates: %s" % sources)
        print("  error vs truth: node mean %.4f m max %.4f m, mean %.5f rad max %.5f rad; "
              "offline mean %.4f m max %.4f m, mean %.5f rad max %.5f rad" % accuracy[ns])
    print("offline: " + [l for l in summary.splitlines() if l.startswith("errors")][0])

    # --- map->odom * odom->base = the verified pose; TF only from verified poses ----------
    odom_at = {}
    for line in open(log):
        f = line.split()
        if f and f[0] == "ODOM":
            odom_at[key(float(f[7]) + offset)] = (float(f[1]), float(f[2]), float(f[3]))
    with recorder.lock:
        verified = [(stamp, pose) for _, stamp, pose, _ in recorder.poses[""]]
        map_odom = list(recorder.map_odom)
    assert map_odom, "no map->odom TF"
    corrections = [compose(pose, inverse(odom_at[stamp])) for stamp, pose in verified]
    for stamp, pose in verified:
        matches = [t for _, _, t in map_odom if max(pose_diff(compose(t, odom_at[stamp]), pose)) < 1e-6]
        assert matches, "no map->odom composes with odom->base at %.3f to the verified pose" % stamp
    for _, stamp, t in map_odom:
        assert any(max(pose_diff(t, c)) < 1e-6 for c in corrections), \
            "map->odom at %.3f is not the correction of a verified pose" % stamp
    stamps = [s for _, s, _ in map_odom]
    assert stamps == sorted(stamps) and len(set(stamps)) == len(stamps), "map->odom stamps repeat"
    assert max(pose_diff(map_odom[-1][2], corrections[-1])) < 1e-6, "the last correction is not held"
    print("map->odom: %d transforms, each the correction of one of %d verified poses; "
          "composed with odom->base it gives the verified pose (1e-6)" % (len(map_odom), len(verified)))

    # --- latency: scan message in -> amcl_pose out ----------------------------------------
    for ns in namespaces:
        with recorder.lock:
            lat = [(wall - recorder.scan_in[stamp]) * 1000.0 for wall, stamp, _, _ in recorder.poses[ns]
                   if stamp in recorder.scan_in]
        node_ms = [float(v["latency_ms"]) for v in recorder.estimates(ns).values()]
        server_ms = [float(v["compute_ms"]) for v in recorder.estimates(ns).values()]
        print("latency %s: scan message in -> amcl_pose out p50 %.2f ms, p99 %.2f ms over %d; "
              "node's own scan -> estimate p50 %.2f ms p99 %.2f ms; server compute p50 %.2f ms"
              % (ns or "/", percentile(lat, 0.5), percentile(lat, 0.99), len(lat),
                 percentile(node_ms, 0.5), percentile(node_ms, 0.99), percentile(server_ms, 0.5)))

    # --- the bag again: ROS time jumps back, each node starts over with a new session -----
    with recorder.lock:
        counts = {ns: len(recorder.poses[ns]) for ns in namespaces}
    sessions = {ns: recorder.last_status(ns).hardware_id for ns in namespaces}
    play_bag(bag, 2 * RATE, subscribers)
    for ns in namespaces:
        # Every verified scan again but up to two: the replay's first scan may arrive
        # before the node's clock jumps back (dropped as stale), so the next one is the new
        # session's first, answered before a pair can verify it.
        expected = counts[ns] + (counts[ns] - 2 if not WORLD or ns == "/topic_odom" else 1)
        wait_for(lambda ns=ns: len(recorder.poses[ns]) >= expected,
                 "verified poses of the replayed bag from " + (ns or "/"))
        assert recorder.last_status(ns).hardware_id != sessions[ns], "no new session on replay"
    assert "jumped back" in text("node_topic"), text("node_topic")

    # --- a malformed message is logged and skipped ----------------------------------------
    stamp = rospy.Time.from_sec(max(odom_at) + 1.0)
    odom = Odometry()
    odom.header.stamp, odom.header.frame_id, odom.child_frame_id = stamp, "odom", "base_footprint"
    odom.pose.pose.orientation.w = 1.0
    tf = TransformStamped()
    tf.header.stamp, tf.header.frame_id, tf.child_frame_id = stamp, "odom", "base_footprint"
    tf.transform.rotation.w = 1.0
    odom_pub.publish(odom)
    tf_pub.publish(TFMessage([tf]))
    time.sleep(0.3)
    for k in range(3):
        scan = LaserScan()
        scan.header.stamp, scan.header.frame_id = stamp, "laser_%d" % k
        scan.angle_min, scan.angle_increment, scan.range_max = -0.5, 0.0, 5.0  # increment 0: bad
        scan.ranges = [1.0] * 15
        bad_scan[k].publish(scan)
    for ns in namespaces:
        wait_for(lambda ns=ns: int(values(recorder.last_status(ns)).get("bad_messages", "0")) >= 1,
                 "the bad scan counted by " + (ns or "/"))
    assert "refused" in text("node_tf") and "angle_increment" in text("node_tf"), text("node_tf")

    # --- initialpose: a pose hint the server verifies (Session::set_pose_hint) ------------
    session_now = recorder.last_status("").hardware_id
    hint_pub = rospy.Publisher("/initialpose", PoseWithCovarianceStamped, queue_size=3)
    wait_for(lambda: hint_pub.get_num_connections() >= 1, "the node's initialpose subscription")
    with recorder.lock:
        x, y, theta = recorder.poses[""][-1][2]  # a verified pose: in the map's free space
    bad_before = int(values(recorder.last_status("")).get("bad_messages", "0"))

    def hint(frame, covariance):
        m = PoseWithCovarianceStamped()
        m.header.frame_id = frame
        m.pose.pose.position.x, m.pose.pose.position.y = x + 0.1, y - 0.1
        m.pose.pose.orientation.z, m.pose.pose.orientation.w = (math.sin(theta / 2),
                                                                math.cos(theta / 2))
        m.pose.covariance = covariance
        hint_pub.publish(m)

    rviz = [0.0] * 36
    rviz[0], rviz[7], rviz[35] = 0.25, 0.25, 0.06853891945200942
    hint("odom", rviz)  # not the map frame: ignored, counted
    wait_for(lambda: int(values(recorder.last_status("")).get("bad_messages", "0")) > bad_before,
             "the initialpose in the odom frame counted as bad")
    hint("map", [0.0] * 36)  # no covariance: the server refuses it, naming the field
    wait_for(lambda: "pose_hint.covariance is not positive definite" in text("node_tf"),
             "the zero-covariance initialpose refused by the server")
    # Refused hints leave the held map->odom alone; the accepted one forgets it (the hint
    # is not a verified pose). The node's INFO lines reach its log only at exit.
    assert values(recorder.last_status("")).get("map_odom_age_s") != "none"
    hint("map", rviz)
    wait_for(lambda: values(recorder.last_status("")).get("map_odom_age_s") == "none",
             "the correction forgotten after an accepted initialpose")
    assert recorder.last_status("").hardware_id == session_now, "initialpose opened a new session"

    # --- global_localization: the same session searches the whole map again ---------------
    rospy.wait_for_service("/global_localization", timeout=10)
    rospy.ServiceProxy("/global_localization", Empty)()
    wait_for(lambda: values(recorder.last_status("")).get("map_odom_age_s") == "none",
             "the correction forgotten")
    time.sleep(1.5)  # a status round of the watchdog: a new session would show by now
    assert "relocalize failed" not in text("node_tf"), text("node_tf")
    assert recorder.last_status("").hardware_id == session_now, "global_localization opened a new session"

    # --- psoloc-server restart: each node opens a new session by itself --------------------
    before = {ns: recorder.last_status(ns).hardware_id for ns in namespaces}
    server.stop()
    # The same address, as a restarted server (a new process: no sessions).
    restarted = subprocess.Popen([os.path.join(BUILD, "bin", "psoloc-server"), "--listen",
                                  grpc_address], stdout=open(os.path.join(WORK, "server2.log"), "w"),
                                 stderr=subprocess.STDOUT)
    try:
        for ns in namespaces:
            # A new session id: the node created it on the restarted server.
            wait_for(lambda ns=ns: recorder.last_status(ns).hardware_id not in ("", before[ns]),
                     "a new session of %s after the restart" % (ns or "/"), timeout_s=60)
        for name in ("node_tf", "node_topic"):
            node = procs.items[[n for n, _, _ in procs.items].index(name)][1]
            assert node.poll() is None, name + " exited:\n" + text(name)
            # Before the server goes: a node closes its session on the way out.
            procs.stop(node)
    finally:
        restarted.terminate()
        restarted.wait(timeout=20)
    print("bad message skipped, global_localization and a server restart survived")


def play_bag(bag, rate, subscribers):
    """rosbag play, started paused and resumed once every subscriber is connected to it
    (counted from its own bus info), so no subscriber misses the first messages."""
    play_bag.count = getattr(play_bag, "count", 0) + 1
    name = "psoloc_test_play_%d" % play_bag.count
    log = open(os.path.join(WORK, name + ".log"), "w")
    player = subprocess.Popen(["rosbag", "play", "--clock", "-q", "--pause", "-r", str(rate), bag,
                               "__name:=" + name], stdin=subprocess.DEVNULL, stdout=log,
                              stderr=subprocess.STDOUT)
    try:
        master = rosgraph.Master("/psoloc_test")

        def connected():
            try:
                uri = master.lookupNode("/" + name)
                _, _, bus = xmlrpc.client.ServerProxy(uri).getBusInfo("/psoloc_test")
            except Exception:  # noqa: BLE001 (not registered yet)
                return False
            count = {}
            for connection in bus:
                if connection[2] == "o":
                    count[connection[4]] = count.get(connection[4], 0) + 1
            return all(count.get(topic, 0) >= n for topic, n in subscribers.items())

        wait_for(connected, "subscribers connected to " + name)
        rospy.wait_for_service("/" + name + "/pause_playback", timeout=10)
        rospy.ServiceProxy("/" + name + "/pause_playback", SetBool)(False)
        assert player.wait(timeout=200) == 0, open(log.name).read()
    finally:
        if player.poll() is None:
            player.kill()
            player.wait()
        log.close()


def _master_up(master):
    try:
        master.getUri()
        return True
    except Exception:  # noqa: BLE001 (any error: not up yet)
        return False


if __name__ == "__main__":
    main()
    shutil.rmtree(WORK, ignore_errors=True)  # kept on failure: the processes' logs are there
    print("OK")
