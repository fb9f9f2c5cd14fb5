"""Rule figure_tables: the power laws the figures draw (Fig. 2 guides and Fig. 5 arrows; Fig. 6 fit below Pe = 1)."""
import sys

import pandas as pd

from poroslide.pipeline import io
from poroslide.pipeline.report import friction_power_laws, peclet_power_law

sys.stderr = sys.stdout = open(snakemake.log[0], "w")
laws = friction_power_laws(io.read_friction(snakemake.input.friction))
io.write_csv(laws, snakemake.output.friction_power_laws)
pe = peclet_power_law(pd.read_csv(snakemake.input.peclet))
io.write_csv(pe, snakemake.output.peclet_power_law)
print(laws.to_string())
print(pe.to_string())
