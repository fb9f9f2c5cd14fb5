# Calibration study: the generate-and-fit chain on N replicate datasets, one job per seed
# (parallel under -j, one cluster job each under the SLURM profile), then the coverage table.


rule fit_replicate:
    output:
        rows="results/replicates/seed{seed}.csv",
    wildcard_constraints:
        seed=r"\d+",
    params:
        material=config["material"],
        loads_mN=config["loads_mN"],
        indentation=config["indentation"],
        noise_a_um=config["replicates"]["noise_a_um"],
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/replicates/seed{seed}.log",
    benchmark:
        "results/benchmarks/rules/replicates/seed{seed}.tsv"
    script:
        "../scripts/fit_replicate.py"


rule collect_replicates:
    input:
        rows=expand("results/replicates/seed{seed}.csv", seed=REPLICATE_SEEDS),
    output:
        replicates="results/replicates/all.csv",
        coverage="results/replicates/coverage.csv",
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/replicates/collect.log",
    benchmark:
        "results/benchmarks/rules/collect_replicates.tsv"
    script:
        "../scripts/collect_replicates.py"
