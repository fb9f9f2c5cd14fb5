# Figure notebooks (jupytext sources in notebooks/, their parameters in workflow/notebooks.yaml)
# executed with papermill, rendered to HTML, in one Python process per notebook
# (scripts/run_notebook.py; parameters as a dict, no shell).
# One rule per notebook (render_<name>), so that each figure carries its own report caption; the captions
# (workflow/report/*.rst) are Jinja templates that read the run's config and these params.
# Each notebook also writes <name>.axes.json: its axes' limits and the range of the data drawn in them.

for _nb, _entry in NOTEBOOKS.items():

    rule:
        name:
            f"render_{_nb}"
        input:
            notebook=str(FILES / "notebooks" / f"{_nb}.py"),
            data=list(NOTEBOOK_INPUTS[_nb].values()),
            # the set-up values (R_m, e0_m) the notebook is passed are read from here when it runs
            setup=rules.fit_indentation.output.material if _entry["setup"] else [],
        output:
            ipynb=f"results/notebooks/{_nb}.ipynb",
            html=f"results/notebooks/{_nb}.html",
            png=report(f"results/figures/{_nb}.png", caption=f"../report/{_nb}.rst", category="Figures"),
            pdf=f"results/figures/{_nb}.pdf",
            axes=f"results/figures/{_nb}.axes.json",
        params:
            data_sha256=data_digest(*(k for k in DATA if DATA[k] in NOTEBOOK_INPUTS[_nb].values())),
            parameters=lambda wc, output, nb=_nb: notebook_parameters(nb, output),
            setup=_entry["setup"],
            # for the caption; a function, so that only this job's process reads the data's loads
            legend=lambda wc, kind=("indentation" if _nb == "figS1_indentation" else "friction"): legend(kind),
        conda:
            "../envs/poroslide.yaml"
        log:
            f"logs/notebooks/{_nb}.log",
        benchmark:
            f"results/benchmarks/rules/render_{_nb}.tsv"
        script:
            "../scripts/run_notebook.py"
