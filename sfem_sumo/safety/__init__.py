"""Safety in the loop: conflicts between road users, predicted and observed, and control.

- :mod:`sfem_sumo.safety.conflicts` - definitions and the vectorised detector;
- :mod:`sfem_sumo.safety.scoring` - per-tick pair probabilities scored as a warning system;
- :mod:`sfem_sumo.safety.control` - careless drivers and prediction-aware slowing (SUMO side).
"""
