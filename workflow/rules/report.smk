# The report: recovered against true parameters, calibration, the paper's claims, speed
# against error, hard cases, the friction closure (synthetic mode only: it needs the truth).


rule report_tables:
    output:
        hard_cases="results/report/hard_cases.csv",
    params:
        material=config["material"],
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/report/report_tables.log",
    benchmark:
        "results/benchmarks/rules/report_tables.tsv"
    script:
        "../scripts/report_tables.py"


rule render_report:
    input:
        notebook="notebooks/report.py",
        data=list(REPORT_INPUTS.values()),
        upstream=[f for f in all_outputs(report=False) if not f.startswith("results/report/")],
    output:
        ipynb="results/report/report.ipynb",
        html="results/report/report.html",
        claims="results/report/claims.csv",
        coverage="results/report/coverage.csv",
        work_precision=report("results/report/work_precision.png", caption="../report/work_precision.rst",
                              category="Report"),
        coverage_png=report("results/report/coverage.png", caption="../report/coverage.rst", category="Report"),
        closure_png=report("results/report/closure.png", caption="../report/closure.rst", category="Report"),
    params:
        parameters=lambda wc, output: dict(
            REPORT_INPUTS, claims_out_csv=output.claims, coverage_out_csv=output.coverage,
            work_precision_png=output.work_precision, coverage_png=output.coverage_png,
            closure_png=output.closure_png, rule_benchmarks_dir="results/benchmarks/rules"),
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/report/render_report.log",
    benchmark:
        "results/benchmarks/report_render.tsv"
    script:
        "../scripts/run_notebook.py"
