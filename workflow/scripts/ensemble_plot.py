"""Ensemble figures E1 (exceedance curves), E2 (paired-difference histograms) and E3
(tyre-sweep distributions) from the tables of ensemble_compare / ensemble_tyre_sweeps
(no simulation here)."""
import logging
from pathlib import Path

from bridgevib import plotting
from bridgevib.claims import PAPER_TYRE_PERCENT
from bridgevib.ensemble import read_realisations, select_figure_part

sm = snakemake  # noqa: F821
logging.basicConfig(filename=sm.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
stem = Path(sm.output.png).with_suffix("")
if sm.params.figure == "figE1":
    part = sm.wildcards.part  # one figure per part: the Yang beam, each Luping vehicle
    fig = plotting.ensemble_exceedance_figure(select_figure_part(read_realisations(sm.input.exceedance), part),
                                              select_figure_part(read_realisations(sm.input.codes), part))
elif sm.params.figure == "figE2":
    fig = plotting.ensemble_histogram_figure(read_realisations(sm.input.paired))
else:
    fig = plotting.ensemble_tyre_sweep_figure(read_realisations(sm.input.changes),
                                              {p: v for p, (_, v) in PAPER_TYRE_PERCENT.items()})
plotting.save(fig, stem)
logging.info("wrote %s.png/.pdf", stem)
