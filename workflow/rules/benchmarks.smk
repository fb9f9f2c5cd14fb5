# Speed-against-error tables (benchmarks/*.py). Two threads: with -j2 each runs alone,
# so its timings are not disturbed by other jobs. Run as an argument list, no shell. By default
# the cases behind the report's statements; benchmarks.full: true for every case (the CSVs'
# case_set column says which).

if config["benchmarks"]["quick"] and config["benchmarks"]["full"]:
    sys.exit("config: benchmarks.quick and benchmarks.full exclude each other; set at most one to true")


rule run_benchmark:
    input:
        script=str(FILES / "benchmarks" / "bench_{name}.py"),
    output:
        table="results/benchmarks/{name}.csv",
    wildcard_constraints:
        name="|".join(BENCHMARKS),
    params:
        case_set=BENCHMARK_CASE_SET,
    threads: 2
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/benchmarks/{name}.log",
    benchmark:
        "results/benchmarks/rules/run_benchmark_{name}.tsv"
    script:
        "../scripts/run_benchmark.py"
