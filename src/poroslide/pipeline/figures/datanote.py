"""What a figure was computed from: the data note every notebook shows first, and the readers' names
of the fitted parameters."""

from __future__ import annotations

from poroslide.pipeline.figures.tables import number

#: Reader's names of the fitted parameters (column names of the fit tables).
NAMES = {"E_tilde_Pa": "Ẽ", "kappa_m4_per_N_s": "κ", "tau_s": "τ", "delta_inf_m": "δ∞", "a0_m": "a₀",
         "t0_s": "t₀",
         "v_c_m_s": "v_c"}


#: What each kind of notebook input is, for the data note (by parameter name, then by file name).
INPUT_KINDS = {
    "friction_csv": "friction data (Fₜ, a, b per load and velocity)",
    "indentation_csv": "indentation data (a(t) per load)",
    "per_load_csv": "per-load indentation fits",
    "material_json": "joint fit of Ẽ and κ, with the set-up R, e0",
    "peclet_csv": "Péclet table (friction data with Pe = τv/a)",
    "branch_csv": "the model's branch ā(Pe), ζ(Pe)",
    "power_laws_csv": "power laws fitted to Fₜ(v)",
    "guides_csv": "power laws of Fₜ(v) per regime and the friction peaks",
    "zeta_trend_csv": "the trend of ζ = b/a with v per load",
    "bounds_csv": "incompressible-layer bounds on a/a₀ per load",
}


def data_note(**inputs) -> str:
    """One Markdown paragraph saying what a figure was computed from: each input file, and
    whether the data are synthetic (with the truth, seed and noise of data_synthetic/truth.json)
    or the user's own files. Model fields and branches are dimensionless: they do not depend on
    the data."""
    import json
    from pathlib import Path

    files, synthetic_dirs, own = [], set(), []
    for name, path in inputs.items():
        p = Path(str(path))
        kind = INPUT_KINDS.get(name)
        if kind is None:
            if "results/model/" in p.as_posix():
                kind = "model fields (dimensionless)"
            elif p.suffix == ".npz":
                kind = "contact image rendered from the model with the fitted material"
            else:
                kind = name.rsplit("_", 1)[0].replace("_", " ")
        files.append((kind, _code(p.as_posix())))
        if name in ("friction_csv", "indentation_csv"):
            (synthetic_dirs.add(p.parent) if (p.parent / "truth.json").is_file() and
             p.parent.name == "data_synthetic" else own.append(p.as_posix()))
    kinds: dict[str, list[str]] = {}
    for kind, code in files:  # one entry per kind of input, its files listed together
        kinds.setdefault(kind, []).append(code)
    listed = [f"{kind}{'s' if len(codes) > 1 and not kind.endswith(')') else ''}: {', '.join(codes)}"
              for kind, codes in kinds.items()]
    lines = ["**Data.** " + ("; ".join(listed) + "." if listed else "nothing: the figure is a drawing.")]
    for d in sorted(synthetic_dirs):
        t = json.loads((d / "truth.json").read_text(encoding="utf-8"))
        noise = t.get("noise", {})
        loads = ", ".join(f"{row['load_mN']:g}" for row in t["loads"])
        lines.append(
            f"The data are **synthetic**, drawn from this project's model (seed {t.get('seed')}) with R = "
            f"{number(t['R_m'] * 1e3, 3)} mm, e₀ = {number(t['e0_m'] * 1e6, 3)} µm, Ẽ = "
            f"{number(t['E_tilde_Pa'] * 1e-6, 3)} MPa, κ = {number(t['kappa_m4_per_N_s'], 3)} m⁴ N⁻¹ s⁻¹, "
            f"loads {loads} mN"
            + (f"; noise σₐ = {number(noise['indentation_a_um'], 2)} µm on the indentation radii and "
               f"{number(100 * noise['friction_Ft_rel'], 2)} % on Fₜ" if noise else "")
            + (", friction radii measured on rendered contact images"
               if t.get("friction_radii") == "scenes" else "")
            + ".")
    if own:
        lines.append("The data are **the user's files** ("
                     + ", ".join(_code(p) for p in sorted(set(own))) + ").")
    return "\n\n".join(lines)


def _code(text: str) -> str:
    """`text` as a Markdown code span, whatever backticks it holds (so that a file name can never
    become Markdown or HTML)."""
    import re

    fence = "`" * (max((len(m) for m in re.findall(r"`+", text)), default=0) + 1)
    return f"{fence} {text} {fence}"
