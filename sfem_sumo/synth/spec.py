"""What one synthetic scenario is made of, drawn from a seeded random generator.

A :class:`ScenarioSpec` is plain data: the ``netgenerate`` arguments of the network, the edits
made to it (traffic lights, bus lanes), the options of ``netconvert`` (sidewalks, crossings,
bike lanes), the ``randomTrips.py`` demand of every class and the ``.sumocfg`` settings. The same
``(seed, index)`` always gives the same spec, so a scenario set is reproducible from its
command line alone.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from sfem_sumo.errors import UserError

#: Network kinds, the three generators of SUMO's ``netgenerate``.
KINDS: tuple[str, ...] = ("grid", "spider", "rand")
#: Network sizes (how many junctions, how long the streets).
SIZES: tuple[str, ...] = ("tiny", "small", "medium", "large")
#: Default step lengths of the generated configs, in seconds: those users have. 1 s and 0.5 s
#: do not divide the 0.4 s tick; the simulator then runs them at 0.4 s (see docs/sumo.md).
DEFAULT_STEP_LENGTHS: tuple[float, ...] = (1.0, 0.5, 0.2, 0.4)


@dataclass(frozen=True)
class ScenarioSpec:
    """One synthetic scenario, fully determined (no randomness left but SUMO's ``--seed``).

    Attributes:
        name: folder and file stem, e.g. ``"synth_003_grid"``.
        kind: ``"grid"``, ``"spider"`` or ``"rand"``.
        size: one of :data:`SIZES`.
        netgenerate_args: the generator's own options (kind, dimensions, lanes, speed, seed).
        tls_fraction: share of junctions with 3+ neighbours that get a traffic light.
        other_junction_type: type of the remaining junctions (``priority``,
            ``right_before_left``, ``allway_stop``).
        bus_lane_fraction: share of multi-lane edges whose rightmost road lane is bus-only.
        bike_lanes: ``netconvert --bikelanes.guess`` (else cyclists share the road lanes).
        bus_stops: place bus stops and make the buses stop at those on their route.
        ped_density, bike_density, car_density: ``randomTrips.py --insertion-density``
            (departures per hour per km of road) of walkers, cyclists and cars.
        bus_period: seconds between two bus departures (``randomTrips.py --period``).
        scale: SUMO's ``--scale`` on all demand.
        step_length: SUMO step length in the ``.sumocfg`` (s).
        time_to_teleport: SUMO's ``time-to-teleport`` (s).
        end: demand and simulation end (s).
        trips_seed: first ``randomTrips.py --seed`` (one per class: +0 .. +3).
    """

    name: str
    kind: str
    size: str
    netgenerate_args: tuple[str, ...]
    tls_fraction: float
    other_junction_type: str
    bus_lane_fraction: float
    bike_lanes: bool
    bus_stops: bool
    ped_density: float
    bike_density: float
    car_density: float
    bus_period: float
    scale: float
    step_length: float
    time_to_teleport: float
    end: float
    trips_seed: int

    def as_dict(self) -> dict:
        """JSON-friendly fields."""
        d = asdict(self)
        d["netgenerate_args"] = list(self.netgenerate_args)
        return d


def _r(x: float, nd: int = 1) -> float:
    return float(round(float(x), nd))


def _network_args(kind: str, size: str, rng: np.random.Generator) -> list[str]:
    """``netgenerate`` options for ``kind`` at ``size`` (dimensions drawn from ``rng``)."""
    level = SIZES.index(size)  # 0 tiny .. 3 large
    if kind == "grid":
        nx = int(rng.integers(2 + level, 4 + level))  # tiny 2-3 ... large 5-6 junctions a side
        ny = int(rng.integers(2 + level, 4 + level))
        args = [
            "--grid", "--grid.x-number", str(nx), "--grid.y-number", str(ny),
            "--grid.x-length", str(_r(rng.uniform(60, 90 + 30 * level))),
            "--grid.y-length", str(_r(rng.uniform(60, 90 + 30 * level))),
        ]
        if rng.random() < 0.6:
            args += ["--grid.attach-length", str(_r(rng.uniform(50, 120)))]
    elif kind == "spider":
        args = [
            "--spider", "--spider.arm-number", str(int(rng.integers(3 + level, 6 + level))),
            "--spider.circle-number", str(int(rng.integers(1 + (level + 1) // 2, 2 + level))),
            "--spider.space-radius", str(_r(rng.uniform(50, 80 + 20 * level))),
        ]
        if rng.random() < 0.4:
            args.append("--spider.omit-center")
        if rng.random() < 0.6:
            args += ["--spider.attach-length", str(_r(rng.uniform(50, 120)))]
    else:  # rand
        args = [
            "--rand", "--rand.iterations", str(int(rng.integers(6 + 14 * level, 10 + 20 * level))),
            "--rand.min-distance", str(_r(rng.uniform(40, 70))),
            "--rand.max-distance", str(_r(rng.uniform(120, 200))),
            "--rand.min-angle", str(_r(rng.uniform(30, 60))),
        ]
        if rng.random() < 0.3:
            args.append("--rand.grid")
    lanes = int(rng.choice([1, 1, 2, 2, 3]))
    args += ["--default.lanenumber", str(lanes)]
    if lanes > 1 and rng.random() < 0.5:
        args.append("--random-lanenumber")
    args += ["--default.speed", str(_r(rng.choice([8.33, 11.11, 13.89]) * rng.uniform(0.9, 1.0), 2))]
    if rng.random() < 0.3:
        args += ["--turn-lanes", "1"]
    args += ["--seed", str(int(rng.integers(0, 2**31 - 1)))]
    return args


def draw_spec(
    seed: int, index: int, kind: str, size: str, step_length: float, end: float = 600.0
) -> ScenarioSpec:
    """The spec of scenario ``index`` of a set made with ``seed`` (deterministic)."""
    rng = np.random.default_rng([int(seed), int(index), 0x5F3])
    net_args = _network_args(kind, size, rng)
    demand = float(rng.choice([0.5, 1.0, 1.0, 1.5, 2.0]))  # busy or quiet overall
    return ScenarioSpec(
        name=f"synth_{index:03d}_{kind}",
        kind=kind,
        size=size,
        netgenerate_args=tuple(net_args),
        tls_fraction=_r(rng.uniform(0.0, 0.8), 2),
        other_junction_type=str(rng.choice(["priority", "priority", "right_before_left", "allway_stop"])),
        bus_lane_fraction=_r(rng.choice([0.0, 0.0, 0.3, 0.6]), 2),
        bike_lanes=bool(rng.random() < 0.5),
        bus_stops=bool(rng.random() < 0.6),
        ped_density=_r(demand * rng.uniform(120, 480)),
        bike_density=_r(demand * rng.uniform(30, 120)),
        car_density=_r(demand * rng.uniform(60, 240)),
        bus_period=_r(rng.uniform(10, 40)),
        scale=_r(rng.uniform(0.7, 1.4), 2),
        step_length=float(step_length),
        time_to_teleport=float(rng.choice([90.0, 300.0])),
        end=float(end),
        trips_seed=int(rng.integers(0, 2**31 - 1)),
    )


# ------------------------------------------------------------------ option parsing


def _parse_names(text: str, option: str, allowed: tuple[str, ...], example: str) -> tuple[str, ...]:
    names = tuple(p.strip() for p in text.split(",") if p.strip())
    if not names:
        raise UserError(f"{option} {text!r}: expected a list such as {example}")
    unknown = [n for n in names if n not in allowed]
    if unknown:
        raise UserError(f"{option} {text!r}: unknown value {unknown[0]!r}; expected some of {','.join(allowed)}")
    if len(set(names)) != len(names):
        raise UserError(f"{option} {text!r}: values repeat")
    return names


def parse_kinds(text: str) -> tuple[str, ...]:
    """``"grid,spider,rand"`` -> the kinds (known, no repeats)."""
    return _parse_names(text, "--kinds", KINDS, "grid,spider,rand")


def parse_sizes(text: str) -> tuple[str, ...]:
    """``"small,medium"`` -> the sizes (known, no repeats)."""
    return _parse_names(text, "--sizes", SIZES, "small,medium,large")


def parse_step_lengths(text: str) -> tuple[float, ...]:
    """``"1,0.5,0.2,0.4"`` -> step lengths in seconds (positive, at most 1 s)."""
    parts = [p.strip() for p in text.split(",") if p.strip()]
    try:
        values = tuple(float(p) for p in parts)
    except ValueError:
        raise UserError(f"--step-lengths {text!r}: expected numbers such as 1,0.5,0.2,0.4") from None
    if not values:
        raise UserError(f"--step-lengths {text!r}: expected numbers such as 1,0.5,0.2,0.4")
    bad = [v for v in values if not (math.isfinite(v) and 0.01 <= v <= 1.0)]
    if bad:
        raise UserError(f"--step-lengths {text!r}: {bad[0]:g} s is outside 0.01..1 s")
    return values


def parse_split_counts(text: str, n: int) -> tuple[int, int, int]:
    """``"20,5,5"`` -> (train, val, test) network counts summing to ``n``."""
    parts = text.replace(":", ",").split(",")
    try:
        counts = tuple(int(p) for p in parts)
    except ValueError:
        raise UserError(f"--split {text!r}: expected three network counts train,val,test") from None
    if len(counts) != 3 or any(c < 0 for c in counts):
        raise UserError(f"--split {text!r}: expected three non-negative network counts train,val,test")
    if sum(counts) != n:
        raise UserError(f"--split {text!r}: counts sum to {sum(counts)}, not --networks {n}")
    return counts  # type: ignore[return-value]
