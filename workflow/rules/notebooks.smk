# Figure notebooks (jupytext sources in notebooks/) executed with papermill, rendered to HTML, in
# one Python process per notebook (scripts/run_notebook.py; parameters as a dict, no shell).
# One rule per notebook (render_<name>), so that each figure carries its own report caption; the captions
# (workflow/report/*.rst) are Jinja templates that read the run's config and these params.
# Each notebook also writes <name>.axes.json: its axes' limits and the range of the data drawn in them.

for _nb in NOTEBOOKS:

    rule:
        name:
            f"render_{_nb}"
        input:
            notebook=f"notebooks/{_nb}.py",
            data=list(NOTEBOOKS[_nb].values()),
        output:
            ipynb=f"results/notebooks/{_nb}.ipynb",
            html=f"results/notebooks/{_nb}.html",
            png=report(f"results/figures/{_nb}.png", caption=f"../report/{_nb}.rst", category="Figures"),
            pdf=f"results/figures/{_nb}.pdf",
            axes=f"results/figures/{_nb}.axes.json",
        params:
            parameters=lambda wc, output, nb=_nb: notebook_parameters(nb, output),
            legend=LEGEND["indentation" if _nb == "figS1_indentation" else "friction"],  # for the caption
        conda:
            "../envs/poroslide.yaml"
        log:
            f"logs/notebooks/{_nb}.log",
        benchmark:
            f"results/benchmarks/rules/render_{_nb}.tsv"
        script:
            "../scripts/run_notebook.py"
