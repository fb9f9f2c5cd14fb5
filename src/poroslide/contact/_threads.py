"""One BLAS/OpenMP thread around the contact solves, restored on return.

The dense problems of the solver are small (a few hundred rows): with threaded
OpenBLAS on a shared machine, the thread start-up and contention cost several
times the work itself. `single_threaded` limits the thread pools of every loaded
BLAS/OpenMP library to one thread (threadpoolctl) for the duration of the call
and restores them afterwards, so nothing changes for the caller outside the call.
Nested calls limit once. This makes the contact package depend on threadpoolctl.
"""

from __future__ import annotations

import functools
import threading

from threadpoolctl import ThreadpoolController

_state = threading.local()
_controller: ThreadpoolController | None = None


def _get_controller() -> ThreadpoolController:
    global _controller
    if _controller is None:  # created once numpy and scipy have loaded their BLAS (package import)
        _controller = ThreadpoolController()
    return _controller


def single_threaded(fn):
    """Decorator: run `fn` with every thread pool limited to one thread (once, if nested)."""

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        if getattr(_state, "active", False):
            return fn(*args, **kwargs)
        _state.active = True
        try:
            with _get_controller().limit(limits=1):
                return fn(*args, **kwargs)
        finally:
            _state.active = False

    return wrapper
