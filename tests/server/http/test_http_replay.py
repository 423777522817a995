#!/usr/bin/env python3
"""psoloc-server --http while a log is replayed through it, as an operator runs it: the
WebSocket stream of the session (every message in order, the last estimate, the closing
message) and /metrics parsed by the Prometheus client library's own parser."""

import json
import os
import sys
import threading

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import operator_process as op  # noqa: E402

op.require_modules("websocket", "prometheus_client")
import websocket  # noqa: E402
from prometheus_client.parser import text_string_to_metric_families  # noqa: E402


def main():
    build = op.binary_dir()
    with op.Server(build) as server:
        log, room, scans = server.simulate()
        server.psoloc("map", "put", "room", room, "--server", server.grpc)
        # Paced at 20x the log's rate (one scan per simulated second): a few seconds.
        replay = server.replay("room", log, 20)
        session = op.wait_for(lambda: json.loads(server.get("/api/v1/sessions"))["sessions"],
                              "the replay's session")[0]["id"]
        ws = websocket.create_connection(
            "ws://" + server.http + "/api/v1/sessions/" + session + "/stream", timeout=30)
        messages = []
        while True:
            message = json.loads(ws.recv())
            messages.append(message)
            if message["type"] == "closed":
                break
        ws.close()
        output, _ = replay.communicate(timeout=60)
        assert replay.returncode == 0, output

        estimates = [m for m in messages if m["type"] == "estimate"]
        assert messages[-1] == {"type": "closed", "session": session}, messages[-1]
        assert len(estimates) >= 10, f"only {len(estimates)} estimate messages"
        sequences = [m["sequence"] for m in estimates]
        assert sequences == sorted(set(sequences)), f"sequences not increasing: {sequences}"
        assert sequences[-1] == scans, f"the last estimate is sequence {sequences[-1]} of {scans}"
        for previous, current in zip(estimates, estimates[1:]):
            assert current["skipped"] == current["index"] - previous["index"] - 1
        localized = [m for m in estimates if m["status"] == "LOCALIZED"]
        assert localized, "no LOCALIZED estimate"
        for m in localized:
            assert m["pose"] is not None and len(m["scan"]) >= 2 and len(m["scan"]) % 2 == 0
            assert m["stats"]["scans_received"] >= m["sequence"] - m["dropped"] - 1

        # The server counts an RPC when its reactor is done, which can come after the
        # client has seen the stream end and exited: scrape until the Localize stream
        # is counted (with any code, so a wrong code still fails below).
        localize = "/psoloc.v1.SessionService/Localize"

        def scrape():
            text = server.get("/metrics")
            counted = any(s.name == "psoloc_rpcs_total" and s.labels.get("method") == localize
                          for f in text_string_to_metric_families(text) for s in f.samples)
            return text if counted else None

        metrics_text = op.wait_for(scrape, "the Localize stream in psoloc_rpcs_total")
        # The parser names counter families without their _total; samples keep it.
        families = {f.name: f for f in text_string_to_metric_families(metrics_text)}
        samples = [s for f in families.values() for s in f.samples]

        def value(name, **labels):
            for sample in samples:
                if sample.name == name and all(sample.labels.get(k) == v for k, v in labels.items()):
                    return sample.value
            raise AssertionError(f"no sample {name} {labels}")

        assert value("psoloc_scans_received_total") == scans, value("psoloc_scans_received_total")
        answered = value("psoloc_scans_answered_total")
        dropped = value("psoloc_scans_dropped_total")
        assert answered + dropped == scans, (answered, dropped, scans)
        by_status = sum(s.value for s in families["psoloc_estimates"].samples)
        assert by_status == answered, (by_status, answered)
        assert value("psoloc_estimates_total", status="LOCALIZED") >= len(localized)
        assert value("psoloc_compute_seconds_count") == by_status
        assert value("psoloc_latency_seconds_count") == by_status
        assert value("psoloc_latency_seconds_bucket", le="+Inf") == by_status
        assert value("psoloc_maps") == 1
        assert value("psoloc_sessions", state="open") == 0  # the replay closed its session
        localize_codes = {s.labels.get("code"): s.value for s in samples
                          if s.name == "psoloc_rpcs_total" and s.labels.get("method") == localize}
        # The replay drains before it closes, so the SDK half-closes its stream and the
        # server ends it with OK: a cancellation, another code or a second count fails.
        assert localize_codes == {"OK": 1}, \
            f"the Localize stream ended {localize_codes}"
        # `psoloc map put` sends the file for the server to parse (PutMapFile).
        assert value("psoloc_rpcs_total", method="/psoloc.v1.MapService/PutMapFile",
                     code="OK") == 1
        assert value("psoloc_http_viewer_messages_total") >= len(messages) - 1
        assert families["psoloc_build_info"].samples[0].labels["version"]
        print(f"ok: {len(estimates)} estimate messages of {scans} scans, "
              f"{len(localized)} localized, metrics parsed: {len(families)} families")


if __name__ == "__main__":
    main()
