# Speed-against-error tables (benchmarks/*.py). Two threads: with -j2 each runs alone,
# so its timings are not disturbed by other jobs.


rule run_benchmark:
    input:
        script="benchmarks/bench_{name}.py",
    output:
        table="results/benchmarks/{name}.csv",
    wildcard_constraints:
        name="|".join(BENCHMARKS),
    params:
        quick="--quick" if config["benchmarks"]["quick"] else "",
    threads: 2
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/benchmarks/{name}.log",
    benchmark:
        "results/benchmarks/rules/run_benchmark_{name}.tsv"
    shell:
        "OPENBLAS_NUM_THREADS=1 python {input.script} --out {output.table} {params.quick} > {log} 2>&1"
