# Contact images rendered from the model for the figures (paper Figs. 3, 4 and the inset of 5),
# with the set-up and the fitted material, both from material.json (so that real-data runs, which
# have no truth, render them too), at loads and velocities chosen from the data unless the config's
# scenes.figures fixes them.


rule choose_scenes:
    input:
        friction=DATA["friction"],
        material=rules.fit_indentation.output.material,
    output:
        choice="results/scenes/choice.json",
    params:
        # the content of the data files: a file replaced by another with an older time stamp reruns
        data_sha256=data_digest('friction'),
        figures=config["scenes"]["figures"],
        cavitation_loads_mN=config["cavitation_loads_mN"],
        cavitation_MPa=config["scenes"]["cavitation_MPa"],
        rtol=config["model"]["rtol"],
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/scenes/choose_scenes.log",
    benchmark:
        "results/benchmarks/rules/choose_scenes.tsv"
    script:
        "../scripts/choose_scenes.py"


rule render_scene:
    input:
        material=rules.fit_indentation.output.material,
        choice=rules.choose_scenes.output.choice,
    output:
        scene="results/scenes/{role}.npz",
    wildcard_constraints:
        role="|".join(SCENE_ROLES),
    params:
        scenes=config["scenes"],
        rtol=config["model"]["rtol"],
        seed=config["seed"],
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/scenes/render_scene_{role}.log",
    benchmark:
        "results/benchmarks/rules/render_scene_{role}.tsv"
    script:
        "../scripts/render_scene.py"
