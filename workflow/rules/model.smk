# The Pe > 1 contact solver: the branch and the fields the figures need.


rule solve_branch:
    output:
        branch="results/model/branch.csv",
    params:
        pe_max=config["model"]["pe_max"],
        n=config["model"]["n_branch"],
        alpha0=config["friction"]["alpha0"],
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
