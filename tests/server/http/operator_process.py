"""Process-level helpers for the HTTP port's Python tests: a real psoloc-server with
--http on free loopback ports, the psoloc tool, a simulated log and map."""

import os
import re
import subprocess
import sys
import tempfile
import time
import urllib.request

SKIP = 77  # ctest SKIP_RETURN_CODE


def require_modules(*names):
    """Exits with SKIP (and says why) when a Debian Python package is missing."""
    for name in names:
        try:
            __import__(name)
        except ImportError:
            print(f"SKIP: Python module '{name}' is missing "
                  "(scripts/install-deps.sh installs python3-websocket and "
                  "python3-prometheus-client)")
            sys.exit(SKIP)


def binary_dir():
    path = os.environ.get("PSOLOC_BINARY_DIR") or (sys.argv[1] if len(sys.argv) > 1 else "")
    if not path:
        sys.exit("set PSOLOC_BINARY_DIR (the build directory) or pass it as the first argument")
    return path


class Server:
    """psoloc-server --http on 127.0.0.1 port 0; stopped with SIGTERM."""

    def __init__(self, build, extra=()):
        self.build = build
        self.dir = tempfile.mkdtemp(prefix="psoloc-http-test-")
        self.log_path = os.path.join(self.dir, "server.log")
        self.log = open(self.log_path, "w")
        self.process = subprocess.Popen(
            [os.path.join(build, "bin", "psoloc-server"), "--listen", "127.0.0.1:0",
             "--http", "127.0.0.1:0", *extra],
            stdout=self.log, stderr=subprocess.STDOUT)
        self.grpc = self.http = None
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline and (self.grpc is None or self.http is None):
            text = open(self.log_path).read()
            grpc = re.search(r"psoloc-server ready on (\S+)", text)
            http = re.search(r"psoloc-server http on (\S+)", text)
            if grpc and http:
                self.grpc, self.http = grpc.group(1), http.group(1)
            elif self.process.poll() is not None:
                raise RuntimeError("psoloc-server exited:\n" + text)
            time.sleep(0.05)
        if self.http is None:
            raise RuntimeError("psoloc-server did not log its addresses:\n" + open(self.log_path).read())

    def url(self, path):
        return "http://" + self.http + path

    def get(self, path, headers=None):
        request = urllib.request.Request(self.url(path), headers=headers or {})
        with urllib.request.urlopen(request, timeout=20) as response:
            return response.read().decode()

    def psoloc(self, *args, background=False):
        command = [os.path.join(self.build, "bin", "psoloc"), *args]
        if background:
            return subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                              timeout=120)
        if done.returncode != 0:
            raise RuntimeError(" ".join(command) + " failed:\n" + done.stdout)
        return done.stdout

    def replay(self, map_name, log, rate):
        """`psoloc localize --server` of a log through a new session, in the background."""
        return self.psoloc("localize", "--server", self.grpc, "--map", map_name, "--log", log,
                           "--rate", str(rate), background=True)

    def simulate(self, seed=7, steps_between=10):
        """A simulated CARMEN log and its wall map in the bundled room: (log, map, scans)."""
        log = os.path.join(self.dir, f"sim{seed}.clf")
        room = os.path.join(self.dir, "room.yaml")
        self.psoloc("simulate", "--out", log, "--map-out", room, "--seed", str(seed),
                    "--lasers", "single270", "--steps-between", str(steps_between))
        scans = sum(1 for line in open(log) if line.startswith(("ROBOTLASER1", "FLASER")))
        return log, room, scans

    def stop(self):
        if self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                self.process.kill()
        self.log.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.stop()
        return False


def wait_for(condition, what, timeout_s=20.0):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        value = condition()
        if value:
            return value
        time.sleep(0.05)
    raise AssertionError("timed out waiting for " + what)
