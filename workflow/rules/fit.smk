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
