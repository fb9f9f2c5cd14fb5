# Indentation fits: tau, delta_inf per load; E_tilde and kappa jointly.


rule fit_indentation:
    input:
        indentation=DATA["indentation"],
    output:
        per_load="results/fit/per_load.csv",
        material="results/fit/material.json",
    params:
        R_m=config["material"]["R_m"],
        e0_m=config["material"]["e0_m"],
        fit_offset=config["indentation"]["fit_offset"],
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/fit/fit_indentation.log",
    benchmark:
        "results/benchmarks/rules/fit_indentation.tsv"
    script:
        "../scripts/fit_indentation.py"


# Permeability from sliding (issue 15): v_c, a0 per load and Ẽ, κ jointly from the steady contact shape
# (a, b) of the friction data, and their comparison with the indentation fit.
rule fit_sliding:
    input:
        friction=DATA["friction"],
        per_load="results/fit/per_load.csv",
        material="results/fit/material.json",
    output:
        sliding="results/fit/sliding.csv",
        comparison="results/fit/sliding_vs_indentation.csv",
    params:
        R_m=config["material"]["R_m"],
        e0_m=config["material"]["e0_m"],
        mode=SLIDING["friction"],
        alpha0=config["friction"]["alpha0"],
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/fit/fit_sliding.log",
    benchmark:
        "results/benchmarks/rules/fit_sliding.tsv"
    script:
        "../scripts/fit_sliding.py"
