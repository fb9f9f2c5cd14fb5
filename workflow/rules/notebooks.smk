# Figure notebooks (jupytext sources in notebooks/) executed with papermill, rendered to HTML.


rule render_notebook:
    input:
        notebook="notebooks/{name}.py",
        data=lambda wc: list(NOTEBOOKS[wc.name].values()),
    output:
        ipynb="results/notebooks/{name}.ipynb",
        html="results/notebooks/{name}.html",
        png=report(
            "results/figures/{name}.png",
            caption="../report/{name}.rst",
            category="Figures",
        ),
        pdf="results/figures/{name}.pdf",
    wildcard_constraints:
        name="|".join(NOTEBOOKS),
    params:
        args=lambda wc, output: papermill_args(wc.name, output),
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/notebooks/{name}.log",
    benchmark:
        "results/benchmarks/rules/render_notebook_{name}.tsv"
    shell:
        "(jupytext --to ipynb --output {output.ipynb}.source.ipynb {input.notebook}"
        " && papermill {output.ipynb}.source.ipynb {output.ipynb} -k python3 {params.args}"
        " && jupyter nbconvert --to html --output-dir results/notebooks {output.ipynb}"
        " && rm {output.ipynb}.source.ipynb) > {log} 2>&1"
