"""Self-describing checkpoints: format version, model config, class map, units, weights.

A checkpoint is a plain dict of primitives and tensors, saved with ``torch.save`` and loaded with
``weights_only=True`` (so it cannot run code). Keys:

- ``format``: "sfem-sumo-checkpoint", ``format_version``: int;
- ``model``: "SFEMGCN" (or a baseline name), ``model_config``: dict;
- ``class_names``: list of class names in id order;
- ``units``: "px" or "m"; ``time_step``: seconds per step of the training data;
  ``meters_per_unit``: float or None (e.g. SDD's estimated scale, when known);
- ``state_dict``; ``info``: free-form dict (training data, epoch, val metrics, ...);
- ``sampling_calibration`` (optional): the radial calibration of the ``calibrated`` sampling
  scheme (:class:`sfem_sumo.nets.calibration.RadialCalibration` as plain tensors), written by
  ``sfem-sumo calibrate``;
- ``road_head`` (optional): the road head of the mean paths on lanes
  (:class:`sfem_sumo.nets.road_head.RoadHead`: ``config``, ``state_dict``, ``info``), written by
  ``sfem-sumo train-road``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import torch

from sfem_sumo.classes import CLASS_NAMES
from sfem_sumo.data.spec import DataSpec
from sfem_sumo.errors import UserError
from sfem_sumo.nets.calibration import RadialCalibration

FORMAT = "sfem-sumo-checkpoint"
FORMAT_VERSION = 1


@dataclass
class LoadedCheckpoint:
    model: torch.nn.Module
    data: DataSpec
    info: dict = field(default_factory=dict)
    model_name: str = "SFEMGCN"
    #: the ``calibrated`` sampling scheme's table, when the checkpoint carries one
    calibration: RadialCalibration | None = None
    #: the road head (:class:`~sfem_sumo.nets.road_head.RoadHead`), when the checkpoint carries one
    road_head: torch.nn.Module | None = None


def build_model(name: str, config: dict) -> torch.nn.Module:
    """Instantiate a model by name from a plain config dict."""
    from sfem_sumo.nets.registry import build

    return build(name, config)


def save_checkpoint(
    path: str | Path,
    model: torch.nn.Module,
    data: DataSpec,
    info: dict | None = None,
    calibration: RadialCalibration | None = None,
) -> None:
    """Write a checkpoint atomically (with ``calibration``, for the ``calibrated`` sampling scheme)."""
    path = Path(path)
    payload = {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "model": type(model).__name__,
        "model_config": model.cfg.to_dict(),
        "class_names": list(CLASS_NAMES),
        "units": data.units,
        "time_step": float(data.time_step),
        "meters_per_unit": data.meters_per_unit,
        "state_dict": {k: v.detach().cpu() for k, v in model.state_dict().items()},
        "info": info or {},
    }
    if calibration is not None:
        payload["sampling_calibration"] = calibration.to_dict()
    from sfem_sumo import io

    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UserError(f"{path}: cannot write the checkpoint ({exc.strerror or exc})") from None
    io.atomic_write(path, lambda fh: torch.save(payload, fh))  # a full disk: DiskFull, one line


def load_checkpoint(path: str | Path, device: str | torch.device = "cpu") -> LoadedCheckpoint:
    """Load a checkpoint (``weights_only=True``); a file that is not one raises :class:`UserError`."""
    path = Path(path)
    if not path.is_file():
        raise UserError(f"{path}: checkpoint not found")
    try:
        payload = torch.load(path, map_location=device, weights_only=True)
    except Exception as exc:  # pickle errors, truncated files, foreign formats
        raise UserError(f"{path}: not a readable sfem-sumo checkpoint ({type(exc).__name__})") from None
    if not isinstance(payload, dict) or payload.get("format") != FORMAT:
        raise UserError(f"{path}: not an sfem-sumo checkpoint (missing format marker)")
    if payload.get("format_version") != FORMAT_VERSION:
        raise UserError(
            f"{path}: checkpoint format version {payload.get('format_version')} is not supported "
            f"(this sfem-sumo reads version {FORMAT_VERSION})"
        )
    _check_fields(path, payload)
    if list(payload["class_names"]) != list(CLASS_NAMES):
        raise UserError(f"{path}: checkpoint class map {payload['class_names']} differs from {list(CLASS_NAMES)}")
    bad = [k for k, v in payload["state_dict"].items()
           if not isinstance(v, torch.Tensor) or (v.is_floating_point() and not bool(torch.isfinite(v).all()))]
    if bad:
        raise UserError(f"{path}: checkpoint weights {', '.join(bad[:3])} are not finite tensors (NaN or inf)")
    try:
        model = build_model(payload["model"], payload["model_config"])
        model.load_state_dict(payload["state_dict"])
    except UserError as exc:
        raise UserError(f"{path}: {exc}") from None
    except Exception as exc:  # noqa: BLE001 - any config the model rejects (wrong types, sizes)
        raise UserError(f"{path}: checkpoint does not match its model ({' '.join(str(exc).split())[:300]})") from None
    model.to(device).eval()
    data = DataSpec(
        units=payload["units"], time_step=float(payload["time_step"]), meters_per_unit=payload.get("meters_per_unit")
    )
    return LoadedCheckpoint(
        model=model, data=data, info=dict(payload.get("info", {})), model_name=payload["model"],
        calibration=_calibration(path, payload, model), road_head=_road_head(path, payload),
    )


def _road_head(path: Path, payload: dict):
    """The checkpoint's road head, or ``None``; ``UserError`` if malformed."""
    stored = payload.get("road_head")
    if stored is None:
        return None
    from sfem_sumo.nets.road_head import RoadHead, RoadHeadConfig

    try:
        head = RoadHead(RoadHeadConfig(**stored["config"]))
        head.load_state_dict(stored["state_dict"])
    except Exception as exc:  # noqa: BLE001 - any malformed entry
        raise UserError(f"{path}: checkpoint road_head is malformed ({' '.join(str(exc).split())[:200]})") from None
    return head.eval()


def with_road_head(base: str | Path, out: str | Path, head: torch.nn.Module, info: dict) -> None:
    """Write ``out``: the checkpoint ``base`` with ``head`` as its road head (replacing any)."""
    from sfem_sumo.io import atomic_write

    base = Path(base)
    load_checkpoint(base)  # checked as any checkpoint
    payload = torch.load(base, map_location="cpu", weights_only=True)
    payload["road_head"] = {"config": head.cfg.to_dict(), "info": info,
                            "state_dict": {k: v.detach().cpu() for k, v in head.state_dict().items()}}
    payload.setdefault("info", {})["road_head"] = info
    atomic_write(Path(out), lambda f: torch.save(payload, f))


def _calibration(path: Path, payload: dict, model: torch.nn.Module) -> RadialCalibration | None:
    """The checkpoint's sampling calibration, checked against the model; ``UserError`` if malformed."""
    stored = payload.get("sampling_calibration")
    if stored is None:
        return None
    try:
        cal = RadialCalibration.from_dict(stored)
    except (KeyError, TypeError, AttributeError, ValueError) as exc:
        raise UserError(f"{path}: checkpoint sampling_calibration is malformed ({exc})") from None
    pred_len = getattr(model.cfg, "pred_len", cal.n_steps)
    if cal.n_steps != int(pred_len):
        raise UserError(f"{path}: sampling_calibration covers {cal.n_steps} steps, the model predicts {pred_len}")
    return cal


#: required fields of a checkpoint and the types they must have
_FIELDS: dict[str, tuple[type, ...]] = {
    "model": (str,),
    "model_config": (dict,),
    "class_names": (list, tuple),
    "units": (str,),
    "time_step": (int, float),
    "state_dict": (dict,),
}


def _check_fields(path: Path, payload: dict) -> None:
    """:class:`UserError` naming the first missing or wrongly typed field."""
    for key, types in _FIELDS.items():
        if key not in payload:
            raise UserError(f"{path}: checkpoint field {key!r} is missing")
        value = payload[key]
        if not isinstance(value, types) or isinstance(value, bool):
            raise UserError(
                f"{path}: checkpoint field {key!r} is a {type(value).__name__}, expected "
                f"{' or '.join(t.__name__ for t in types)}"
            )
    if payload["units"] not in ("px", "m"):
        raise UserError(f"{path}: checkpoint units {payload['units']!r} (expected 'px' or 'm')")
    step = float(payload["time_step"])
    if not (step > 0 and math.isfinite(step)):
        raise UserError(f"{path}: checkpoint time_step {payload['time_step']!r} is not a positive number")
    mpu = payload.get("meters_per_unit")
    if mpu is not None and (not isinstance(mpu, (int, float)) or isinstance(mpu, bool) or not (mpu > 0 and math.isfinite(mpu))):
        raise UserError(f"{path}: checkpoint meters_per_unit {mpu!r} is not a positive number or None")
    if not isinstance(payload.get("info", {}), dict):
        raise UserError(f"{path}: checkpoint field 'info' is a {type(payload['info']).__name__}, expected dict")
