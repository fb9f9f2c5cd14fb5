# Under the SLURM executor (workflow/profiles/slurm), check before anything is submitted that
# SLURM's commands are here, its controller answers and every partition asked for exists; one
# line saying what is missing instead of every job failing (or the run waiting) later.
import ast
import shutil
import subprocess
import sys


def _resource_value(res):
    """The value of a profile/CLI resource (kept as its expression text until a job evaluates it)."""
    raw = getattr(res, "raw", res)
    try:
        return ast.literal_eval(raw) if isinstance(raw, str) else raw
    except (ValueError, SyntaxError):
        return raw  # a bare word, as Snakemake reads it


def _asked_partitions():
    """{partition: where it is set} from default-resources and set-resources (profile or CLI)."""
    rs = workflow.resource_settings
    asked = {}
    sources = [("default-resources", rs.default_resources or {})]
    sources += [(f"set-resources {rule}", res) for rule, res in (rs.overwrite_resources or {}).items()]
    for where, resources in sources:
        if "slurm_partition" in resources:
            value = _resource_value(resources["slurm_partition"])
            if value:
                asked.setdefault(str(value), where)
    return asked


def _slurm(*args):
    p = subprocess.run(list(args), capture_output=True, text=True, timeout=60)
    if p.returncode != 0:
        msg = (p.stderr.strip() or p.stdout.strip()).splitlines()
        why = msg[-1] if msg else f"exit status {p.returncode}"
        sys.exit(f"SLURM error: `{' '.join(args)}` failed: {why}")
    return p.stdout


def check_slurm():
    missing = [cmd for cmd in ("sbatch", "squeue", "sinfo", "scontrol") if shutil.which(cmd) is None]
    if missing:
        sys.exit(f"SLURM error: {', '.join(missing)} not found on PATH: the slurm profile submits every job "
                 "with sbatch and follows it with squeue; run on a SLURM login node, or locally with -j2")
    names = _slurm("sinfo", "--noheader", "--format=%P").split()
    available = {n.rstrip("*") for n in names}
    for partition, where in _asked_partitions().items():
        if partition not in available:
            sys.exit(f"SLURM error: partition '{partition}' (slurm_partition in {where}) does not exist; "
                     f"partitions here: {', '.join(sorted(names)) or 'none'}")
    if not _asked_partitions() and not any(n.endswith("*") for n in names):
        sys.exit("SLURM error: no slurm_partition set and this cluster has no default partition; set "
                 "slurm_partition under default-resources in the profile "
                 f"(partitions here: {', '.join(names)})")
    # without accounting only squeue sees jobs; the plugin still polls with sacct when asked to, or
    # when MinJobAge (how long squeue keeps finished jobs) < 3 x its first poll delay: a silent hang
    status = getattr(workflow.executor_settings, "status_command", None)
    first_poll = getattr(workflow.executor_settings, "init_seconds_before_status_checks", None) or 40
    lines = _slurm("scontrol", "show", "config").splitlines()
    conf = {k.strip(): v.strip() for k, v in (line.split("=", 1) for line in lines if "=" in line)}
    min_age = conf.get("MinJobAge", "").split(" ")[0]
    min_age = int(min_age) if min_age.isdigit() else 300
    if conf.get("AccountingStorageType") == "accounting_storage/none" and shutil.which("sacct"):
        if status != "squeue":
            sys.exit(f"SLURM error: this cluster has no accounting, so sacct sees no job: set "
                     f"slurm-status-command: squeue (it is {status})")
        if min_age < 3 * first_poll:
            sys.exit(f"SLURM error: this cluster has no accounting and MinJobAge={min_age} s < 3 x "
                     f"slurm-init-seconds-before-status-checks ({first_poll} s), so the plugin would poll "
                     "with sacct, which sees no job: lower that setting")


onstart:
    # the workflow's one onstart handler (Snakemake keeps only the last one defined).
    # the executor is known only once the run starts (not while the Snakefile is read); onstart runs
    # after the DAG is built and before the first job is submitted, never in a dry run
    remove_partial_files()  # common.smk
    if getattr(workflow.executor_plugin, "name", None) == "slurm" and workflow.is_main_process:
        check_slurm()
