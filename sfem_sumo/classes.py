"""The single table of road-user classes.

Every part of the project speaks in class ids 0..5. SDD labels and SUMO vehicle classes are mapped
here and nowhere else.

SUMO mapping (choices documented in ``docs/classes.md``):

- walking persons -> Pedestrian (a person riding a vehicle is not an agent; the vehicle is);
- ``bicycle`` -> Biker;
- ``passenger``, ``taxi``, ``private``, ``evehicle``, ``emergency``, ``authority``, ``hov``,
  ``army``, ``vip`` -> Car;
- ``bus``, ``coach``, ``trolleybus`` -> Bus;
- ``scooter`` -> Skater (small, fast, kerb-agnostic like SDD's skateboarders);
- ``delivery`` and ``custom1`` -> Cart (SDD's golf carts: small utility vehicles on campus paths).

Anything else (trucks, trams, trains, motorcycles, ...) has no SDD counterpart and is skipped and
counted by the simulator interface.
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
        "passenger": CAR,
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


def class_id(label: str) -> int:
    """Class id of an SDD label (exact, case-sensitive). Raises ``KeyError`` for unknown labels."""
    return SDD_LABEL_TO_ID[label]


def sumo_class_id(vclass: str) -> int | None:
    """Class id of a SUMO vehicle class, or ``None`` when it has no SDD counterpart."""
    return SUMO_VCLASS_TO_ID.get(vclass)
