# Synthetic datasets from the model with seeded noise (synthetic mode only).


rule generate_synthetic:
    output:
        indentation="data_synthetic/indentation.csv",
        friction="data_synthetic/friction.csv",
        truth="data_synthetic/truth.json",
    params:
        seed=config["seed"],
        material=setup_from_config(config, truth=True),  # the set-up and the true Ẽ, κ
        loads_mN=config["loads_mN"],
        velocities_mm_s=config["velocities_mm_s"],
        indentation=config["indentation"],
        friction=config["friction"],
        scenes=config["scenes"],
        rtol=config["model"]["rtol"],
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/data/generate_synthetic.log",
    benchmark:
        "results/benchmarks/rules/generate_synthetic.tsv"
    script:
        "../scripts/generate_synthetic.py"
