"""The explorer page's cost in a real browser: how long a recomputation takes after an input change
(its inputs read, every number computed, the five plots, the sketch and the 17-digit table drawn and
laid out), as the page itself measures it (performance.now() around its `recompute`, in
#recompute-ms), for 500 velocities at 1, 3 and 5 loads; and the page's size.

Runs headless Chromium (Debian's `chromium`) through tests/browser.py, on the page given
(default results/explorer/index.html, the workflow's) or, if it is absent, on one built here.
Writes one row per case: `n_loads`, `n_velocities`, `points`, `recompute_ms` (median over `runs`
input changes), `recompute_min_ms`, `recompute_max_ms`, `first_ms` (the first computation at load,
before the JIT has warmed), `page_bytes`. Timings are of the machine as it is: a loaded machine
gives larger numbers.
"""

from __future__ import annotations

import statistics
import sys
import tempfile
from pathlib import Path

import pandas as pd

from _common import parser, pick, write_csv

# the headless-browser driver is test code, not part of the installed package
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from browser import Tab, chromium  # noqa: E402
from poroslide.material import Material  # noqa: E402
from poroslide.pipeline.report import explorer  # noqa: E402

CHANGE = """(() => {
  const e = document.getElementById('E_tilde_Pa');
  e.value = String(Number(e.value) * %r);
  e.dispatchEvent(new Event('input', {bubbles: true}));
  return Number(document.getElementById('recompute-ms').dataset.ms);
})()"""
SET = """(() => {
  const f = document.getElementById('inputs');
  f.Fn_N.value = %r; f.v_list.value = ''; f.v_min_m_s.value = '1e-7'; f.v_max_m_s.value = '1e-2';
  f.n_v.value = '%d';
  f.n_v.dispatchEvent(new Event('input', {bubbles: true}));
  const el = document.getElementById('recompute-ms');
  return [Number(el.dataset.ms), Number(el.dataset.points), document.getElementById('messages').textContent];
})()"""


def main():
    p = parser(__doc__.splitlines()[0], "results/benchmarks/explorer.csv")
    p.add_argument("--page", default="results/explorer/index.html", help="the page to measure")
    args = p.parse_args()
    if chromium() is None:
        sys.exit("bench_explorer: no chromium executable (Debian package 'chromium')")
    page = Path(args.page)
    with tempfile.TemporaryDirectory() as tmp:
        if not page.is_file():
            gel = Material(R=0.01, e0=5e-6, E_tilde=2e7, kappa=2e-17)
            page = explorer.write_page(
                Path(tmp) / "index.html", gel, [0.05], (1e-7, 1e-2), "benchmark set-up"
            )
        runs = pick(args, quick=3, report=15, full=40)
        rows = []
        with Tab(1280, 900) as t:
            for n_loads in pick(args, quick=(1,), report=(1, 3, 5), full=(1, 3, 5, 8)):
                t.goto(page.resolve().as_uri())
                loads = ", ".join(f"{0.02 * 2**k:g}" for k in range(n_loads))
                first, points, message = t.evaluate(SET % (loads, 500))
                if message or int(points) != 500 * n_loads:
                    sys.exit(f"bench_explorer: the page did not compute {n_loads} loads × 500: {message!r}")
                times = [t.evaluate(CHANGE % (1.0 + 1e-3 * (1 if k % 2 else -1))) for k in range(runs)]
                rows.append(
                    dict(
                        n_loads=n_loads,
                        n_velocities=500,
                        points=int(points),
                        recompute_ms=statistics.median(times),
                        recompute_min_ms=min(times),
                        recompute_max_ms=max(times),
                        runs=runs,
                        first_ms=first,
                        page_bytes=page.stat().st_size,
                    )
                )
                print(
                    f"{n_loads} load(s) × 500 velocities: recomputed in {rows[-1]['recompute_ms']:.1f} ms "
                    f"(median of {runs}, {min(times):.1f} to {max(times):.1f} ms)"
                )
    write_csv(pd.DataFrame(rows), args.out)


if __name__ == "__main__":
    main()
