#!/usr/bin/env python3
"""How soon the SDK resumes after a psoloc-server restart (README, "Use from C++").

Runs client/examples/robot_loop against a psoloc-server, kills the server once the loop
has a LOCALIZED estimate, restarts it on the same port 2 s later, and prints the time
from the new server listening to the loop's first estimate (the SDK reconnects, finds
the session gone, the loop opens a new one) and to its first LOCALIZED one.

  scripts/sdk-restart-resume.py [BUILD_DIR (build)] [RUNS (3)]
"""
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import threading
import time

build = sys.argv[1] if len(sys.argv) > 1 else "build"
runs = int(sys.argv[2]) if len(sys.argv) > 2 else 3
loop_bin = os.path.join(build, "client", "psoloc_robot_loop")
server_bin = os.path.join(build, "bin", "psoloc-server")
cli = os.path.join(build, "bin", "psoloc")


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def listening(port):
    try:
        socket.create_connection(("127.0.0.1", port), timeout=0.05).close()
        return True
    except OSError:
        return False


def start_server(port, data):
    p = subprocess.Popen([server_bin, "--listen", "127.0.0.1:%d" % port, "--data-dir", data],
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    while not listening(port):
        time.sleep(0.005)
    return p, time.monotonic()


def first_after(lines, since, text):
    hits = [w for w, line in list(lines) if w > since and line.startswith("estimate") and text in line]
    return min(hits) if hits else None


def main():
    work = tempfile.mkdtemp(prefix="psoloc-restart-")
    data = os.path.join(work, "maps")
    room = os.path.join(work, "room.yaml")
    subprocess.run([loop_bin, "--write-map", room], check=True, stdout=subprocess.DEVNULL)
    firsts = []
    for run in range(runs):
        port = free_port()
        server, _ = start_server(port, data)
        if run == 0:
            subprocess.run([cli, "map", "put", "--server", "127.0.0.1:%d" % port, "room", room],
                           check=True, stdout=subprocess.DEVNULL)
        loop = subprocess.Popen([loop_bin, "--server", "127.0.0.1:%d" % port, "--map", "room",
                                 "--seconds", "30", "--seed", str(run + 1)],
                                stdout=subprocess.PIPE, text=True, bufsize=1)
        lines = []
        reader = threading.Thread(
            target=lambda: [lines.append((time.monotonic(), l.strip())) for l in loop.stdout])
        reader.start()
        while first_after(lines, 0.0, " localized ") is None:
            time.sleep(0.01)
        time.sleep(1.0)
        server.kill()
        server.wait()
        killed = time.monotonic()
        time.sleep(2.0)
        server, up = start_server(port, data)
        deadline = up + 25.0
        while first_after(lines, up, " localized ") is None and time.monotonic() < deadline:
            time.sleep(0.01)
        first, localized = first_after(lines, up, ""), first_after(lines, up, " localized ")
        loop.kill()
        loop.wait()
        reader.join()
        server.kill()
        server.wait()
        if first is None:
            print("run %d: no estimate within 25 s of the restart" % (run + 1))
            continue
        firsts.append(first - up)
        print("run %d: server down %.2f s; first estimate %.2f s, first LOCALIZED %s after the "
              "restarted server listened" % (run + 1, up - killed, first - up,
                                             "%.2f s" % (localized - up) if localized else "none"))
    shutil.rmtree(work, ignore_errors=True)
    if firsts:
        firsts.sort()
        print("first estimate after the restart: median %.2f s (%s)"
              % (firsts[len(firsts) // 2], ", ".join("%.2f" % f for f in firsts)))


if __name__ == "__main__":
    main()
