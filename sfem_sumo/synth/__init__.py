"""Synthetic SUMO scenarios for training data: networks from ``netgenerate`` (grid, spider,
random) with sidewalks, crossings, traffic lights, bus lanes and stops, and ``randomTrips.py``
demand for walkers, cyclists, cars and buses (``sfem-sumo synth``)."""

from sfem_sumo.synth.build import (
    SynthConfig,
    assign_network_splits,
    build_scenario,
    specs_of,
    synth,
)
from sfem_sumo.synth.spec import (
    DEFAULT_STEP_LENGTHS,
    KINDS,
    SIZES,
    ScenarioSpec,
    draw_spec,
    parse_kinds,
    parse_sizes,
    parse_split_counts,
    parse_step_lengths,
)

__all__ = [
    "DEFAULT_STEP_LENGTHS",
    "KINDS",
    "SIZES",
    "ScenarioSpec",
    "SynthConfig",
    "assign_network_splits",
    "build_scenario",
    "draw_spec",
    "parse_kinds",
    "parse_sizes",
    "parse_split_counts",
    "parse_step_lengths",
    "specs_of",
    "synth",
]
