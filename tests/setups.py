"""Plausible experimental set-ups other than the paper's, drawn from a seed, and structural checks of
a finished workflow run on one of them (tests/test_setups.py runs them; importable on its own:
``cd tests && python -c "import setups as s; print(s.draw(1234).describe())"``).

A set-up is a sphere radius R, a film thickness e0, a gel (Ẽ, κ), one to five loads and a velocity
range placed against the critical velocity v_c of each load, in one of three regimes:

- ``below``: every friction datum below Pe = 1 (no velocity near v_c);
- ``across``: from Pe ≈ 0.1 to Pe ≈ 20-30 at every load, plus three velocities near each v_c (the peak);
- ``above``: mostly Pe > 1 (from 0.5 v_c of the lightest load, whose v_c is the largest, up to ≈ 25 v_c).

Pe here is the library's: ``poroslide.sliding.peclet(v, a0, τ)`` = τ v / a0 = v / v_c with the static
scales of ``Material.scales`` (a0, τ, v_c); the data's own Pe (measured a, fitted τ) is larger above 1,
where the contact shrinks. Every draw is checked against the same scales: δ∞ ≤ 0.35 e0 (thin film,
moderate strain), a0 ≥ 5 e0 and a0 ≥ 40 µm (20 pixels of the 2 µm camera), a0 ≤ 350 µm (inside the
1.2 mm field of view) and a0 < R/10 (the config validation's own bound, stricter than R/3), τ between
0.5 s and 2000 s with t_min = τ_min/50, t_max = 40 τ_max, and every velocity in 1e-5..20 mm/s.

Modes: ``synthetic`` (the workflow draws the data and analyses them) and ``real`` (the data are drawn
with synthetic: true, moved to inputs/ under names a shell would mangle (`REAL_INPUTS`), truth.json
deleted, then analysed with synthetic: false). A real-data config is what a user would write: the set-up
(R_m, e0_m), the inputs and the quick settings; with ``real_config="minimal"`` it leaves loads,
velocities, cavitation loads and the material's Ẽ, κ to the workflow's defaults (the paper's), so that
a page quoting them shows up as a leak.

Checks: each ``check_*`` function takes a finished run (`Run`) and returns a list of problem strings
(empty: fine); `problems` runs them all.
"""

from __future__ import annotations

import copy
import json
import os
import re
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT / "src") not in sys.path:  # importable without the package installed
    sys.path.insert(0, str(ROOT / "src"))

from poroslide import paper  # noqa: E402
from poroslide.material import Material  # noqa: E402
from poroslide.sliding import peclet  # noqa: E402

REGIMES = ("below", "across", "above")
MODES = ("synthetic", "real")
#: the workflow's files a scratch run copies (as tests/conftest.py's Workflow.scratch, which also copies
#: the FEM oracle that benchmarks/bench_fem.py imports: these runs do not run the benchmarks)
TREE = ("Snakefile", "workflow", "src", "benchmarks", "notebooks")
#: the paper's set-up as it would be printed: values the generator never draws
#: (50, 200, 600, 700, 1000 mN)
PAPER_LOADS_MN = tuple(round(1e3 * F) for F in paper.LOADS + paper.CAVITATION_LOADS)

# --- bounds of a plausible set-up (see the module docstring) ----------------------------------------
R_MM = (2.0, 50.0)
E0_UM = (1.0, 20.0)
E_MPA = (1.0, 200.0)
KAPPA = (1e-19, 1e-15)
LOADS_MN = (5.0, 2000.0)
MAX_STRAIN = 0.35          # δ∞/e0
MIN_A0_OVER_E0 = 5.0
A0_UM = (40.0, 350.0)
MAX_A0_OVER_R = 0.1        # poroslide.pipeline.workflow.config.MAX_A0_OVER_R
TAU_S = (0.5, 2000.0)
V_MM_S = (1e-5, 20.0)
#: v/v_c targets of each regime: (lowest Pe of the slowest velocity at the load of largest v_c,
#: highest Pe of the fastest velocity at the load of smallest v_c)
PE_RANGE = {"below": (0.005, 0.7), "across": (0.1, 25.0), "above": (0.5, 25.0)}
#: the highest v/v_c of any load (the data's Pe, v τ/a with the shrunk a, stays below model.pe_max = 100)
PE_TOP = 40.0


def _sig(x: float, digits: int = 2) -> float:
    """x rounded to `digits` significant digits (a value a person would write in a config)."""
    if x == 0:
        return 0.0
    return float(f"{x:.{digits - 1}e}")


def _log_uniform(rng, lo, hi):
    return float(np.exp(rng.uniform(np.log(lo), np.log(hi))))


@dataclass
class SetUp:
    """One drawn set-up (SI units in `material`, loads in mN, velocities in mm/s)."""

    seed: int
    regime: str
    mode: str
    R_m: float
    e0_m: float
    E_tilde_Pa: float
    kappa: float
    loads_mN: list
    velocities_mm_s: list
    cavitation_loads_mN: list
    near_vc: bool
    t_min_s: float
    t_max_s: float
    real_config: str = "full"          # real mode: "full" (every key of the synthetic config) or "minimal"
    forced: dict = field(default_factory=dict)   # the draw's arguments other than the seed (FIXED set-ups)
    label: str = ""

    # -- derived ------------------------------------------------------------------------------------
    @property
    def material(self) -> Material:
        return Material(R=self.R_m, e0=self.e0_m, E_tilde=self.E_tilde_Pa, kappa=self.kappa)

    def scales(self):
        return self.material.scales(np.asarray(self.loads_mN, float) * 1e-3)

    def pe_range(self) -> tuple[float, float]:
        """Lowest and highest Pe = τ v/a0 (library's peclet, static a0) over the loads and velocities,
        near-v_c velocities included."""
        sc = self.scales()
        v = np.asarray(self.velocities_mm_s, float) * 1e-3
        pe = np.array([peclet(v, a0, tau) for a0, tau in zip(sc.a0, sc.tau, strict=True)])
        lo, hi = float(pe.min()), float(pe.max())
        if self.near_vc:
            hi = max(hi, 2.0)  # span 2: v_c/2, v_c, 2 v_c
            lo = min(lo, 0.5)
        return lo, hi

    @property
    def id(self) -> str:
        return self.label or f"seed{self.seed}"

    def describe(self) -> str:
        sc = self.scales()
        lo, hi = self.pe_range()
        loads = "/".join(f"{L:g}" for L in self.loads_mN)
        mode = self.mode + ("-" + self.real_config if self.mode == "real" else "")
        v = self.velocities_mm_s
        return (f"[{self.id}] seed={self.seed} {mode} {self.regime}: R={self.R_m * 1e3:g} mm, "
                f"e0={self.e0_m * 1e6:g} µm, Ẽ={self.E_tilde_Pa / 1e6:g} MPa, κ={self.kappa:.2g}, "
                f"loads {loads} mN "
                f"(a0 {sc.a0.min() * 1e6:.0f}-{sc.a0.max() * 1e6:.0f} µm, "
                f"τ {sc.tau.min():.3g}-{sc.tau.max():.3g} s), v {v[0]:g}-{v[-1]:g} mm/s x{len(v)}"
                f"{' +3 near v_c' if self.near_vc else ''} (Pe {lo:.2g}-{hi:.2g}), "
                f"cavitation {self.cavitation_loads_mN or 'none'}")

    def replay(self) -> str:
        """A command that runs this set-up again."""
        if not self.forced:
            return f"POROSLIDE_SETUP_SEED={self.seed} python -m pytest -m slow tests/test_setups.py -k drawn"
        return f"python -m pytest -m slow 'tests/test_setups.py::test_setup[{self.id}]'"

    def recreate(self) -> str:
        args = "".join(f", {k}={v!r}" for k, v in self.forced.items())
        return f"tests.setups.draw({self.seed}{args})"

    # -- configs ------------------------------------------------------------------------------------
    def config(self, benchmarks_key: str = "run") -> dict:
        """The synthetic-mode config file (merged over workflow/config.yaml by --configfile); benchmarks
        off under `benchmarks_key` (``run``; ``enabled`` before it was renamed: `benchmarks_key_of`)."""
        return {
            "synthetic": True,
            "seed": int(self.seed),
            "material": {"R_m": self.R_m, "e0_m": self.e0_m, "E_tilde_Pa": self.E_tilde_Pa,
                         "kappa_m4_per_N_s": self.kappa},
            "loads_mN": list(self.loads_mN),
            "cavitation_loads_mN": list(self.cavitation_loads_mN),
            "velocities_mm_s": list(self.velocities_mm_s),
            "indentation": {"t_min_s": self.t_min_s, "t_max_s": self.t_max_s, "n_times": 22,
                            "noise_a_um": 0.5, "loading_offset_s": 0.0, "fit_offset": False},
            "friction": {"noise_Ft_rel": 0.03, "radii": "scenes", "noise_ab_um": 1.0, "alpha0": 0.0,
                         "near_vc": {"n": 3 if self.near_vc else 0, "span": 2.0}},
            "model": {"pe_max": 100.0, "n_branch": 8, "field_pe": [1.0, 30.0], "field_grid": 21,
                      "rtol": 1.0e-10},
            "replicates": {"n": 2, "seeds_per_job": 2, "noise_a_um": [0.5]},
            "sliding": {"friction": "none", "noise_ab_um": [0.5],
                        "images": {"n": 2, "cameras": [{"photons_full_scale": 2.0e4, "read_noise": 4.0}]}},
            "benchmarks": {benchmarks_key: False, "quick": True, "full": False},
        }

    def real_data_config(self, inputs: dict, benchmarks_key: str = "run") -> dict:
        """The real-data config: the synthetic one with synthetic false and the inputs, or (minimal)
        only what a user must write (set-up, inputs) and the quick settings."""
        c = self.config(benchmarks_key)
        c.update(synthetic=False, inputs=dict(inputs))
        if self.real_config == "minimal":
            for key in ("loads_mN", "velocities_mm_s", "cavitation_loads_mN", "seed"):
                c.pop(key)
            c["material"] = {"R_m": self.R_m, "e0_m": self.e0_m}
            c["friction"].pop("near_vc")
        return c

    def own_values(self) -> set[str]:
        """Texts of this set-up's own values (a paper literal equal to one of them is no leak)."""
        own = {f"{self.R_m * 1e3:g} mm", f"{self.e0_m * 1e6:g} µm", f"{self.E_tilde_Pa / 1e6:g} MPa"}
        own |= {f"{L:g} mN" for L in self.loads_mN + self.cavitation_loads_mN}
        return own


# --- the draw -------------------------------------------------------------------------------------

def _plausible(m: Material, loads_mN) -> bool:
    sc = m.scales(np.asarray(loads_mN, float) * 1e-3)
    return bool((sc.delta_inf <= MAX_STRAIN * m.e0).all() and (sc.a0 >= MIN_A0_OVER_E0 * m.e0).all()
                and (sc.a0 >= A0_UM[0] * 1e-6).all() and (sc.a0 <= A0_UM[1] * 1e-6).all()
                and (sc.a0 < MAX_A0_OVER_R * m.R).all()
                and (sc.tau >= TAU_S[0]).all() and (sc.tau <= TAU_S[1]).all())


def _velocities(rng, m: Material, loads_mN, regime: str, near_vc: bool) -> list[float]:
    sc = m.scales(np.asarray(loads_mN, float) * 1e-3)
    vc = np.asarray(sc.v_c, float) * 1e3  # mm/s
    lo_pe, hi_pe = PE_RANGE[regime]
    if regime == "below":  # every datum below Pe = 1: the fastest below hi_pe v_c of the slowest v_c
        v_lo, v_hi = lo_pe * vc.max() * rng.uniform(0.5, 2.0), hi_pe * vc.min()
    else:  # across, above: the slowest at lo_pe of the smallest v_c, the fastest at hi_pe of the largest
        v_lo, v_hi = lo_pe * vc.min(), min(hi_pe * vc.max() * rng.uniform(0.8, 1.2), PE_TOP * vc.min())
        if regime == "above":
            v_lo = lo_pe * vc.max()
    n = int(rng.integers(4, 8))
    v = sorted({_sig(x) for x in np.geomspace(v_lo, v_hi, n)})
    if regime == "below":
        v = [x for x in v if x < hi_pe * vc.min()]
    return v


def draw(seed: int, *, regime: str | None = None, mode: str | None = None, n_loads: int | None = None,
         real_config: str | None = None, label: str = "", max_tries: int = 20000) -> SetUp:
    """A plausible set-up from `seed` (numpy Generator); the keyword arguments fix what is otherwise drawn."""
    forced = dict(regime=regime, mode=mode, n_loads=n_loads, real_config=real_config)
    forced = {k: v for k, v in forced.items() if v is not None}
    rng = np.random.default_rng(int(seed))
    regime = regime or REGIMES[int(rng.integers(3))]
    mode = mode or MODES[int(rng.integers(2))]
    n_loads = n_loads or int(rng.integers(1, 6))
    real_config = real_config or ("minimal" if rng.random() < 0.5 else "full")
    if regime not in REGIMES or mode not in MODES or not 1 <= n_loads <= 5:
        raise ValueError(f"regime {regime!r}, mode {mode!r}, n_loads {n_loads!r}")
    for _ in range(max_tries):
        R = _sig(_log_uniform(rng, *R_MM) * 1e-3)
        e0 = _sig(_log_uniform(rng, *E0_UM) * 1e-6)
        E = _sig(_log_uniform(rng, *E_MPA) * 1e6)
        kappa = _sig(_log_uniform(rng, *KAPPA))
        if round(R * 1e4) == 259 or round(e0 * 1e7) == 31 or round(E / 1e5) == 430:
            continue  # none of the paper's values (their text on a page would not be a leak)
        loads = sorted({_sig(_log_uniform(rng, *LOADS_MN)) for _ in range(n_loads)})
        loads = [int(L) if float(L).is_integer() else L for L in loads]
        if len(loads) < n_loads or set(loads) & set(PAPER_LOADS_MN):
            continue
        if len(loads) > 1 and min(np.diff(np.log(loads))) < np.log(1.5):
            continue  # distinct loads: at least a factor 1.5 apart
        m = Material(R=R, e0=e0, E_tilde=E, kappa=kappa)
        if not _plausible(m, loads):
            continue
        near = regime == "across"
        v = _velocities(rng, m, loads, regime, near)
        if len(v) < 3 or v[0] < V_MM_S[0] or v[-1] > V_MM_S[1]:
            continue
        # cavitation scene: none (the largest data load) or one load above the data's, itself plausible
        cav = []
        if rng.random() < 0.5:
            c = _sig(max(loads) * rng.uniform(1.3, 2.0))
            c = int(c) if float(c).is_integer() else c
            if c not in PAPER_LOADS_MN and c not in loads and _plausible(m, [c]) and c <= LOADS_MN[1]:
                cav = [c]
        sc = m.scales(np.asarray(loads, float) * 1e-3)
        t_min, t_max = _sig(float(sc.tau.min()) / 50, 1), _sig(float(sc.tau.max()) * 40, 1)
        s = SetUp(seed=int(seed), regime=regime, mode=mode, R_m=R, e0_m=e0, E_tilde_Pa=E, kappa=kappa,
                  loads_mN=loads, velocities_mm_s=v, cavitation_loads_mN=cav, near_vc=near, t_min_s=t_min,
                  t_max_s=t_max, real_config=real_config, forced=forced, label=label)
        if _regime_holds(s):
            return s
    raise RuntimeError(f"no plausible set-up in {max_tries} draws (seed {seed}, {forced})")


def _regime_holds(s: SetUp) -> bool:
    sc = s.scales()
    v = np.asarray(s.velocities_mm_s, float) * 1e-3
    pe = np.array([peclet(v, a0, tau) for a0, tau in zip(sc.a0, sc.tau, strict=True)])  # loads x velocities
    if s.regime == "below":
        return bool(pe.max() < 0.75)
    if s.regime == "across":  # every load spans the peak (≈ 1.7 v_c)
        return bool((pe.min(axis=1) <= 0.15).all() and (pe.max(axis=1) >= 10).all())
    return bool((pe > 1).mean() >= 0.7 and pe.max() >= 10)


#: The names of a real-data run's input files: names a shell would mangle (spaces, quotes, $(...),
#: backticks, ;, &, ( and non-ASCII). tests/test_bad_input.py checks that they reach every figure
#: intact and that no injected command ran (no QA_INJECTED file appears).
REAL_INPUTS = {"indentation": "inputs/my data 'v1' \"final\"; (copy) $(touch QA_INJECTED) ü.csv",
               "friction": "inputs/fric tion `touch QA_INJECTED2` & ; ( é.csv"}

#: The set-ups every slow run checks: synthetic across the peak on three loads other than the paper's;
#: real data all below Pe = 1 with a user's minimal config; real data mostly above Pe = 1 on five loads;
#: synthetic on one load.
FIXED = [
    draw(101, regime="across", mode="synthetic", n_loads=3, label="synthetic-across-3loads"),
    draw(202, regime="below", mode="real", n_loads=3, real_config="minimal", label="real-below-minimal"),
    draw(303, regime="above", mode="real", n_loads=5, real_config="full", label="real-above-5loads"),
    draw(404, regime="across", mode="synthetic", n_loads=1, label="synthetic-1load"),
]


#: The set-up of tests/conftest.py's ``small_build`` (with the run-size settings of tests/configs/small.yaml):
#: test_setups checks that build instead of making its own.
SMALL_BUILD = FIXED[0]

#: The set-up of tests/conftest.py's ``real_build`` and ``other_run`` (a real-data build, its Snakemake
#: report too, read by test_figures_follow_data, test_bad_input, test_explorer and test_workflow):
#: test_setups checks that build instead of making its own.
REAL_BUILD = FIXED[2]


def commit_seeds(n: int = 2) -> list[int]:
    """`n` seeds: from POROSLIDE_SETUP_SEED (comma-separated, to replay), else from the git commit hash."""
    env = os.environ.get("POROSLIDE_SETUP_SEED")
    if env:
        return [int(s) for s in env.replace(" ", "").split(",") if s]
    try:
        head = subprocess.run(["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True, text=True,
                              check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        head = "0" * 40
    return [int(head[8 * i:8 * i + 8], 16) % 1_000_000 for i in range(n)]


def drawn_per_commit(n: int = 2) -> list[SetUp]:
    """`n` set-ups drawn from seeds of the current commit (or POROSLIDE_SETUP_SEED)."""
    return [draw(s) for s in commit_seeds(n)]


# --- running a set-up ---------------------------------------------------------------------------

@dataclass
class Run:
    """A finished (or failed) workflow run of a set-up in `path`."""

    setup: SetUp
    path: Path
    config: dict                     # the config file the analysis ran with (as the user wrote it)
    rc: int = 0
    failed_step: str = ""
    log: str = ""
    seconds: float = 0.0
    merged: dict = field(default_factory=dict)   # that config merged over workflow/config.yaml

    @property
    def real(self) -> bool:
        return not self.config["synthetic"]

    def save(self) -> None:
        """Write the run's record to <path>/setup_run.json (so that the checks can be run again later)."""
        from dataclasses import asdict

        rec = {k: v for k, v in asdict(self).items() if k != "path"}
        (self.path / "setup_run.json").write_text(json.dumps(rec, indent=1, ensure_ascii=False))

    @classmethod
    def load(cls, path) -> Run:
        rec = json.loads((Path(path) / "setup_run.json").read_text())
        return cls(setup=SetUp(**rec.pop("setup")), path=Path(path), **rec)

    @classmethod
    def of_build(cls, setup: SetUp, path, config: dict) -> Run:
        """The record of a finished synthetic build of `setup` made elsewhere with `config` (the config
        file it ran with): tests/conftest.py's ``small_build``. (A build made by `run`, such as
        conftest's ``other_run``, has its record: `load`.)"""
        merged = merge(yaml.safe_load((Path(path) / "workflow" / "config.yaml").read_text()), config)
        return cls(setup=setup, path=Path(path), config=config, merged=merged)

    def friction_csv(self) -> Path:
        return self.path / (self.config["inputs"]["friction"] if self.real else "data_synthetic/friction.csv")

    def indentation_csv(self) -> Path:
        name = self.config["inputs"]["indentation"] if self.real else "data_synthetic/indentation.csv"
        return self.path / name


def _snakemake(cwd: Path, *args, timeout=1800):
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", MPLBACKEND="Agg")
    return subprocess.run([sys.executable, "-m", "snakemake", *args], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=timeout)


def _failure(p, cwd: Path) -> tuple[str, str]:
    """The failed step(s) ("rule <name>", or "snakemake" when no rule ran) and one line of the error of
    each: the last exception line of the rule's log, else the first error line of snakemake's output."""
    text = p.stdout + "\n" + p.stderr
    rule = re.findall(r"Error in rule (\w+):", text)
    found = {}
    for name, block in re.findall(r"Error in rule (\w+):(.*?)(?=Error in rule |\Z)", text, flags=re.S):
        for log in re.findall(r"log: (\S+\.log)", block):
            f = cwd / log
            lines = [ln.strip() for ln in f.read_text(errors="replace").splitlines()
                     if re.match(r"\s*[\w.]*(Error|Exception)\b:?", ln)] if f.is_file() else []
            if lines:
                found.setdefault(name, lines[-1][:300])
    if found:
        return ", ".join(f"rule {n}" for n in found), "; ".join(f"{n}: {e}" for n, e in found.items())
    lines = [ln.strip() for ln in text.splitlines() if ln.strip()]
    first = re.compile(r"([\w.]*Error|[\w.]*Exception|config:|input error|output error)")
    err = next((ln for ln in lines if first.match(ln)), "")
    if rule and not err:
        err = next((ln for ln in lines if "Error" in ln or "error" in ln), "")
    return (f"rule {rule[0]}" if rule else "snakemake"), (err or (lines[-1] if lines else ""))[:300]


def benchmarks_key_of(source: Path) -> str:
    """The config key that switches the benchmarks off in `source`'s schema: ``run`` (``enabled`` in
    older trees)."""
    schema = yaml.safe_load((Path(source) / "workflow" / "schemas" / "config.schema.yaml").read_text())
    props = schema["properties"]["benchmarks"]["properties"]
    return "run" if "run" in props else "enabled"


def merge(base: dict, over: dict) -> dict:
    """`over` merged into a copy of `base`, nested blocks key by key (as ``snakemake --configfile``
    merges a config file over workflow/config.yaml)."""
    out = copy.deepcopy(base)
    for k, v in over.items():
        both = isinstance(v, dict) and isinstance(out.get(k), dict)
        out[k] = merge(out[k], v) if both else copy.deepcopy(v)
    return out


def run(setup: SetUp, cwd: Path, *, source: Path = ROOT, jobs: int = 2) -> Run:
    """Build the whole workflow (every notebook page; the report too in real-data mode) for `setup` in
    the scratch folder `cwd` (a copy of `source`'s workflow files, never its outputs)."""
    cwd = Path(cwd)
    cwd.mkdir(parents=True, exist_ok=True)
    for name in TREE:
        src = Path(source) / name
        (shutil.copytree if src.is_dir() else shutil.copy)(src, cwd / name)
    (cwd / "data_synthetic").mkdir(exist_ok=True)
    t0 = time.monotonic()
    key = benchmarks_key_of(cwd)
    synth = setup.config(key)
    (cwd / "setup.yaml").write_text(yaml.safe_dump(synth, allow_unicode=True))
    config = synth
    if setup.mode == "real":
        p = _snakemake(cwd, f"-j{jobs}", "data_synthetic/indentation.csv", "data_synthetic/friction.csv",
                       "--configfile", "setup.yaml")
        if p.returncode:
            step, err = _failure(p, cwd)
            out = Run(setup, cwd, synth, p.returncode, f"generate: {step}", err, time.monotonic() - t0)
            out.save()
            return out
        inputs = dict(REAL_INPUTS)
        (cwd / "inputs").mkdir()
        for kind in ("indentation", "friction"):
            shutil.move(cwd / "data_synthetic" / f"{kind}.csv", cwd / inputs[kind])
        (cwd / "data_synthetic" / "truth.json").unlink()
        config = setup.real_data_config(inputs, key)
        (cwd / "setup_real.yaml").write_text(yaml.safe_dump(config, allow_unicode=True))
    configfile = "setup_real.yaml" if setup.mode == "real" else "setup.yaml"
    merged = merge(yaml.safe_load((cwd / "workflow" / "config.yaml").read_text()), config)
    # --keep-going: a failed rule leaves the pages that do not need it built (and checked)
    p = _snakemake(cwd, f"-j{jobs}", "--keep-going", "--configfile", configfile)
    out = Run(setup, cwd, config, p.returncode, merged=merged)
    if p.returncode:
        out.failed_step, out.log = _failure(p, cwd)
    out.seconds = time.monotonic() - t0
    out.save()
    return out


# --- checks ---------------------------------------------------------------------------------------

#: block elements whose text is one paragraph of a page (leaves only: a <li> holding a <p> is the <p>)
_BLOCKS = ["p", "li", "h1", "h2", "h3", "h4", "h5", "h6", "pre", "figcaption", "caption", "summary", "dt",
           "dd"]


@dataclass
class Page:
    """One HTML page of a run: its paragraphs (text of each leaf block), its tables (header -> cells
    per row) and its output cells' texts."""

    name: str
    blocks: list
    tables: list
    outputs: list

    def sentences(self, *, unlabelled: bool = False):
        """(sentence, its paragraph) pairs; `unlabelled`: without a leading label such as "What differs
        from the paper:" (whose words are about the sentence, not in it)."""
        for b in self.blocks:
            for s in re.split(r"(?<=[.!?;])\s+(?=[A-Z\u0391-\u03a9])", b):
                if unlabelled:
                    s = re.sub(r"^(What differs from the paper|What it shows|Data|Differences from the paper|"
                               r"Comparison with the paper)\s*[.:]\s*", "", s)
                yield s, b

    def text(self) -> str:
        return " ".join(self.blocks)


def _clean(t: str) -> str:
    return re.sub(r"\s+", " ", t).strip()


def read_page(path: Path) -> Page:
    from htmlcheck import soup

    doc = soup(Path(path).read_text(errors="replace"))
    for tag in doc(["script", "style"]):
        tag.decompose()
    tables = []
    for table in doc.find_all("table"):
        rows = [[_clean(c.get_text(" ")) for c in tr.find_all(["th", "td"])] for tr in table.find_all("tr")]
        rows = [r for r in rows if r]
        if rows:
            tables.append(rows)
        table.extract()
    outputs = [_clean(o.get_text(" ")) for o in doc.select(".jp-OutputArea-output, .output_subarea")]
    blocks = []
    for b in doc.find_all(_BLOCKS):
        if not b.find(_BLOCKS):
            blocks.append(_clean(b.get_text(" ")))
            b.extract()
    # text outside any paragraph or table (a bare <div> or <span> output): one block per line
    blocks += [_clean(line) for line in doc.get_text("\n").splitlines()]
    return Page(Path(path).stem, [b for b in blocks if b], tables, outputs)


def _pages(r: Run) -> list[Page]:
    """Every HTML page of the run (notebooks, then the report)."""
    if str(Path(__file__).parent) not in sys.path:
        sys.path.insert(0, str(Path(__file__).parent))
    files = sorted((r.path / "results" / "notebooks").glob("*.html")) + \
        sorted((r.path / "results" / "report").glob("*.html"))
    return [read_page(f) for f in files]


def _columns(rows: list) -> list[tuple[str, list]]:
    """A table's columns: (header, [cell per body row]), the header row being the first."""
    head, body = rows[0], rows[1:]
    return [(h, [row[k] if k < len(row) else "" for row in body]) for k, h in enumerate(head)]


def _number(cell: str):
    """The number a cell shows (× 10⁻ⁿ notation too), or None."""
    sup = str.maketrans("⁻⁰¹²³⁴⁵⁶⁷⁸⁹", "-0123456789")
    c = cell.replace("−", "-").replace(",", "").strip()
    m = re.fullmatch(r"(-?\d+(?:\.\d*)?)(?:\s*×\s*10([⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+))?", c)
    if not m:
        return None
    x = float(m.group(1))
    return x * 10 ** int(m.group(2).translate(sup)) if m.group(2) else x


def _notebook_names(r: Run) -> list[str]:
    return sorted(p.stem for p in (r.path / "notebooks").glob("fig*.py"))


def _excerpt(text: str, m: re.Match, width: int = 60) -> str:
    return repr(text[max(0, m.start() - width):m.end() + width])


#: a sentence that says it is about the paper (its values are then no leak)
_ABOUT_PAPER = re.compile(r"paper|delavoipi|langmuir|\bref\.", re.I)
#: a paragraph that quotes the paper
_QUOTES_PAPER = re.compile(r"^(the )?paper's caption|^paper:|^in the paper", re.I)


def check_build(r: Run) -> list[str]:
    """(a) snakemake finished and every notebook's HTML page exists."""
    out = []
    if r.rc:
        out.append(f"build failed ({r.failed_step}): {r.log}")
        if not (r.path / "results").is_dir():
            return out  # no job ran (a config or input error): nothing else to list
    for name in _notebook_names(r):
        if not (r.path / f"results/notebooks/{name}.html").is_file():
            out.append(f"missing results/notebooks/{name}.html")
    return out


#: the paper's set-up as a page prints it: a regular expression per value (the number as a whole)
PAPER_LITERALS = {
    f"{paper.R * 1e3:g} mm": r"(?<![\d.])25\.9\s*mm",
    f"{paper.E0 * 1e6:g} µm": r"(?<![\d.])3\.10?\s*[µμu]m",
    f"{paper.E_TILDE / 1e6:g} MPa": r"(?<![\d.])43(\.0+)?\s*MPa",
    "5.5e-18 m⁴/(N s)": r"(?<![\d.])5\.5\s*(×\s*10⁻¹⁸|e-18)",
    **{f"{L} mN": rf"(?<![\d.]){L}(\.0+)?\s*mN\b" for L in PAPER_LOADS_MN},
    **{f"{L / 1000:g} N": rf"(?<![\d.]){L / 1000:g}\s*N\b(?!\s*[/·])" for L in PAPER_LOADS_MN},
}


def check_paper_literals(r: Run) -> list[str]:
    """(b) no value of the paper's set-up (R, e0, Ẽ, κ, loads, cavitation loads) on a page, unless it
    is the run's own. A sentence that says it is about the paper (names "paper", "Delavoipière", a ref.)
    and a paragraph that quotes the paper's caption are left out; in a table, a load column (header in
    mN, no "paper" in it) must not list a paper load the run does not have."""
    own = r.setup.own_values()
    if r.real and r.setup.real_config == "minimal":
        own -= {f"{L:g} mN" for L in r.setup.cavitation_loads_mN}  # not in the user's config
    out = []
    for page in _pages(r):
        seen = set()
        for sentence, block in page.sentences():
            if _ABOUT_PAPER.search(sentence) or _QUOTES_PAPER.search(block):
                continue
            for literal, pattern in PAPER_LITERALS.items():
                if literal in own or literal.replace(" N", "000 mN") in own or literal in seen:
                    continue
                m = re.search(pattern, sentence)
                if m:
                    seen.add(literal)
                    out.append(f"{page.name}: the paper's {literal} on this set-up's page: "
                               f"{_excerpt(sentence, m)}")
        own_loads = {round(float(x), 6) for x in r.setup.loads_mN}
        for rows in page.tables:
            for head, cells in _columns(rows):
                if ("mN" not in head or "paper" in head.lower()
                        or not re.search(r"load|\bFn?\b|\bF_?n\b", head, re.I)):
                    continue
                bad = sorted({x for x in map(_number, cells) if x is not None and round(x) in PAPER_LOADS_MN
                              and round(x, 6) not in own_loads})
                if bad:
                    out.append(f"{page.name}: table column {head!r} lists the paper's load(s) "
                               f"{', '.join(f'{x:g}' for x in bad)} mN, not this run's")
    return out


def check_axes(r: Run) -> list[str]:
    """(c) every data point inside its axes (results/figures/*.axes.json n_outside == 0)."""
    out = []
    for name in _notebook_names(r):
        f = r.path / f"results/figures/{name}.axes.json"
        if not f.is_file():
            out.append(f"{name}: no axes record")
            continue
        for ax in json.loads(f.read_text()):
            if ax.get("n_outside", 0):
                out.append(f"{name} [{ax.get('label')}]: {ax['n_outside']} of {ax['n_points']} points "
                           f"outside xlim {_fmt(ax['xlim'])} ylim {_fmt(ax['ylim'])} "
                           f"(data x {_fmt(ax['x_range'])} y {_fmt(ax['y_range'])})")
    return out


def _fmt(pair) -> str:
    return "[" + ", ".join(f"{x:.3g}" for x in pair) + "]"


#: key of an axes record: how many data points a legend box covers (poroslide.pipeline.figures.extent)
LEGEND_KEY = "legend_overlaps"


def check_legends(r: Run) -> tuple[list[str], list[str]]:
    """(d) no legend box over a data point: the axes records' `legend_overlaps` (an int per axes).
    Returns (problems, axes without the key)."""
    out, absent = [], []
    for name in _notebook_names(r):
        f = r.path / f"results/figures/{name}.axes.json"
        if not f.is_file():
            continue
        for ax in json.loads(f.read_text()):
            if LEGEND_KEY not in ax:
                absent.append(f"{name} [{ax.get('label')}]")
            elif int(ax[LEGEND_KEY]):
                out.append(f"{name} [{ax.get('label')}]: the legend covers {ax[LEGEND_KEY]} data point(s)")
    return out, absent


DEBUG_PATTERNS = {
    "a printed raw dict": re.compile(r"\{\s*['\"][A-Za-z_][\w ]*['\"]\s*:"),
    "a printed raw list of floats": re.compile(r"\[\s*-?\d+\.\d{4,}(e[-+]?\d+)?\s*,\s*-?\d"),
    "a numpy repr": re.compile(r"\b(array|np\.float64|np\.int64|dtype)\("),
    "± 0.00": re.compile(r"±\s*0(\.0+)?(?![\d.])"),
}
_NUMBER = re.compile(r"(?<![\w.])-?\d*\.\d+(?:e[-+]?\d+)?(?![\w.])|(?<![\w.])-?\d+\.(?![\w.])")


def long_numbers(text: str) -> list[str]:
    """Numbers in `text` printed with too many digits: >= 7 significant digits or >= 8 decimals
    (0.009674567, 2.7754321e-19); integers (a seed) are left alone."""
    out = []
    for m in _NUMBER.finditer(text):
        num = m.group().lstrip("-")
        mant = num.split("e")[0]
        decimals = len(mant.split(".")[1]) if "." in mant else 0
        sig = len(mant.replace(".", "").lstrip("0"))
        if sig >= 7 or decimals >= 8:
            out.append(m.group())
    return out


#: An exception quoted as raised ("ValueError: pe must be <= 1e+12, got 2000000000000.0"), as the hard
#: cases' table shows each: its numbers are the values given, not numbers the page prints.
_QUOTED_EXCEPTION = re.compile(r"\b[A-Z]\w*(?:Error|Exception): [^\n|]*")


def check_debug_output(r: Run) -> list[str]:
    """(e) no debug output on a page: printed dicts ({'xlim': [ ...), lists of floats, numpy reprs, an
    output cell that is just [] (or {} or None), "± 0.00", numbers with >= 7 significant digits or >= 8
    decimals in prose, tables or the figures' axes titles (outside an exception quoted as raised), and no
    table that repeats a row."""
    out = []
    for page in _pages(r):
        for t in page.outputs:
            if t in ("[]", "{}", "None", "()", "[ ]", "''", "nan"):
                out.append(f"{page.name}: an output cell that is just {t}")
            elif re.match(r"<(matplotlib|Figure|Axes)|Text\(|\[<matplotlib|<Figure size", t):
                out.append(f"{page.name}: an output cell shows a Python repr {t[:60]!r}")
        text = page.text()
        for what, pat in DEBUG_PATTERNS.items():
            m = pat.search(text)
            if m:
                out.append(f"{page.name}: {what}: {_excerpt(text, m, 50)}")
        cells = [_QUOTED_EXCEPTION.sub(" ", c) for rows in page.tables for row in rows for c in row]
        longs = long_numbers(_QUOTED_EXCEPTION.sub(" ", text)) + [x for c in cells for x in long_numbers(c)]
        if longs:
            out.append(f"{page.name}: number(s) with too many digits: {', '.join(longs[:4])}")
        for rows in page.tables:
            body = [tuple(row) for row in rows[1:]]
            dup = sorted({row for row in body if body.count(row) > 1})
            if dup:
                out.append(f"{page.name}: a table repeats the row {' | '.join(dup[0])!r}")
    for name in _notebook_names(r):
        f = r.path / f"results/figures/{name}.axes.json"
        if f.is_file():
            for ax in json.loads(f.read_text()):
                longs = long_numbers(str(ax.get("label", "")))
                if longs:
                    out.append(f"{name}: an axes title with too many digits: {ax['label']!r}")
    return out


def _friction(r: Run):
    import pandas as pd

    return pd.read_csv(r.friction_csv())


def _largest_step(values, sign: int, tol) -> float:
    """The largest step of `values` against the direction `sign` (+1: rising), beyond `tol` (0: none)."""
    d = -sign * np.diff(np.asarray(values, float)) - np.asarray(tol, float)[1:]
    return float(max(d.max(initial=0.0), 0.0))


#: a sentence that is about the model, not the data
_ABOUT_MODEL = re.compile(r"\bmodel\b|branch|computed|calculat|predict|would|in theory", re.I)
_ABOUT_DATA = re.compile(r"\bdata\b|measured|dataset|points", re.I)
_NEGATED_PEAK = re.compile(r"\bno (friction )?(peak|maximum)|\bnone\b|without (a )?(peak|maximum)|\bnot\b|"
                           r"\bif\b|\bwhere\b.*\b(reach|cover|sample|ha(ve|s) one)|"
                           r"inside (their|its|the) range|beyond|outside|\bbelow the peak", re.I)
_NUM = r"(-?\d+(?:\.\d+)?(?:e[-+]?\d+)?)"
_UNIT = r"([^\s\d.,;:()]+)?"
_RANGE = re.compile(rf"from {_NUM}\s*{_UNIT} to {_NUM}\s*{_UNIT}")
_ZETA_MONOTONE = re.compile(r"(ζ|zeta|asymmetry|b/a)\b[^.;]{0,80}?\b(falls|decreases|rises|increases|is) "
                            r"(monotonically|monotone)")
_N_LOADS = re.compile(r"\b(two|three|four|five|six|\d+) (applied |normal |data )*loads\b")
_WORDS = {"two": 2, "three": 3, "four": 4, "five": 5, "six": 6}
_SYNTHETIC = re.compile(r"drawn from (this project's|the) model|synthetic|the truth\b|"
                        r"true (value|parameter|material|Ẽ|κ)", re.I)
#: mentions of synthetic mode that do not describe the data as synthetic: the config key, a path, the
#: other mode named as such ("in synthetic mode"), or one of two alternatives ("the pixel, or 3σ of the
#: synthetic noise")
_NOT_SYNTHETIC = re.compile(r"\S*data_synthetic\S*|\bsynthetic\s*:\s*(false|true)\b|\bin synthetic mode\b|"
                            r"synthetic[- ]mode only|\bor\b[^.;]{0,60}?\bsynthetic\b", re.I)
_A_BOUND = re.compile(r"a\s*/\s*a[0₀]\s*(?:≥|>=|>|≳|above|of at least|at least|no lower than|bound(?: of)?)"
                      r"\s*(?:≈\s*)?(\d+(?:\.\d+)?)")
_A_BOUND_RANGE = re.compile(r"a\s*/\s*a[0₀]\s*(?:≈|=|between|from)?\s*(\d+(?:\.\d+)?)\s*(?:–|-|and|to)\s*"
                            r"(\d+(?:\.\d+)?)")


@dataclass
class _Data:
    """What the claims are checked against: per load, the friction data sorted by velocity (with
    ζ = b/a), whether Ft has an interior maximum, and the resolution of ζ at each point."""

    by_load: dict
    peak: dict
    tol: dict


def _data(r: Run) -> _Data:
    fr = _friction(r).sort_values(["load_mN", "v_mm_s"])
    fr["zeta"] = fr.b_um / fr.a_um
    fc = r.merged.get("friction", {})
    if not r.real and fc.get("radii") == "noise":
        res_um = 3 * fc.get("noise_ab_um", 1.0)  # as the figure's own zeta_trend: 3 sigma of the noise
    else:
        res_um = r.merged.get("scenes", {}).get("pixel_um", 2.0)  # the image pixel
    by_load = {float(L): g for L, g in fr.groupby("load_mN")}
    peak = {L: len(g) >= 3 and 0 < int(np.argmax(g.Ft_mN.to_numpy())) < len(g) - 1
            for L, g in by_load.items()}
    tol = {L: (1 + g.zeta.to_numpy()) * res_um / g.a_um.to_numpy() for L, g in by_load.items()}
    return _Data(by_load, peak, tol)


def _about_paper(sentence: str, block: str) -> bool:
    return bool(_ABOUT_PAPER.search(sentence) or _QUOTES_PAPER.search(block))


def _claim_range(sentence, block, d) -> list[str]:
    return [f"a range with equal ends: {_excerpt(sentence, m, 40)}" for m in _RANGE.finditer(sentence)
            if m.group(1) == m.group(3) and (m.group(2) or "") == (m.group(4) or "")]


def _clauses(sentence):
    """(start, end) of the clauses of `sentence`, split at 'whereas', 'while' and ';'."""
    cuts = [0] + [m.end() for m in re.finditer(r" whereas | while |;", sentence)] + [len(sentence) + 1]
    return list(zip(cuts[:-1], cuts[1:], strict=True))


def _claim_zeta(sentence, block, d) -> list[str]:
    m = _ZETA_MONOTONE.search(sentence)
    if not m:
        return []
    # the clause that says it ("the model's ζ decreases …, whereas …; … these data show"): about the model?
    clause = next(c for c in _clauses(sentence) if c[0] <= m.start() < c[1])
    said = sentence[clause[0]:clause[1]]
    if _ABOUT_MODEL.search(said) and not _ABOUT_DATA.search(said):
        return []
    if _ABOUT_PAPER.search(said) or re.search(r"\bnot\b|\bonly when\b|\bif\b", sentence[clause[0]:m.end()]):
        return []
    sign = +1 if m.group(2) in ("rises", "increases") else -1
    bad = {L: _largest_step(g.zeta, sign, d.tol[L]) for L, g in d.by_load.items()}
    bad = ", ".join(f"{L:g} mN (by {x:.2g})" for L, x in bad.items() if x > 0)
    return [f"says ζ {m.group(2)} monotonically, but ζ = b/a of the data moves the other way beyond the "
            f"resolution at {bad}: {_excerpt(sentence, m, 50)}"] if bad else []


def _claim_peak(sentence, block, d) -> list[str]:
    if any(d.peak.values()):
        return []
    m = re.search(r"\b(peak|peaks|maximum of (the )?friction|friction maximum)\b", sentence)
    if not m or _about_paper(sentence, block) or "results/" in sentence or _ABOUT_MODEL.search(sentence) \
            or _NEGATED_PEAK.search(sentence):
        return []
    return [f"speaks of the friction peak(s), but Ft has no interior maximum at any load: "
            f"{_excerpt(sentence, m, 60)}"]


def _claim_loads(sentence, block, d) -> list[str]:
    if _about_paper(sentence, block):
        return []
    out = []
    m = _N_LOADS.search(sentence)
    if m and _WORDS.get(m.group(1), int(m.group(1)) if m.group(1).isdigit() else 0) != len(d.by_load):
        out.append(f"speaks of {m.group(1)} loads, the data have {len(d.by_load)}: "
                   f"{_excerpt(sentence, m, 40)}")
    m = re.search(r"\bcollapse", sentence)
    if m and len(d.by_load) == 1 and re.search(r"\bloads\b", sentence):
        out.append(f"speaks of a collapse of the loads, the data have one load: {_excerpt(sentence, m, 60)}")
    return out


def _claim_bound(sentence, block, d) -> list[str]:
    found = [m for m in _A_BOUND.finditer(sentence) if float(m.group(1)) > 1.0]
    if "bound" in sentence:
        found += [m for m in _A_BOUND_RANGE.finditer(sentence) if float(m.group(1)) > 1.0]
    return [f"a lower bound of a/a0 above 1: {_excerpt(sentence, m, 40)}" for m in found]


def _claim_tables(page: Page, d: _Data) -> list[str]:
    """Table columns: an incompressible bound on a/a0 above 1; a peak given at a load whose Ft has no
    interior maximum."""
    out = []
    for rows in page.tables:
        cols = dict(_columns(rows))
        loads = next((cells for h, cells in cols.items() if re.match(r"(load|Fₙ|Fn)\b.*mN", h)), None)
        for head, cells in cols.items():
            low = head.lower()
            if ("incompressible" in low or "bound" in low) and "a/a" in low:
                big = [x for x in map(_number, cells) if x is not None and x > 1.0]
                if big:
                    out.append(f"table column {head!r}: a lower bound of a/a0 above 1 ({big[0]:g})")
            if loads and "peak" in low and "paper" not in low and "located" not in low:
                bad = [(_number(L), c) for L, c in zip(loads, cells, strict=True)
                       if not d.peak.get(_number(L), True) and _number(c) is not None]
                if bad:
                    out.append(f"table column {head!r} gives {bad[0][1]} at {bad[0][0]:g} mN, where Ft has "
                               f"no interior maximum")
    return out


#: the sentence-level claim checks: (sentence, its paragraph, the data) -> problems; at most one
#: problem per check and page is reported (the first), with the count of the others
_SENTENCE_CLAIMS = (_claim_range, _claim_zeta, _claim_peak, _claim_loads, _claim_bound)


def check_claims(r: Run) -> list[str]:
    """(f) sentences that state a property of the data agree with the data: a range "from X to X" with
    equal ends; "ζ falls/rises monotonically" of the data against the friction CSV's b/a per load
    (steps within the radii's resolution, (1 + ζ)·res/a, allowed); a friction peak spoken of (or a
    table's peak column filled) where Ft has no interior maximum; synthetic-mode wording on a
    real-data page; a lower bound of a/a0 above 1; a number of loads that is not the data's, and a
    collapse of the loads with one load."""
    try:
        d = _data(r)
    except Exception as exc:  # noqa: BLE001
        return [f"friction data unreadable: {exc}"]
    out = []
    for page in _pages(r):
        found = {check: [] for check in _SENTENCE_CLAIMS}
        synthetic = []
        for sentence, block in page.sentences(unlabelled=True):
            for check in _SENTENCE_CLAIMS:
                found[check] += check(sentence, block, d)
            m = _SYNTHETIC.search(_NOT_SYNTHETIC.sub(" ", sentence)) if r.real else None
            if m:
                synthetic.append(_excerpt(sentence, m, 60))
        for problems_ in found.values():
            if problems_:
                more = f" (and {len(problems_) - 1} more)" if len(problems_) > 1 else ""
                out.append(f"{page.name}: {problems_[0]}{more}")
        if synthetic:
            out.append(f"{page.name}: synthetic-mode wording on a real-data page "
                       f"({len(synthetic)} sentence(s)), e.g. {synthetic[0]}")
        out += [f"{page.name}: {p}" for p in _claim_tables(page, d)]
    return out


def check_scenes(r: Run) -> list[str]:
    """(g) the scenes' loads and velocities are the friction data's (both modes): Fig. 4's and the
    inset's the largest data load at one of its velocities; Fig. 3's cavitation scene at a data
    velocity and at a data load or one of the cavitation loads the user's own config names."""
    out = []
    try:
        fr = _friction(r)
    except Exception as exc:  # noqa: BLE001
        return [f"friction data unreadable: {exc}"]
    loads = set(np.round(fr.load_mN, 9))
    v_all = set(np.round(fr.v_mm_s, 12))
    own_cav = set(r.config.get("cavitation_loads_mN", []))
    for role in ("cavitation", "contact_low", "contact_high", "shape_inset"):
        f = r.path / f"results/scenes/{role}.npz"
        if not f.is_file():
            out.append(f"no scene {role}")
            continue
        z = np.load(f)
        L, v = float(z["load_mN"]), float(z["v_mm_s"])
        allowed = loads | own_cav if role == "cavitation" else loads
        if round(L, 9) not in allowed:
            out.append(f"scene {role} at {L:g} mN: not a load of the data ({sorted(loads)}) "
                       f"{'nor of the config' if role == 'cavitation' else ''}".rstrip())
        if round(v, 12) not in v_all:
            out.append(f"scene {role} at {v:g} mm/s: not a velocity of the data")
    return out


def check_real_mode_products(r: Run) -> list[str]:
    """(h) real-data mode: no results/fit/sliding_paper.csv (the paper's peaks), no benchmark tables
    (benchmarks off), and the report page results/report/report.html."""
    if not r.real:
        return []
    out = []
    if (r.path / "results/fit/sliding_paper.csv").exists():
        out.append("real-data run wrote results/fit/sliding_paper.csv (the paper's peaks, not this data)")
    bench = sorted(p.name for p in (r.path / "results/benchmarks").glob("*.csv"))
    if bench:
        out.append(f"benchmarks off, but results/benchmarks/ has {', '.join(bench)}")
    if not (r.path / "results/report/report.html").is_file():
        out.append("real-data run has no results/report/report.html")
    return out


#: the explorer page's size budget (self-contained: script, style, data and the shipped branch)
EXPLORER_MAX_BYTES = 300_000


def explorer_data(page: Path) -> dict:
    """The JSON an explorer page embeds (its script#explorer-data)."""
    m = re.search(r'<script type="application/json" id="explorer-data">(.*?)</script>', page.read_text(),
                  flags=re.S)
    if m is None:
        raise ValueError(f"{page}: no script#explorer-data")
    return json.loads(m.group(1))  # "<\/" (how the page escapes "</") is JSON for "</"


def check_explorer(r: Run) -> list[str]:
    """(i) results/explorer/index.html: within its size budget, opened with this run's set-up (R, e0, the
    friction data's loads and velocity range) and material (the one the data were drawn from, or in
    real-data mode the fitted one), linked from the report when there is one."""
    page = r.path / "results/explorer/index.html"
    if not page.is_file():
        return ["no results/explorer/index.html"]
    out = []
    if page.stat().st_size > EXPLORER_MAX_BYTES:
        out.append(f"explorer page is {page.stat().st_size} bytes, over {EXPLORER_MAX_BYTES}")
    d = explorer_data(page)["defaults"]
    friction = _friction(r)
    fit = json.loads((r.path / "results/fit/material.json").read_text())
    gel = fit if r.real else {"E_tilde_Pa": r.setup.E_tilde_Pa, "kappa_m4_per_N_s": r.setup.kappa}
    loads = [L * 1e-3 for L in sorted(set(friction.load_mN))]
    want = {"R_m": r.setup.R_m, "e0_m": r.setup.e0_m, "E_tilde_Pa": gel["E_tilde_Pa"],
            "kappa_m4_per_N_s": gel["kappa_m4_per_N_s"], "Fn_N": loads}
    for key, value in want.items():
        got = d.get(key)
        if not np.allclose(np.asarray(got, float), np.asarray(value, float), rtol=1e-12, atol=0):
            out.append(f"explorer page opens with {key} = {got!r}, the run's is {value!r}")
    # its velocities: the data's, and 0.1 to 100 v_c of every load within the branch (v/v_c <= 5e4)
    v_c = Material(R=r.setup.R_m, e0=r.setup.e0_m, E_tilde=gel["E_tilde_Pa"],
                   kappa=gel["kappa_m4_per_N_s"]).scales(np.asarray(loads)).v_c
    cap = 5e4 * float(v_c.min())
    need = (min(float(friction.v_mm_s.min()) * 1e-3, 0.1 * float(v_c.min())),
            min(max(float(friction.v_mm_s.max()) * 1e-3, 100 * float(v_c.max())), cap))
    if not (d["v_min_m_s"] <= need[0] * (1 + 1e-12) and need[1] * (1 - 1e-12) <= d["v_max_m_s"] <= cap):
        out.append(f"explorer page's velocities {d['v_min_m_s']:.3g}-{d['v_max_m_s']:.3g} m/s do not cover "
                   f"the data's and 0.1-100 v_c ({need[0]:.3g}-{need[1]:.3g} m/s)")
    report = r.path / "results/report/report.html"
    if report.is_file() and 'href="../explorer/index.html"' not in report.read_text():
        out.append("the report does not link to ../explorer/index.html")
    return out


CHECKS = (check_build, check_paper_literals, check_axes, check_debug_output, check_claims, check_scenes,
          check_real_mode_products, check_explorer)


def problems(r: Run) -> tuple[list[str], list[str]]:
    """Every problem of a finished run (one line each), and what could not be checked."""
    if str(Path(__file__).parent) not in sys.path:
        sys.path.insert(0, str(Path(__file__).parent))
    found, unchecked = [], []
    if r.rc and not (r.path / "results").is_dir():
        return check_build(r), ["nothing else: no job ran"]
    for check in CHECKS:
        try:
            found += check(r)
        except Exception as exc:  # noqa: BLE001 - a check that cannot run is itself a finding
            found.append(f"{check.__name__} could not run: {type(exc).__name__}: {exc}")
    legend, absent = check_legends(r)
    found += legend
    if absent:
        unchecked.append(f"no '{LEGEND_KEY}' in {len(absent)} axes record(s) (e.g. {absent[0]}): "
                         f"legends unchecked")
    return found, unchecked


def report(r: Run, found: list[str]) -> str:
    """The failure message: the set-up, its seed, how to replay it, then every problem."""
    head = [r.setup.describe(), f"replay: {r.setup.replay()}   (set-up: {r.setup.recreate()})",
            f"run folder: {r.path} (built in {r.seconds:.0f} s; check it again: "
            f"setups.problems(setups.Run.load(folder)))"]
    return "\n".join(head + [f"  - {p}" for p in found])
