"""A job's output: everything it prints into its log file, and an error's reason also on the console.

Snakemake shows a failed job as ``Error in rule ...`` with the path of its log; the reason is in the
log. `to_log` sends the job's standard output and error to the log (closed when the job ends, so
Python reports no unclosed file), and an uncaught exception's traceback to the log with its one-line
reason on the console (the job's own standard error), where the user reads the run.
"""

from __future__ import annotations

import atexit
import sys
import traceback


def to_log(path) -> None:
    """Redirect this process's output to the log file `path` (see module docstring)."""
    log = open(path, "w", encoding="utf-8", buffering=1)  # noqa: SIM115 - closed at exit
    console = sys.__stderr__
    sys.stdout = sys.stderr = log

    def report(kind, exc, tb):
        traceback.print_exception(kind, exc, tb, file=log)
        reason = (str(exc).splitlines() or [""])[0] or kind.__name__
        print(f"error: {reason} (traceback in {path})", file=console)

    def close():
        sys.stdout, sys.stderr = sys.__stdout__, console
        log.close()

    sys.excepthook = report
    atexit.register(close)
