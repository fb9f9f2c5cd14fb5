"""Rule contact_fields: stress and pressure maps, contact line and profiles at one Pe."""

from poroslide.pipeline.derived.analysis import field_tables
from poroslide.pipeline.workflow import io, joblog

joblog.to_log(snakemake.log[0])
grid, line, profile, meta = field_tables(float(snakemake.wildcards.pe), n_grid=snakemake.params.n_grid,
                                         rtol=snakemake.params.rtol)
io.write_csv(grid, snakemake.output.grid)
io.write_csv(line, snakemake.output.line)
io.write_csv(profile, snakemake.output.profile)
io.write_json(meta, snakemake.output.meta)
print(meta)
