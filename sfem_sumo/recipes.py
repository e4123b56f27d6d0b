"""Named training recipes: the settings of each shipped model, chosen with ``train --recipe``.

A recipe fills every training option the user did not give on the command line (options given
explicitly win) and puts its model settings under the user's ``--set`` overrides. The
checkpoint records the recipe's name (``info["data"]["recipe"]``).

=========  ==============================================================================
``paper``  the paper's SFEM-GCN schedule: SGD lr 0.01 -> 0.002 after 150 of 250 epochs,
           batch 128, NLL; the model as the paper describes it (``model/sfem_gcn_sdd_paper.md``
           trains it for 60 epochs)
``sdd``    the shipped SDD product model (``model/sfem_gcn_sdd.md``): the paper's schedule,
           order-independent TXP-CNN, a velocity residual over 4 steps with a learned prior
           (32 units, 1 layer) giving the mean path, fitted first for 15 epochs
``sumo``   the shipped SUMO model (``model/sfem_gcn_sumo.md``): 12 epochs (decay after 8),
           windows every 40 frames in 20 m neighbourhoods, selected on NLL; the class-aware
           kinematic prior with a learned prior (64 units, 2 layers) for the mean path, a 20 m
           interaction radius; one thread
=========  ==============================================================================
"""

from __future__ import annotations

from dataclasses import dataclass, field

from sfem_sumo.errors import UserError


@dataclass(frozen=True)
class Recipe:
    """Training options (``train`` option dest -> value) and model settings (``--set`` items)."""

    name: str
    options: dict = field(default_factory=dict)
    model_set: tuple[str, ...] = ()


RECIPES: dict[str, Recipe] = {
    "paper": Recipe("paper"),
    "sdd": Recipe(
        "sdd",
        options={"epochs": 250, "lr_decay_epoch": 150, "prior_epochs": 15, "prior_lr": 3e-3, "threads": 1},
        model_set=("txp_agent_kernel=1", "velocity_residual=true", "residual_steps=4", "prior_net_hidden=32",
                   "prior_net_layers=1", "graph_mean=false"),
    ),
    "sumo": Recipe(
        "sumo",
        options={"epochs": 12, "lr_decay_epoch": 8, "window_stride": 40, "scene_radius": 20.0, "max_scene": 64,
                 "select_on": "NLL", "prior_epochs": 10, "threads": 1},
        model_set=("txp_agent_kernel=1", "velocity_residual=true", "interaction_radius=20",
                   "prior_mean_steps=[4,1,1,1,1,1]", "prior_accel_damping=[0,0.5,0.5,0.75,0.25,0]",
                   "prior_accel_lag=2", "prior_net_hidden=64", "prior_net_layers=2", "graph_mean=false"),
    ),
}


def get_recipe(name: str) -> Recipe:
    """The recipe called ``name``; :class:`UserError` naming the known ones otherwise."""
    if name not in RECIPES:
        raise UserError(f"--recipe {name!r}: unknown; choose one of {', '.join(RECIPES)}")
    return RECIPES[name]


def apply_recipe(recipe: Recipe, given: dict, defaults: dict, user_set: list[str]) -> tuple[dict, list[str]]:
    """The training options and ``--set`` list a run uses.

    Args:
        given: option dest -> value the user gave (``None``: not given).
        defaults: option dest -> value without a recipe.
        user_set: the user's ``--set`` items (applied after the recipe's, so they win).
    """
    out = {}
    for key, value in given.items():
        if value is not None:
            out[key] = value
        elif key in recipe.options:
            out[key] = recipe.options[key]
        else:
            out[key] = defaults.get(key)
    return out, list(recipe.model_set) + list(user_set)
