# Calibration study: the generate-and-fit chain on N replicate datasets, in chunks of
# replicates.seeds_per_job seeds (one job per chunk under -j, one cluster job per chunk under the
# SLURM profile), then the coverage table. The rows of a seed do not depend on its chunk.


rule fit_replicate:
    output:
        rows="results/replicates/seeds{first}-{last}.csv",
    wildcard_constraints:
        first=r"\d+",
        last=r"\d+",
    params:
        material=setup_from_config(config, truth=True),
        loads_mN=config["loads_mN"],
        indentation=config["indentation"],
        noise_a_um=config["replicates"]["noise_a_um"],
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/replicates/seeds{first}-{last}.log",
    benchmark:
        "results/benchmarks/rules/replicates/seeds{first}-{last}.tsv"
    script:
        "../scripts/fit_replicate.py"


rule collect_replicates:
    input:
        rows=[f"results/replicates/seeds{c.start}-{c.stop - 1}.csv" for c in REPLICATE_CHUNKS],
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
