"""sfem-sumo: SFEM-GCN multi-class trajectory prediction, inside SUMO and on the Stanford Drone Dataset."""

__version__ = "0.1.0"
