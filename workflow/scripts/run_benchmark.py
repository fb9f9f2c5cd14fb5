"""Rule run_benchmark: one benchmarks/bench_<name>.py, run without a shell (paths are arguments)."""
import os
import subprocess
import sys

args = [sys.executable, snakemake.input.script, "--out", snakemake.output.table]
if snakemake.params.quick:
    args.append("--quick")
with open(snakemake.log[0], "w") as log:
    done = subprocess.run(args, stdout=log, stderr=subprocess.STDOUT, env=dict(os.environ, OPENBLAS_NUM_THREADS="1"))
sys.exit(done.returncode)
