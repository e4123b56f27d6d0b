"""Units and time step of a data directory.

SDD (pixels): one processed frame is 10 video frames at about 30 fps, i.e. 1/3 s (the papers call
the protocol 2.5 fps; the files are what they are, see ``../shared/sdd/README.md``). Synthetic
SUMO data carries a ``meta.json`` (units "m", time step 0.4 s) in its directory or the one above.
"""

from __future__ import annotations

import json
from pathlib import Path

import yaml

from sfem_sumo.data.spec import DataSpec
from sfem_sumo.errors import UserError

SDD_TIME_STEP = 1.0 / 3.0


def find_meta(data_dir: str | Path) -> dict | None:
    """The ``meta.json`` describing ``data_dir`` (in it or its parent), or ``None``."""
    d = Path(data_dir)
    for candidate in (d / "meta.json", d.parent / "meta.json"):
        if candidate.is_file():
            try:
                return json.loads(candidate.read_text())
            except json.JSONDecodeError as exc:
                raise UserError(f"{candidate}: not valid JSON ({exc.msg} at line {exc.lineno})") from None
    return None


def sdd_scales(path: str | Path) -> dict[str, float]:
    """``estimated_scales.yaml`` -> ``{"stan_<scene>_<N>": metres per pixel}``."""
    table = yaml.safe_load(Path(path).read_text())
    return {
        f"stan_{scene}_{video.removeprefix('video')}": float(v["scale"])
        for scene, videos in table.items()
        for video, v in videos.items()
    }


def data_spec_for(data_dir: str | Path, files: tuple[str, ...] = ()) -> DataSpec:
    """Units of a data directory: from its ``meta.json`` when present, else SDD pixels.

    For SDD, ``meters_per_unit`` is the mean estimated scale of the given files when an
    ``estimated_scales.yaml`` sits beside the split folders.
    """
    meta = find_meta(data_dir)
    if meta is not None:
        return DataSpec(
            units=str(meta.get("units", "m")),
            time_step=float(meta.get("time_step", 0.4)),
            meters_per_unit=1.0 if meta.get("units", "m") == "m" else meta.get("meters_per_unit"),
        )
    scales_file = Path(data_dir).parent / "estimated_scales.yaml"
    mpu = None
    if scales_file.is_file() and files:
        scales = sdd_scales(scales_file)
        known = [scales[Path(f).stem] for f in files if Path(f).stem in scales]
        mpu = float(sum(known) / len(known)) if known else None
    return DataSpec(units="px", time_step=SDD_TIME_STEP, meters_per_unit=mpu)
