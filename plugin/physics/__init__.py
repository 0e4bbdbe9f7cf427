"""Pure computation of one step's road load and energy (NumPy in, NumPy out, no simulator).

:mod:`~roadload.physics.constants` (constants and model settings),
:mod:`~roadload.physics.forces` (longitudinal forces, wind, air density),
:mod:`~roadload.physics.loads` (wheel loads, traction, slip),
:mod:`~roadload.physics.battery` (drivetrain efficiencies, regeneration, charge),
:mod:`~roadload.physics.vehicle` (vehicle parameters as arrays over vehicles),
:mod:`~roadload.physics.step` (one step for all vehicles),
:mod:`~roadload.physics.accounting` (per-vehicle and per-edge energy tables) and
:mod:`~roadload.physics.kernel` (the same step compiled by numba; ahead of time at
installation, :mod:`roadload._build.aot`, loaded by :func:`roadload.sim.loops.load`).
"""
