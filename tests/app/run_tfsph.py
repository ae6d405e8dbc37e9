"""Helpers to run the tfsph executable under mpirun from the Python end-to-end tests."""
import os
import subprocess
import sys
import time

TFSPH = os.environ.get("TFSPH", "build/tfsph")
SOURCE_DIR = os.environ.get("TFSPH_SOURCE_DIR", ".")
ENV = dict(os.environ, OMPI_MCA_io="romio321", OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_rmaps_base_oversubscribe="1")


def mpirun(np):
    return ["mpirun", "--allow-run-as-root", "--oversubscribe", "--bind-to", "none", "-n", str(np)]


def run(np, args, timeout=120):
    """Run tfsph on np ranks; returns (exit code, stdout, stderr). A hang fails the test."""
    start = time.time()
    p = subprocess.run(mpirun(np) + [TFSPH] + args, capture_output=True, text=True, timeout=timeout, env=ENV)
    return p.returncode, p.stdout, p.stderr, time.time() - start


def start(np, args):
    return subprocess.Popen(mpirun(np) + [TFSPH] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV)


class Checks:
    """Tiny test runner: prints 'N passed, N failed' and exits non-zero on a failure."""

    def __init__(self):
        self.passed = 0
        self.failed = 0

    def check(self, condition, what, detail=""):
        if condition:
            self.passed += 1
        else:
            self.failed += 1
            print(f"FAILED: {what}\n{detail}", flush=True)

    def finish(self):
        print(f"{self.passed} passed, {self.failed} failed")
        sys.exit(1 if self.failed else 0)
