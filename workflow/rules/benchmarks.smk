# Speed-against-error tables (benchmarks/*.py). Two threads: with -j2 each runs alone,
# so its timings are not disturbed by other jobs. Run as an argument list, no shell.


rule run_benchmark:
    input:
        script="benchmarks/bench_{name}.py",
    output:
        table="results/benchmarks/{name}.csv",
    wildcard_constraints:
        name="|".join(BENCHMARKS),
    params:
        quick=config["benchmarks"]["quick"],
    threads: 2
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/benchmarks/{name}.log",
    benchmark:
        "results/benchmarks/rules/run_benchmark_{name}.tsv"
    script:
        "../scripts/run_benchmark.py"
