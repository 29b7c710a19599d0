"""Tyre-sweep ensembles (Figs. 6-7): peaks per factor, the paired change from the lowest
to the highest factor, and its statistics, from the merged realisations (no simulation)."""
import logging
from pathlib import Path

from bridgevib.claims import PAPER_TYRE_PERCENT
from bridgevib.ensemble import markdown_table, read_realisations, tyre_sweep_tables, write_realisations
from bridgevib.io import write_text

sm = snakemake  # noqa: F821
logging.basicConfig(filename=sm.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
names, specs = list(sm.params.names), dict(sm.params.specs)
real = {n: read_realisations(p) for n, p in zip(names, sm.input.realisations)}
peaks, changes, summary = tyre_sweep_tables(real, specs)
write_realisations(Path(sm.output.peaks), peaks)
write_realisations(Path(sm.output.changes), changes)
write_realisations(Path(sm.output.summary), summary)
show = summary.copy()
show["paper_percent"] = [PAPER_TYRE_PERCENT[p][1].get(r) for p, r in zip(show["parameter"], show["roughness"])]
write_text(Path(sm.output.md),
           "# Tyre sweeps over road realisations (Figs. 6–7, patch contact)\n\n"
           "change = 100·(peak(factor_high)/peak(factor_low) − 1) with the same road; mean with a bootstrap 95 % "
           "CI (mean_lo … mean_hi); share_positive: realisations where the higher factor gives more deflection; "
           "wilcoxon_p: two-sided signed-rank test of a zero median; paper_percent: the paper's value from one "
           "realisation (— where the paper gives none).\n\n"
           + markdown_table(show[["reading", "parameter", "roughness", "n", "mean_change_percent", "mean_lo",
                                  "mean_hi", "p05", "p50", "p95", "share_positive", "wilcoxon_p", "paper_percent"]]))
logging.info("%d sweeps, %d realisations each", len(summary), int(summary["n"].min()) if len(summary) else 0)
