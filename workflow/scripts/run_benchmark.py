"""Rule run_benchmark: one benchmark script, `python bench_<name>.py --out TABLE [--quick|--full]`,
in a child process (an argument list, no shell), its output to the log.

BLAS and OpenMP are single-threaded in the child: Snakemake sets them to the job's `threads`
(2, so that the benchmark runs alone), and threaded BLAS on these small solves is several times
slower on a 2-core machine (README, Tests and benchmarks)."""
import os
import subprocess
import sys

flags = {"quick": ["--quick"], "full": ["--full"], "report": []}[snakemake.params.case_set]
env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", MKL_NUM_THREADS="1")
with open(snakemake.log[0], "w") as log:
    done = subprocess.run([sys.executable, snakemake.input.script, "--out", snakemake.output.table, *flags],
                          stdout=log, stderr=subprocess.STDOUT, env=env)
sys.exit(done.returncode)
