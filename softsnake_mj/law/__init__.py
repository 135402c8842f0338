"""The water law inside every MuJoCo step: one compiled source for single runs, batches, the
dm_control physics and the sweeps.

    layout   where the fields the law reads sit in mjModel and mjData (mujoco.introspect)
    tables   the law's tables, carried by the model as a custom numeric
    kernel   the compiled passive-force callback: sampling, the law, the generalised forces
    readout  the same samplers and law at an output sample (the Trajectory's fields)

The laws' formulas are ``custom_model.compiled.points_law`` and ``.volume_law``, the reference's
too. Importing this package imports nothing heavy; ``kernel`` loads numba.
"""
