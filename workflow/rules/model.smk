# The Pe > 1 contact solver: the branch and the fields the figures need.


# The branch's points in model.branch_jobs jobs (default 1: one job takes ~3 s): each traces the
# branch (~0.9 s) and computes lift, J and friction for its slice of the points; the parts are then
# joined. More jobs help only where cores are many and the branch long (a cluster, n_branch ≫ 200).
BRANCH_JOBS = config["model"]["branch_jobs"]


rule solve_branch_part:
    output:
        part=temp("results/model/branch_parts/part{part}of{parts}.csv"),
    wildcard_constraints:
        part=r"\d+",
        parts=r"\d+",
    params:
        pe_max=config["model"]["pe_max"],
        n=config["model"]["n_branch"],
        alpha0=config["friction"]["alpha0"],
        rtol=config["model"]["rtol"],
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/model/solve_branch_part{part}of{parts}.log",
    benchmark:
        "results/benchmarks/rules/solve_branch_part{part}of{parts}.tsv"
    script:
        "../scripts/solve_branch_part.py"


rule solve_branch:
    input:
        parts=expand("results/model/branch_parts/part{part}of{parts}.csv", part=range(BRANCH_JOBS),
                     parts=BRANCH_JOBS),
    output:
        branch="results/model/branch.csv",
    params:
        rtol=config["model"]["rtol"],
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/model/solve_branch.log",
    benchmark:
        "results/benchmarks/rules/solve_branch.tsv"
    script:
        "../scripts/solve_branch.py"


rule contact_fields:
    output:
        grid="results/model/fields_pe{pe}/grid.csv",
        line="results/model/fields_pe{pe}/line.csv",
        profile="results/model/fields_pe{pe}/profile.csv",
        meta="results/model/fields_pe{pe}/meta.json",
    wildcard_constraints:
        pe=r"[0-9.e+-]+",
    params:
        n_grid=config["model"]["field_grid"],
        rtol=config["model"]["rtol"],
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/model/contact_fields_pe{pe}.log",
    benchmark:
        "results/benchmarks/rules/contact_fields_pe{pe}.tsv"
    script:
        "../scripts/contact_fields.py"
