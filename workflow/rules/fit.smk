# Indentation fits: tau, delta_inf per load; E_tilde and kappa jointly. The fit takes the set-up
# (R_m, e0_m) from the config and writes it into material.json with its result: the rules after it
# read it from there.


rule fit_indentation:
    input:
        indentation=DATA["indentation"],
    output:
        per_load="results/fit/per_load.csv",
        material="results/fit/material.json",
    params:
        # the content of the data files: a file replaced by another with an older time stamp reruns
        data_sha256=data_digest('indentation'),
        setup=setup_from_config(config),
        fit_offset=config["indentation"]["fit_offset"],
        check_plausible=config["check_plausibility"],
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/fit/fit_indentation.log",
    benchmark:
        "results/benchmarks/rules/fit_indentation.tsv"
    script:
        "../scripts/fit_indentation.py"


# Permeability from sliding: v_c, a0 per load and Ẽ, κ jointly from the steady contact shape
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
        # the content of the data files: a file replaced by another with an older time stamp reruns
        data_sha256=data_digest('friction'),
        mode=config["sliding"]["friction"],
        alpha0=config["friction"]["alpha0"],
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/fit/fit_sliding.log",
    benchmark:
        "results/benchmarks/rules/fit_sliding.tsv"
    script:
        "../scripts/fit_sliding.py"
