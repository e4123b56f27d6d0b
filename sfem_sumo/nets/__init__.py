"""Layers, SFEM-GCN and the baselines that share its blocks, and the Gaussian NLL."""
