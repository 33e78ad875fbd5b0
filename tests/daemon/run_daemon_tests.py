#!/usr/bin/python3
"""Runs every daemon test against a real `aerod serve` over HTTP.

usage: run_daemon_tests.py AEROD [SOURCE_DIR]
AEROD defaults to $AEROD_BIN; SOURCE_DIR (holding openapi.yaml and
schemas/) to the repository this file is in. Prints one line per test and
ends with `N passed, M failed`; exits 1 on any failure. The whole run is
bounded by a 150 s alarm, and every daemon is killed on the way out."""

import os
import signal
import sys
import time
import traceback

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.dont_write_bytecode = True  # no __pycache__ in the source tree

import harness  # noqa: E402
import test_config  # noqa: E402
import test_csv  # noqa: E402
import test_deadlines  # noqa: E402
import test_hostile  # noqa: E402
import test_import  # noqa: E402
import test_memory  # noqa: E402
import test_operations  # noqa: E402
import test_proportions  # noqa: E402
import test_protocol  # noqa: E402
import test_render  # noqa: E402
import test_routes  # noqa: E402
import test_shutdown  # noqa: E402
import test_summary  # noqa: E402
import test_uncertainty  # noqa: E402
import test_web  # noqa: E402

SUITE_SECONDS = 150
SHARED_TIMEOUT = 2  # --connection-timeout of the shared daemon: slowloris cases wait this long


class Context:
    def __init__(self, binary, source_dir):
        self.binary = binary
        self.source_dir = source_dir
        self.data_dir = os.path.join(os.path.dirname(HERE), "data")
        self.schemas = harness.Schemas(source_dir)
        harness.use_schemas(self.schemas)
        self.shared_timeout = SHARED_TIMEOUT
        self._shared = None

    def shared(self):
        """The daemon most tests talk to, started on first use."""
        if self._shared is None:
            self._shared = harness.Daemon(self.binary, [
                "--connection-timeout", str(SHARED_TIMEOUT), "--threads", "2",
                "--max-mach-points", "50", "--max-alpha-points", "20",
                "--cors-origin", "https://allowed.example,https://other.example"])
        assert self._shared.proc.poll() is None, "the shared daemon has died"
        return self._shared

    def check_error(self, reply, status, code, pointer=None):
        return harness.check_error(self.schemas, reply, status, code, pointer)


def test_shared_daemon_exits_0(ctx):
    """After everything above, SIGTERM stops the shared daemon cleanly (under
    ASan this is also where a leak would show)."""
    d = ctx.shared()
    rc = d.stop()
    assert rc == 0, "exit status %d; stderr tail %r" % (rc, d.lines[-5:])


class SuiteTimeout(Exception):
    pass


def on_alarm(signum, frame):
    raise SuiteTimeout("the suite ran over %d s" % SUITE_SECONDS)


def on_term(signum, frame):
    raise SuiteTimeout("stopped by signal %d" % signum)


def main(argv):
    binary = argv[1] if len(argv) > 1 else os.environ.get("AEROD_BIN")
    if not binary:
        print(__doc__, file=sys.stderr)
        return 2
    source_dir = argv[2] if len(argv) > 2 else os.path.dirname(os.path.dirname(HERE))
    ctx = Context(os.path.abspath(binary), os.path.abspath(source_dir))
    suite = []
    for module in (test_config, test_routes, test_web, test_summary, test_csv, test_proportions,
                   test_protocol, test_hostile, test_import, test_memory, test_shutdown,
                   test_deadlines, test_operations, test_uncertainty):
        suite += module.tests(ctx)
    suite += test_render.tests(ctx)
    suite.append(("test_shared_daemon_exits_0", test_shared_daemon_exits_0))

    signal.signal(signal.SIGALRM, on_alarm)
    signal.signal(signal.SIGTERM, on_term)  # e.g. a ctest timeout: still kill the daemons
    signal.alarm(SUITE_SECONDS)
    passed = failed = 0
    try:
        for name, test in suite:
            start = time.monotonic()
            try:
                test(ctx)
            except AssertionError as e:
                failed += 1
                print("FAIL %s: %s" % (name, e), flush=True)
            except Exception:  # a broken test or a timeout: report it, keep going
                failed += 1
                print("FAIL %s:\n%s" % (name, traceback.format_exc()), flush=True)
                if sys.exc_info()[0] is SuiteTimeout:
                    break
            else:
                passed += 1
                print("ok   %s (%.2f s)" % (name, time.monotonic() - start), flush=True)
    finally:
        signal.alarm(0)
        harness.kill_all()
    print("%d passed, %d failed" % (passed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
