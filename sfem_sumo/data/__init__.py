"""Trajectories on disk -> windows -> batched tensors."""
