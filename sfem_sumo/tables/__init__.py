"""Experiments whose numbers are published: the paper tables (``sfem-sumo tables paper``) and the
noisy constant-velocity baseline's noise, chosen on validation data and stored in the checkpoint
it is compared with (``sfem-sumo tables cv-noise``)."""
