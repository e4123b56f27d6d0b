#!/usr/bin/env python
"""Size and time of a run's ``predictions.parquet`` under candidate encodings (the measurement
behind :data:`sfem_sumo.run_schema.CODEC` and :func:`~sfem_sumo.run_schema.parquet_options`).

Reads the table of a run folder (any encoding), then writes it in memory with each candidate:
positions as float64 or float32, codecs snappy, lz4 and zstd (levels 1, 3, 9), the float
columns dictionary-encoded (pyarrow's default) or byte-stream split; ids always as
dictionaries. Prints one row per candidate: MB, MB per simulated hour (scaled by the rows' time
span), write and read seconds (process CPU time).

Usage: .venv/bin/python tools/bench/bench_codecs.py RUN_DIR/predictions.parquet
"""

from __future__ import annotations

import argparse
import io
import sys
import time
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from sfem_sumo.run_schema import PRED_XY, parquet_options  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("predictions", type=Path)
    a = ap.parse_args()
    table = pq.read_table(a.predictions, read_dictionary=["agent_id", "class"])
    times = table.column("time").to_numpy()
    hours = (times.max() - times.min() + 0.4) / 3600.0
    as64 = as32 = table
    for c in PRED_XY:
        i = table.schema.get_field_index(c)
        as64 = as64.set_column(i, c, table.column(c).cast(pa.float64()))
        as32 = as32.set_column(i, c, table.column(c).cast(pa.float32()))
    ids = [n for n in table.schema.names if n not in PRED_XY and n != "time"]
    print(f"{a.predictions}: {table.num_rows:,} rows over {hours * 3600:.0f} s simulated\n")
    print("| positions | codec | float columns | MB | MB per simulated hour | write (s) | read (s) |")
    print("|---|---|---|---|---|---|---|")
    candidates = [("float64", as64, "snappy", None, "dictionary")]
    for codec, level in (("snappy", None), ("lz4", None), ("zstd", 1), ("zstd", 3), ("zstd", 9)):
        for floats in ("dictionary", "byte-stream split"):
            candidates.append(("float32", as32, codec, level, floats))
    for name, tab, codec, level, floats in candidates:
        opts = {"compression": codec, "store_schema": False}
        if level is not None:
            opts["compression_level"] = level
        if floats == "byte-stream split":
            opts |= {"use_dictionary": ids, "use_byte_stream_split": [*PRED_XY, "time"]}
        buf = io.BytesIO()
        t0 = time.process_time()
        pq.write_table(tab, buf, **opts)
        write = time.process_time() - t0
        size = buf.tell()
        buf.seek(0)
        t0 = time.process_time()
        pq.read_table(buf)
        read = time.process_time() - t0
        chosen = " (chosen)" if name == "float32" and codec == "zstd" and level == 3 and floats != "dictionary" else ""
        print(f"| {name} | {codec}{'' if level is None else f' {level}'} | {floats}{chosen} | {size / 1e6:.1f} | "
              f"{size / 1e6 / hours:.0f} | {write:.2f} | {read:.2f} |", flush=True)
    assert parquet_options(as32.schema)["compression"] == "zstd"  # what the writer uses
    return 0


if __name__ == "__main__":
    sys.exit(main())
