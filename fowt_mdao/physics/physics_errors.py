"""Named physics failures; the CLI maps them to exit code 3, components to ``AnalysisError``."""


class PhysicsError(RuntimeError):
    """A design or load case that the physics cannot resolve."""


class UnstableDesignError(PhysicsError):
    """Non-positive restoring stiffness (e.g. negative total pitch stiffness C55)."""


class EquilibriumError(PhysicsError):
    """No static equilibrium found (Eq. 2)."""


class MooringError(PhysicsError):
    """Quasi-static mooring solve failed (catenary out of range, no convergence)."""


class MooringGeometryError(MooringError):
    """A line that cannot form a catenary: shorter than the fairlead-anchor distance or longer than its spans."""


class BEMError(PhysicsError):
    """The potential-flow solve failed or returned non-finite coefficients."""


class LinearisationError(PhysicsError):
    """The Borgman viscous-drag linearisation did not converge."""


class BallastError(PhysicsError):
    """No ballast floats the spar at its draft: the shell alone is too heavy, or the ballast reaches the waterline."""
