"""The tally of the standalone test scripts: check() counts a pass or prints
the failure, finish() prints "N passed, M failed" and exits 1 on a failure.
A script imports it with its folder's parent on sys.path."""

import sys

_count = {"passed": 0, "failed": 0}
DETAIL_MAX = 3000  # characters of a failure's detail worth printing


def check(name, cond, detail="", show_passes=False):
    if cond:
        _count["passed"] += 1
        if show_passes:
            print("PASS " + name)
    else:
        _count["failed"] += 1
        print(f"FAIL {name} {detail}"[:DETAIL_MAX])
    return cond


def failures():
    return _count["failed"]


def finish():
    print(f"{_count['passed']} passed, {_count['failed']} failed")
    sys.exit(1 if _count["failed"] else 0)
