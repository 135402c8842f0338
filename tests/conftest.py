"""Test-wide settings: off-screen rendering (no display on CI machines)."""

import os

os.environ.setdefault("MUJOCO_GL", "egl")
