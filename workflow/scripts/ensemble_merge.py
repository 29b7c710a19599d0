"""Reduction of one case: its chunks in seed order -> realisations.csv (exact floats),
summary.csv (describe with bootstrap CIs of every column) and case.json."""
import logging
from pathlib import Path

from bridgevib.case import case_from_dict
from bridgevib.ensemble import (case_info, jtg_d60_impact_factor, merge_chunks, read_realisations, summary_table,
                                write_realisations)
from bridgevib.io import write_json

sm = snakemake  # noqa: F821
logging.basicConfig(filename=sm.log[0], level=logging.INFO, format="%(asctime)s %(message)s")
spec = sm.params.spec
frame = merge_chunks([read_realisations(p) for p in sm.input.chunks], sm.params.seeds)
logging.info("%s: %d chunks, %d realisations", sm.wildcards.case, len(sm.input.chunks), len(frame))
info = case_info(case_from_dict(spec["case"]), spec.get("measured_frequency_hz"))
if sm.params.frequency is not None:  # config override: ensembles.luping.fundamental_frequency_hz
    info.update({"model_frequency_hz": info["fundamental_frequency_hz"],
                 "fundamental_frequency_hz": float(sm.params.frequency),
                 "jtg_d60_impact": float(jtg_d60_impact_factor(float(sm.params.frequency)))})
write_realisations(Path(sm.output.realisations), frame)
write_realisations(Path(sm.output.summary), summary_table(frame))
write_json(Path(sm.output.info), {"case": sm.wildcards.case, **{k: v for k, v in spec.items() if k != "case"},
                                  "n": len(frame), "seeds": [int(frame.seed.min()), int(frame.seed.max())],
                                  **info, "case_input": spec["case"]})
logging.info("f1 = %.4g Hz, JTG D60 mu = %.4g", info["fundamental_frequency_hz"], info["jtg_d60_impact"])
