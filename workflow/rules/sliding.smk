# Permeability from sliding: the paper's friction peaks read as v_c, and the calibration
# of the sliding fit (coverage of v_c and κ over replicate noisy copies of one clean dataset, and
# over replicate datasets whose radii are measured on rendered images, one job per camera).


rule sliding_paper:
    output:
        table="results/fit/sliding_paper.csv",
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/fit/sliding_paper.log",
    benchmark:
        "results/benchmarks/rules/sliding_paper.tsv"
    script:
        "../scripts/fit_sliding_paper.py"


rule sliding_image_replicates:
    output:
        rows="results/sliding/image_replicates_camera{camera}.csv",
    wildcard_constraints:
        camera=r"\d+",
    params:
        material=setup_from_config(config, truth=True),
        loads_mN=config["loads_mN"],
        velocities_mm_s=config["velocities_mm_s"],
        n=config["sliding"]["images"]["n"],
        camera=lambda wildcards: config["sliding"]["images"]["cameras"][int(wildcards.camera)],
        pixel_um=config["scenes"]["pixel_um"],
        crescent_gap_nm=config["scenes"]["crescent_gap_nm"],
        noise_Ft_rel=config["friction"]["noise_Ft_rel"],
        mode=config["sliding"]["friction"],
        alpha0=config["friction"]["alpha0"],
        friction=config["friction"],
        rtol=config["model"]["rtol"],
        seed=config["seed"],
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/sliding/image_replicates_camera{camera}.log",
    benchmark:
        "results/benchmarks/rules/sliding_image_replicates_camera{camera}.tsv"
    script:
        "../scripts/fit_sliding_image_replicates.py"


rule sliding_replicates:
    input:
        images=expand("results/sliding/image_replicates_camera{camera}.csv",
                      camera=range(len(config["sliding"]["images"]["cameras"]))),
    output:
        replicates="results/sliding/replicates.csv",
        coverage="results/sliding/coverage.csv",
    params:
        material=setup_from_config(config, truth=True),
        loads_mN=config["loads_mN"],
        velocities_mm_s=config["velocities_mm_s"],
        n=config["replicates"]["n"],
        noise_ab_um=config["sliding"]["noise_ab_um"],
        noise_Ft_rel=config["friction"]["noise_Ft_rel"],
        mode=config["sliding"]["friction"],
        alpha0=config["friction"]["alpha0"],
        friction=config["friction"],
        rtol=config["model"]["rtol"],
    conda:
        "../envs/poroslide.yaml"
    log:
        "logs/sliding/replicates.log",
    benchmark:
        "results/benchmarks/rules/sliding_replicates.tsv"
    script:
        "../scripts/fit_sliding_replicates.py"
