# Contact images rendered from the model for the figures (paper Figs. 3, 4 and the inset of 5),
# with the fitted material (so that real-data runs, which have no truth, render them too).


rule render_scene:
    input:
        material=rules.fit_indentation.output.material,
    output:
        scene="results/scenes/F{load}_v{v}.npz",
    wildcard_constraints:
        load=r"[0-9.]+",
        v=r"[0-9.e-]+",
    params:
        R_m=config["material"]["R_m"],
        e0_m=config["material"]["e0_m"],
        scenes=config["scenes"],
        rtol=config["model"]["rtol"],
        seed=config["seed"],
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/scenes/render_scene_F{load}_v{v}.log",
    benchmark:
        "results/benchmarks/rules/render_scene_F{load}_v{v}.tsv"
    script:
        "../scripts/render_scene.py"
