"""The analysis tests' checks, shared: each check prints "ok" or "FAIL" and its name, and finish()
ends the test with exit status 1 when any failed."""
import sys

failures = 0


def check(name, ok):
    global failures
    print(("ok   " if ok else "FAIL ") + name)
    failures += not ok


def finish():
    sys.exit(1 if failures else 0)
