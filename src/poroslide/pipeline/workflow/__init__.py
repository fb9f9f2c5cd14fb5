"""What Snakemake, the rules' scripts and the notebook runner use: the configuration and its schema
defaults, dataset files and the one atomic writer, notebook execution, the jobs' times."""
