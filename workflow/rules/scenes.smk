# Contact images rendered from the model for the figures (paper Figs. 3, 4 and the inset of 5).


rule render_scene:
    output:
        scene="results/scenes/F{load}_v{v}.npz",
    wildcard_constraints:
        load=r"[0-9.]+",
        v=r"[0-9.e-]+",
    params:
        material=config["material"],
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
