"""Errors shared by the surrogate predictors."""

from fowt_mdao.physics.physics_errors import PhysicsError


class SurrogateDomainError(PhysicsError, ValueError):
    """A query outside a surrogate's training domain (the predictors never extrapolate); CLI exit 3."""
