"""The ``poroslide`` command line: predictions and fits for your own gel, in SI units.

    poroslide predict --R 0.01 --e0 5e-6 --E-tilde 2e7 --kappa 2e-17 --Fn 0.03,0.12 -o friction.csv
    poroslide fit-indentation indentation.csv --R 0.01 --e0 5e-6 -o fit.json
    poroslide predict --material fit.json --Fn 0.1
    poroslide fit-sliding friction.csv --R 0.01 --e0 5e-6

Each subcommand has ``--help`` with examples. Bad input gives one line on stderr naming the
option, file or row and what is allowed, and exit status 2 (options) or 1 (data, fits); nothing
is written then. Outputs appear whole or not at all.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Sequence
from pathlib import Path

PREDICT_EXAMPLES = """\
examples:
  # shape and friction of a gel at two loads, 1000 velocities from 1e-4 to 10 mm/s
  poroslide predict --R 0.01 --e0 5e-6 --E-tilde 2e7 --kappa 2e-17 --Fn 0.03,0.12 -o friction.csv
  # the material a fit wrote (R_m, e0_m, E_tilde_Pa, kappa_m4_per_N_s), chosen velocities
  poroslide predict --material results/fit/material.json --Fn 0.2 --v 1e-6,1e-5,1e-4
  # the contact solver at every point instead of the interpolant
  poroslide predict --material material.json --Fn 0.2 --n 20 --method solver
  # a(t) after a step load, instead of sliding
  poroslide predict --material material.json --Fn 0.2 --indentation --t-max 200
"""

FIT_EXAMPLES = """\
examples:
  poroslide fit-indentation indentation.csv --R 0.0259 --e0 2.6e-6
  poroslide fit-indentation indentation.csv --R 0.0259 --e0 2.6e-6 --fit-offset -o fit.json
  poroslide predict --material fit.json --Fn 0.2          # the fitted gel's friction
  poroslide fit-sliding friction.csv --R 0.0259 --e0 2.6e-6 -o sliding.json
"""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):  # one line, exit 2 (argparse's convention)
        self.exit(2, f"{self.prog}: error: {message}\n")


def _positive(name: str):
    def parse(text: str) -> float:
        try:
            x = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be a number in SI units, got {text!r}") from None
        if not (math.isfinite(x) and x > 0):
            raise argparse.ArgumentTypeError(f"{name} must be finite and > 0, got {text!r}")
        return x

    return parse


def _positive_list(name: str):
    one = _positive(name)

    def parse(text: str) -> list[float]:
        parts = [p for p in text.replace(";", ",").split(",") if p.strip()]
        if not parts:
            raise argparse.ArgumentTypeError(
                f"{name} must be a comma-separated list of numbers, got {text!r}"
            )
        return [one(p.strip()) for p in parts]

    return parse


def _count(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--n must be an integer >= 1, got {text!r}") from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"--n must be an integer >= 1, got {text!r}")
    return n


def _parser() -> argparse.ArgumentParser:
    from . import __version__

    p = _Parser(
        prog="poroslide", description="Contact and friction of poroelastic thin hydrogel films (SI units)."
    )
    p.add_argument("--version", action="version", version=f"poroslide {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    pr = sub.add_parser(
        "predict",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog=PREDICT_EXAMPLES,
        help="contact shape and friction over velocities (or a(t) after a step load)",
        description="Contact shape and friction of a gel over sliding velocities, across Pe <= 1 "
        "and Pe > 1, with each value's error bound; a CSV with one row per (load, "
        "velocity). SI units.",
    )
    g = pr.add_argument_group("material (SI units; or --material FILE)")
    g.add_argument(
        "--material",
        type=Path,
        metavar="FILE",
        help="JSON with R_m, e0_m, E_tilde_Pa, kappa_m4_per_N_s (the workflow's material.json), or the "
        "JSON a fit writes with -o (its fitted material)",
    )
    g.add_argument("--R", type=_positive("--R"), metavar="M", help="sphere radius [m]")
    g.add_argument("--e0", type=_positive("--e0"), metavar="M", help="swollen film thickness [m]")
    g.add_argument(
        "--E-tilde", dest="E_tilde", type=_positive("--E-tilde"), metavar="PA", help="oedometric modulus [Pa]"
    )
    g.add_argument(
        "--kappa", type=_positive("--kappa"), metavar="M4_PER_N_S", help="permeability/viscosity [m^4/(N s)]"
    )
    pr.add_argument(
        "--Fn", type=_positive_list("--Fn"), required=True, metavar="N[,N...]", help="load(s) [N]"
    )
    v = pr.add_argument_group("velocities [m/s]: a list, or a log-spaced range")
    v.add_argument("--v", type=_positive_list("--v"), metavar="V[,V...]", help="velocities [m/s]")
    v.add_argument("--v-min", type=_positive("--v-min"), default=1e-7, metavar="V", help="(default 1e-7)")
    v.add_argument("--v-max", type=_positive("--v-max"), default=1e-2, metavar="V", help="(default 1e-2)")
    v.add_argument("--n", type=_count, default=1000, help="points of the range (default 1000)")
    pr.add_argument(
        "--method",
        choices=("interpolant", "solver"),
        default="interpolant",
        help="the Pe > 1 branch from the shipped interpolant (default; the solver beyond v/v_c = 1e5) "
        "or the contact solver at every point",
    )
    pr.add_argument(
        "--rtol", type=_positive("--rtol"), default=1e-10, help="the solver's target relative error"
    )
    pr.add_argument("--indentation", action="store_true", help="a(t) after a step load instead of sliding")
    pr.add_argument(
        "--t-max",
        type=_positive("--t-max"),
        default=None,
        metavar="S",
        help="with --indentation: last time [s] (default 20 τ of the largest load); the times are 0 "
        "and --n − 1 log-spaced from τ/1000 of the smallest load",
    )
    pr.add_argument(
        "--no-plausibility-check",
        dest="plausible",
        action="store_false",
        help="accept a material outside what a hydrogel film gives",
    )
    pr.add_argument("-o", "--output", type=Path, metavar="CSV", help="write here (default: standard output)")

    for name, what in (
        ("fit-indentation", "Ẽ and κ from indentation curves a(t) (CSV: load_mN, t_s, a_um)"),
        ("fit-sliding", "Ẽ and κ from sliding contacts (CSV: load_mN, v_mm_s, Ft_mN, a_um, b_um)"),
    ):
        f = sub.add_parser(
            name,
            formatter_class=argparse.RawDescriptionHelpFormatter,
            epilog=FIT_EXAMPLES,
            help=what,
            description=f"{what}; per load and jointly, with standard errors and "
            "covariance. Prints a summary; -o writes the result as JSON.",
        )
        f.add_argument("file", type=Path, help="the data, in the workflow's CSV format")
        f.add_argument("--R", type=_positive("--R"), required=True, metavar="M", help="sphere radius [m]")
        f.add_argument("--e0", type=_positive("--e0"), required=True, metavar="M", help="film thickness [m]")
        if name == "fit-indentation":
            f.add_argument(
                "--fit-offset", action="store_true", help="also fit each curve's loading-time offset"
            )
            f.add_argument(
                "--no-plausibility-check",
                dest="plausible",
                action="store_false",
                help="accept a fit outside what a hydrogel film gives",
            )
        else:
            f.add_argument(
                "--friction",
                choices=("none", "circular", "extension"),
                default="none",
                help="which friction law enters the fit (default: the contact shape alone)",
            )
        f.add_argument("-o", "--output", type=Path, metavar="JSON", help="write the result here as JSON")
    return p


def _material(args, parser):
    from .material import Material

    given = {k: getattr(args, k) for k in ("R", "e0", "E_tilde", "kappa")}
    if args.material is not None:
        if any(v is not None for v in given.values()):
            parser.error("give either --material FILE or --R, --e0, --E-tilde, --kappa, not both")
        try:
            section = json.loads(args.material.read_text(encoding="utf-8"))
            if isinstance(section, dict) and isinstance(section.get("material"), dict):
                section = section["material"]  # a fit's JSON (`fit-indentation -o`): its fitted material
            return Material.from_config(section)
        except FileNotFoundError:
            raise _Fail(f"{args.material}: no such file") from None
        except (json.JSONDecodeError, UnicodeDecodeError) as exc:
            raise _Fail(f"{args.material}: not a JSON file ({exc})") from None
        except (KeyError, TypeError, ValueError) as exc:
            raise _Fail(f"{args.material}: {exc.args[0] if exc.args else exc}") from None
    missing = [f"--{k.replace('_', '-')}" for k, v in given.items() if v is None]
    if missing:
        parser.error(f"the material needs {', '.join(missing)} (SI units) or --material FILE")
    return Material(**given)


class _Fail(Exception):
    """A one-line failure of the data or the computation (exit status 1)."""


def _predict(args, parser) -> int:
    import numpy as np

    from . import api

    m = _material(args, parser)
    try:
        if args.indentation:
            tau = m.scales(np.array(args.Fn)).tau
            t_max = args.t_max if args.t_max is not None else 20 * float(np.max(tau))
            t_min = min(1e-3 * float(np.min(tau)), t_max / 10)
            t = (
                np.concatenate([[0.0], np.geomspace(t_min, t_max, args.n - 1)])
                if args.n > 1
                else np.array([t_max])
            )
            table = api.predict_indentation(m, args.Fn, t, check_plausible=args.plausible)
        else:
            if args.v is not None:
                v = np.array(args.v)
            else:
                if not args.v_min < args.v_max:
                    parser.error(f"--v-min ({args.v_min:g}) must be below --v-max ({args.v_max:g})")
                v = np.geomspace(args.v_min, args.v_max, args.n)
            table = api.predict_sliding(
                m, args.Fn, v, method=args.method, rtol=args.rtol, check_plausible=args.plausible
            )
    except ValueError as exc:
        raise _Fail(str(exc)) from None
    if args.output is None:
        sys.stdout.write(table.to_csv() or "")
    else:
        table.to_csv(args.output)
        print(f"wrote {args.output}: {table.nrows} rows", file=sys.stderr)
    return 0


def _summary(fit, scale: str, label: str) -> list[str]:
    """A joint fit's summary: one row per load (`scale`, the per-load time or velocity scale, under
    `label`), then the joint Ẽ and κ."""
    lines = [
        f"{'load [N]':>10} {label:>12} {'a0 [m]':>12} {'E_tilde [Pa]':>14} "
        f"{'kappa [m4/(N s)]':>17}  status"
    ]
    for f in fit.per_load:
        lines.append(f"{f.Fn:10.4g} {getattr(f, scale):12.5g} {f.a0:12.5g} {f.E_tilde:14.5g} "
                     f"{f.kappa:17.5g}  {f.status}")
    lines.append(
        f"joint: E_tilde = {fit.E_tilde:.6g} ± {fit.E_tilde_se:.2g} Pa, kappa = {fit.kappa:.6g} ± "
        f"{fit.kappa_se:.2g} m4/(N s), corr {fit.corr_E_kappa:+.3f}; status {fit.status}: {fit.message}"
    )
    return lines


def _fit(args) -> int:
    import warnings

    from . import api
    from .fitting import FitError

    if not args.file.is_file():
        raise _Fail(f"{args.file}: no such file")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            if args.command == "fit-indentation":
                fit = api.fit_indentation(
                    args.file,
                    R=args.R,
                    e0=args.e0,
                    fit_offset=args.fit_offset,
                    check_plausible=args.plausible,
                )
                lines = _summary(fit, "tau", "tau [s]")
            else:
                fit = api.fit_sliding(args.file, R=args.R, e0=args.e0, friction=args.friction)
                lines = _summary(fit, "v_c", "v_c [m/s]")
        except (ValueError, FitError) as exc:
            raise _Fail(str(exc).splitlines()[0]) from None
    for w in caught:
        print(f"warning: {w.message}", file=sys.stderr)
    print("\n".join(lines))
    if args.output is not None:
        from .api import _atomic_write

        _atomic_write(
            args.output, json.dumps(dict(fit.to_dict(), material=fit.material.to_dict()), indent=1) + "\n"
        )
        print(f"wrote {args.output}", file=sys.stderr)
    failed = [f for f in (fit, *fit.per_load) if not f.success]
    return 1 if failed else 0


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line with `argv` (default: ``sys.argv[1:]``) and return the exit status.

    Parameters
    ----------
    argv : sequence of str, optional
        The arguments after the program name.

    Returns
    -------
    int
        0 on success; 1 when the data or a fit failed (one line on stderr says why); 2 for
        bad options (argparse's convention).

    Raises
    ------
    SystemExit
        For ``--help`` and ``--version`` (status 0) and for bad options (status 2), as
        argparse does; the ``poroslide`` command turns the returned status into its exit
        status.

    See Also
    --------
    poroslide.api.predict_sliding, poroslide.api.predict_indentation : what ``predict`` runs.
    poroslide.api.fit_indentation, poroslide.api.fit_sliding : what the fit subcommands run.

    Examples
    --------
    The friction of a gel at two velocities, written to a CSV file (``-o``; without it the
    CSV goes to standard output):

    >>> import csv, tempfile
    >>> from pathlib import Path
    >>> gel = ["--R", "0.01", "--e0", "5e-6", "--E-tilde", "2e7", "--kappa", "2e-17"]
    >>> with tempfile.TemporaryDirectory() as d:
    ...     out = Path(d) / "friction.csv"
    ...     status = main(["predict", *gel, "--Fn", "0.1", "--v", "1e-6,1e-3", "-o", str(out)])
    ...     rows = list(csv.DictReader(out.read_text().splitlines()))
    >>> status, [(r["regime"], round(float(r["zeta"]), 4), round(float(r["Ft_over_Fn"]), 4)) for r in rows]
    (0, [('Pe<=1', 1.0, 0.1362), ('Pe>1', 0.5071, 0.1616)])

    A modulus in the wrong unit (20 Pa) is refused with status 1 and one line on stderr:

    >>> main(["predict", "--R", "0.01", "--e0", "5e-6", "--E-tilde", "20", "--kappa", "2e-17", "--Fn", "0.1"])
    1
    """
    parser = _parser()
    args = parser.parse_args(argv)
    try:
        if args.command == "predict":
            sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
            return _predict(args, sub.choices["predict"])
        return _fit(args)
    except _Fail as exc:
        print(f"poroslide {args.command}: error: {exc}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
