# Peclet number of every friction datum from the fitted tau and the measured radius.


rule compute_peclet:
    input:
        friction=DATA["friction"],
        per_load=rules.fit_indentation.output.per_load,
        material=rules.fit_indentation.output.material,
    output:
        peclet="results/peclet.csv",
    params:
        # the content of the data files: a file replaced by another with an older time stamp reruns
        data_sha256=data_digest('friction'),
        plausible=config["check_plausibility"],
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/peclet/compute_peclet.log",
    benchmark:
        "results/benchmarks/rules/compute_peclet.tsv"
    script:
        "../scripts/compute_peclet.py"
