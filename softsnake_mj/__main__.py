"""``python -m softsnake_mj [--write models/]``: regenerate the committed MJCF models."""

from .mjcf import main

main()
