"""Rule explorer: the offline explorer page, opened with this run's set-up and material."""
import json
from pathlib import Path

from poroslide.pipeline.report import explorer
from poroslide.pipeline.workflow import io, joblog

joblog.to_log(snakemake.log[0])
truth = json.loads(Path(snakemake.input.truth).read_text()) if "truth" in snakemake.input.keys() else None
setup = explorer.run_setup(io.read_friction(snakemake.input.friction),
                           json.loads(Path(snakemake.input.material).read_text()), truth)
page = explorer.write_page(snakemake.output.page, **setup)
print(f"{page}: {page.stat().st_size} bytes; {setup['source']}")
