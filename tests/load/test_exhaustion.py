#!/usr/bin/python3
"""Connection exhaustion, measured: 16 loopback addresses (127.0.0.2 to
127.0.0.17) x 64 connections each trickle a request's headers one byte every
2 s (every byte resets an idle timeout), reconnecting whenever the daemon
drops them, while a normal client on 127.0.0.1 posts alpha3.json on a fresh
connection again and again. Passes when the normal client's p99 is at most
100 ms and none of its requests failed. Bounded: ATTACK_SECONDS of attack.

usage: test_exhaustion.py AEROD DATA_DIR"""

import os
import socket
import subprocess
import sys
import threading
import time
import http.client
import re

AEROD, DATA = sys.argv[1], sys.argv[2]
ADDRESSES = ["127.0.0.%d" % i for i in range(2, 18)]
PER_ADDRESS = 64
TRICKLE_S = 2.0
WARMUP_S = 8.0  # the attack fills the daemon before the client measures
ATTACK_SECONDS = 20.0
P99_MS = 100.0
HEAD = b"POST /v1/analyze HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"


def start():
    p = subprocess.Popen([AEROD, "serve", "--port", "0", "--quiet", "--threads", "2"],
                         stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 10
    while time.monotonic() < deadline:
        m = re.search(r"listening on \S+:(\d+)", p.stderr.readline())
        if m:
            threading.Thread(target=p.stderr.read, daemon=True).start()
            return p, int(m.group(1))
    p.kill()
    raise SystemExit("daemon did not start")


def attacker(addr, port, stop, held):
    """One trickling connection from addr, reopened whenever it is dropped."""
    while not stop.is_set():
        try:
            s = socket.socket()
            s.bind((addr, 0))
            s.settimeout(5)
            s.connect(("127.0.0.1", port))
        except OSError:
            time.sleep(0.2)
            continue
        held[0] += 1
        try:
            i = 0
            while not stop.is_set():
                s.send(HEAD[i % len(HEAD):i % len(HEAD) + 1])
                i += 1
                stop.wait(TRICKLE_S)
        except OSError:
            pass
        finally:
            held[0] -= 1
            s.close()


def client(port, body, until):
    times, failures = [], 0
    while time.monotonic() < until:
        t0 = time.monotonic()
        try:
            c = http.client.HTTPConnection("127.0.0.1", port, timeout=5)
            c.request("POST", "/v1/analyze", body, {"Content-Type": "application/json"})
            r = c.getresponse()
            r.read()
            c.close()
            if r.status != 200:
                failures += 1
        except OSError:
            failures += 1
        times.append((time.monotonic() - t0) * 1000)
        time.sleep(0.02)
    return times, failures


def main():
    with open(os.path.join(DATA, "alpha3.json"), "rb") as f:
        body = f.read()
    daemon, port = start()
    stop = threading.Event()
    held = [0]
    threads = [threading.Thread(target=attacker, args=(a, port, stop, held), daemon=True)
               for a in ADDRESSES for _ in range(PER_ADDRESS)]
    try:
        for t in threads:
            t.start()
        time.sleep(WARMUP_S)
        print("attack: %d connections held after %.0f s" % (held[0], WARMUP_S))
        times, failures = client(port, body, time.monotonic() + ATTACK_SECONDS - WARMUP_S)
    finally:
        stop.set()
        daemon.terminate()
        daemon.wait(timeout=20)
    times.sort()
    p50 = times[len(times) // 2]
    p99 = times[min(len(times) - 1, int(len(times) * 0.99))]
    print("normal client: %d requests, %d failed, p50 %.1f ms, p99 %.1f ms, max %.1f ms"
          % (len(times), failures, p50, p99, times[-1]))
    ok = failures == 0 and p99 <= P99_MS
    print("PASS" if ok else "FAIL: wanted no failure and p99 <= %.0f ms" % P99_MS)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
