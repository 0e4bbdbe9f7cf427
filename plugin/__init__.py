"""sumo-roadload: road-load energy model for electric vehicles in SUMO.

Layers (docs/DEVELOPING.md), top down; each imports only from those below it:
    the command line :mod:`roadload.cli`;
    :mod:`roadload.compare`, then :mod:`roadload.study` (many simulations);
    :mod:`roadload.sim` (one simulation), above :mod:`roadload.sim.adapter`, the one
    module that talks to libsumo/traci;
    :mod:`roadload.io` (files in and out, SUMO's tools) and :mod:`roadload.settings`;
    pure computation (no simulator import): :mod:`roadload.routing`,
    :mod:`roadload.cycles`, then :mod:`roadload.physics` and :mod:`roadload.elevation`,
    beside :mod:`roadload.scenarios` (where the shipped files are); :mod:`roadload.errors`.
"""

__version__ = "0.1.0"
