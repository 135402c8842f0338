"""The ground (SPEC 4d): a flat rigid plane the body touches with its two actuator tubes.

- :mod:`.law`: the law on contact samples (the numpy specification and test oracle):
  ``ground_forces``, ``ground_derivatives``; its one compiled form is
  ``custom_model.compiled.ground_law``.
- :mod:`.contacts`: the reference's contact samples on its modal kinematics and their
  generalised forces (``GroundContacts``).
"""

from .law import GroundDerivatives, GroundForces, ground_derivatives, ground_forces

__all__ = ["GroundDerivatives", "GroundForces", "ground_derivatives", "ground_forces"]
