# The tables of the figures (both modes) and of the report: recovered against true parameters,
# calibration, the paper's claims, speed against error, hard cases, the friction closure, rule
# times (that report needs the truth: synthetic mode only). The notebooks only load and plot them.
# In real-data mode the report is another notebook (notebooks/report_data.py) on the user's data:
# the set-up and files as given, fits, residuals, Péclet table, the two κ routes, what the data
# cannot decide and every warning of the run (rule run_warnings). Either way the run's last line
# says where the report is.


rule figure_tables:
    input:
        friction=DATA["friction"],
        peclet=rules.compute_peclet.output.peclet,
        material=rules.fit_indentation.output.material,
    output:
        friction_power_laws=TABLES["friction_power_laws_csv"],
        friction_guides=TABLES["friction_guides_csv"],
        peclet_power_law=TABLES["peclet_power_law_csv"],
        incompressible_bounds=TABLES["incompressible_bounds_csv"],
        zeta_trend=TABLES["zeta_trend_csv"],
    params:
        # the content of the data files: a file replaced by another with an older time stamp reruns
        data_sha256=data_digest('friction'),
        # how well a and b are measured: the pixel of the images, or 3 sigma of the synthetic noise on them
        radius_resolution_um=(3 * config["friction"]["noise_ab_um"] if config["synthetic"]
                              and config["friction"]["radii"] == "noise" else config["scenes"]["pixel_um"]),
        # the floor on the power laws' SEs: the stated noise of synthetic Ft (unknown for the user's data)
        ft_noise=config["friction"]["noise_Ft_rel"] if config["synthetic"] else 0.0,
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/report/figure_tables.log",
    benchmark:
        "results/benchmarks/rules/figure_tables.tsv"
    script:
        "../scripts/figure_tables.py"


rule report_tables:
    input:
        truth="data_synthetic/truth.json",
        friction=DATA["friction"],
        per_load=rules.fit_indentation.output.per_load,
        material=rules.fit_indentation.output.material,
        peclet=rules.compute_peclet.output.peclet,
        branch=rules.solve_branch.output.branch,
        sliding_paper=rules.sliding_paper.output.table,
        guides=rules.figure_tables.output.friction_guides,
        pe_law=rules.figure_tables.output.peclet_power_law,
        bounds=rules.figure_tables.output.incompressible_bounds,
        coverage=rules.collect_replicates.output.coverage,
        baselines="results/benchmarks/baselines.csv",
        contact_bench="results/benchmarks/contact.csv",
    output:
        **{t: f"results/report/{t}.csv" for t in REPORT_TABLES},
        closure_json="results/report/closure.json",
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/report/report_tables.log",
    benchmark:
        "results/benchmarks/rules/report_tables.tsv"
    script:
        "../scripts/report_tables.py"


rule explorer:
    # the offline page of predictions for any gel, opened with this run's set-up: the true material
    # of synthetic data, the fitted one of the user's
    input:
        friction=DATA["friction"],
        material=rules.fit_indentation.output.material,
        **({"truth": "data_synthetic/truth.json"} if SYNTHETIC else {}),
    output:
        page=EXPLORER,
    params:
        # the content of the data files: a file replaced by another with an older time stamp reruns
        data_sha256=data_digest('friction'),
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/report/explorer.log",
    benchmark:
        "results/benchmarks/rules/explorer.tsv"
    script:
        "../scripts/build_explorer.py"


rule rule_times:
    input:
        upstream=[f for f in all_outputs(report=False) if not f.startswith("results/report/")],
    output:
        jobs="results/report/job_times.csv",
    params:
        # for the dry run that lists the DAG's jobs (the critical path): this run's Snakefile and
        # config files, and the --config settings (passed as a file, never on a command line)
        # (relative to the working directory, as the jobs' inputs: a moved project is up to date)
        snakefile=os.path.relpath(workflow.main_snakefile),
        configfiles=[os.path.relpath(f) for f in workflow.configfiles],
        overrides=dict(workflow.config_settings.overwrite_config),
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/report/rule_times.log",
    benchmark:
        "results/benchmarks/rules/rule_times.tsv"
    script:
        "../scripts/rule_times.py"


if SYNTHETIC:

    rule render_report:
        input:
            notebook=str(FILES / "notebooks" / "report.py"),
            data=list(REPORT_INPUTS.values()),
        output:
            ipynb="results/report/report.ipynb",
            html="results/report/report.html",
            work_precision=report("results/report/work_precision.png", caption="../report/work_precision.rst",
                                  category="Report"),
            coverage_png=report("results/report/coverage.png", caption="../report/coverage.rst", category="Report"),
            closure_png=report("results/report/closure.png", caption="../report/closure.rst", category="Report"),
        params:
            parameters=lambda wc, output: dict(
                REPORT_INPUTS, work_precision_png=output.work_precision, coverage_png=output.coverage_png,
                closure_png=output.closure_png),
        conda:
            "../envs/poroslide.yaml"
        log:
            "logs/report/render_report.log",
        benchmark:
            "results/benchmarks/report_render.tsv"
        script:
            "../scripts/run_notebook.py"


if not SYNTHETIC:

    rule run_warnings:
        input:
            indentation=DATA["indentation"],
            friction=DATA["friction"],
            material=rules.fit_indentation.output.material,
            # every other job first, so that their logs are complete
            upstream=[f for f in all_outputs(report=False) if not f.startswith("results/report/")],
        output:
            table="results/report/warnings.csv",
        params:
            # the content of the data files: a file replaced by another with an older time stamp reruns
            data_sha256=data_digest('friction', 'indentation'),
            logs="logs",
            plausible=config["check_plausibility"],
        conda:
            "../envs/poroslide.yaml"
        log:
            "logs/report/run_warnings.log",
        benchmark:
            "results/benchmarks/rules/run_warnings.tsv"
        script:
            "../scripts/run_warnings.py"

    rule render_data_report:
        input:
            notebook=str(FILES / "notebooks" / "report_data.py"),
            data=list(DATA_REPORT_INPUTS.values()),
            figures=expand("results/notebooks/{name}.html", name=NOTEBOOKS),
        output:
            ipynb="results/report/report.ipynb",
            html="results/report/report.html",
            residuals=report("results/report/residuals.png", caption="../report/residuals.rst", category="Report"),
        params:
            data_sha256=data_digest("friction", "indentation"),
            parameters=lambda wc, input, output: dict(
                DATA_REPORT_INPUTS, residuals_png=output.residuals, figure_pages=list(input.figures)),
        conda:
            "../envs/poroslide.yaml"
        log:
            "logs/report/render_data_report.log",
        benchmark:
            "results/benchmarks/rules/render_data_report.tsv"
        script:
            "../scripts/run_notebook.py"


onsuccess:
    # the run's last line says where the answer is: printed at exit, after Snakemake's own closing lines
    import atexit

    # (the paths resolved now: Snakemake returns to the directory it was started from before it exits)
    atexit.register(where_the_answer_is, Path("results/report/report.html").resolve(),
                    Path("results/notebooks").resolve())
