"""The single table of road-user classes.

Every part of the project speaks in class ids 0..5. SDD labels and SUMO vehicle classes are mapped
here and nowhere else.

SUMO mapping: every vClass SUMO knows (``sumo --help`` / "Vehicle Abstract Classes", SUMO 1.2x)
is either mapped (:data:`SUMO_VCLASS_TO_ID`) or skipped with a reason
(:data:`SUMO_VCLASS_SKIPPED`); :func:`sumo_skip_reason` explains any other name.

- walking persons -> Pedestrian (a person riding a vehicle is not an agent; the vehicle is);
  ``pedestrian`` and ``wheelchair`` vehicles -> Pedestrian (sidewalk, walking speed);
- ``bicycle`` -> Biker;
- ``passenger``, ``ignoring`` (a vehicle that ignores lane access restrictions; published
  scenarios such as Bologna's use it for cars), ``taxi``, ``private``, ``evehicle``,
  ``emergency``, ``authority``, ``hov``, ``army``, ``vip`` -> Car;
- ``bus``, ``coach``, ``trolleybus`` -> Bus;
- ``scooter`` -> Skater (small, fast, kerb-agnostic like SDD's skateboarders);
- ``delivery`` and ``custom1`` -> Cart (SDD's golf carts: small utility vehicles on campus paths).

Skipped (no SDD counterpart, see :data:`SUMO_VCLASS_SKIPPED`): trucks and trailers, motorcycles
and mopeds, rail vehicles, ships, aircraft and drones, ``custom2``. The simulator counts skipped
agents per vClass and the run folder says why each was skipped.
"""

from __future__ import annotations

from types import MappingProxyType

#: Class names in id order. Id = index. Order follows the SDD split's class frequency.
CLASS_NAMES: tuple[str, ...] = ("Pedestrian", "Biker", "Car", "Bus", "Skater", "Cart")
NUM_CLASSES: int = len(CLASS_NAMES)

PEDESTRIAN, BIKER, CAR, BUS, SKATER, CART = range(NUM_CLASSES)

#: SDD label -> class id.
SDD_LABEL_TO_ID = MappingProxyType({name: i for i, name in enumerate(CLASS_NAMES)})

#: SUMO vClass -> class id. Persons are handled separately (walking persons are pedestrians).
SUMO_VCLASS_TO_ID = MappingProxyType(
    {
        "pedestrian": PEDESTRIAN,
        "bicycle": BIKER,
        "wheelchair": PEDESTRIAN,
        "passenger": CAR,
        "ignoring": CAR,
        "taxi": CAR,
        "private": CAR,
        "evehicle": CAR,
        "emergency": CAR,
        "authority": CAR,
        "hov": CAR,
        "army": CAR,
        "vip": CAR,
        "bus": BUS,
        "coach": BUS,
        "trolleybus": BUS,
        "scooter": SKATER,
        "delivery": CART,
        "custom1": CART,
    }
)


_HEAVY = "heavy goods vehicle: no SDD counterpart"
_MOTOR = "powered two-wheeler: no SDD counterpart (faster than SDD's bikers, on the road)"
_RAIL = "rail vehicle: no SDD counterpart (runs on tracks)"
_OFFROAD = "not a road user"

#: SUMO vClass -> why it is skipped (every other vClass of SUMO's list is mapped above).
SUMO_VCLASS_SKIPPED = MappingProxyType(
    {
        "truck": _HEAVY,
        "trailer": _HEAVY,
        "motorcycle": _MOTOR,
        "moped": _MOTOR,
        "tram": _RAIL,
        "rail_urban": _RAIL,
        "rail": _RAIL,
        "rail_electric": _RAIL,
        "rail_fast": _RAIL,
        "subway": _RAIL,
        "cable_car": _RAIL,
        "ship": _OFFROAD,
        "container": _OFFROAD,
        "aircraft": _OFFROAD,
        "drone": _OFFROAD,
        "custom2": "user-defined class without an agreed meaning (custom1 is mapped to Cart)",
    }
)


def sumo_skip_reason(vclass: str) -> str:
    """Why agents of ``vclass`` are not predicted (for the run folder)."""
    return SUMO_VCLASS_SKIPPED.get(vclass, f"vClass {vclass!r} is not in SUMO's list known to this version")


def class_id(label: str) -> int:
    """Class id of an SDD label (exact, case-sensitive). Raises ``KeyError`` for unknown labels."""
    return SDD_LABEL_TO_ID[label]


def sumo_class_id(vclass: str) -> int | None:
    """Class id of a SUMO vehicle class, or ``None`` when it has no SDD counterpart."""
    return SUMO_VCLASS_TO_ID.get(vclass)
