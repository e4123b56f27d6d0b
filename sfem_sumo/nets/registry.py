"""Model names -> (config class, model class), so checkpoints can name their model."""

from __future__ import annotations

import torch

from sfem_sumo.nets.baselines import (
    SemanticsSTGCNN,
    SemanticsSTGCNNConfig,
    SocialSTGCNN,
    SocialSTGCNNConfig,
)
from sfem_sumo.nets.sfem_gcn import SFEMGCN, SFEMGCNConfig

#: name -> (model class, config class). Baselines register here too.
MODELS: dict[str, tuple[type[torch.nn.Module], type]] = {
    "SFEMGCN": (SFEMGCN, SFEMGCNConfig),
    "SocialSTGCNN": (SocialSTGCNN, SocialSTGCNNConfig),
    "SemanticsSTGCNN": (SemanticsSTGCNN, SemanticsSTGCNNConfig),
}


def build(name: str, config: dict) -> torch.nn.Module:
    """Instantiate model ``name`` from a plain config dict."""
    if name not in MODELS:
        raise KeyError(f"unknown model {name!r}; known: {', '.join(MODELS)}")
    model_cls, cfg_cls = MODELS[name]
    return model_cls(cfg_cls(**config))
